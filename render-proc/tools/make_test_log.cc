// make-test-log: writes an LCM log with one scene (chunked scene_description, all chunks at
// t = 0 and again spread over every following second, as physics-proc cycles them) and world
// states at --rate-hz over [0, --duration-s]. See test_scene.h for the site.
//
//   make-test-log --out FILE [--scene-file configs/scenes/frame_X.yaml]
//                 [--bays-x 10 --bays-y 6 --storeys 2 --elements 0]
//                 [--duration-s 5] [--rate-hz 60] [--chunk-elements 1500] [--no-alarms]
//                 [--no-steel] [--clearances] [--run-state N]
// --clearances adds a clearance per part (test_scene.h: AddClearances); --run-state N writes
// N (0 running, 1 paused, 2 finished, 3 stopped) as every world state's run_state.
// Flags after --scene-file override its values.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "tools/test_scene.h"

namespace {

constexpr int64_t kLogEpoch_us = 1700000000000000;  // log timestamps: a fixed wall-clock origin

bool WriteMessage(lcm::LogFile* log, const std::string& channel, int64_t utime, const std::vector<uint8_t>& bytes) {
  lcm::LogEvent event;
  event.eventnum = 0;
  event.timestamp = kLogEpoch_us + utime;
  event.channel = channel;
  event.datalen = static_cast<int32_t>(bytes.size());
  event.data = const_cast<uint8_t*>(bytes.data());
  return log->writeEvent(&event) == 0;
}

template <typename T>
std::vector<uint8_t> Encode(const T& message) {
  std::vector<uint8_t> bytes(static_cast<size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

int Usage(const std::string& why) {
  std::fprintf(stderr,
               "make-test-log: %s\nusage: make-test-log --out FILE [--scene-file YAML] "
               "[--bays-x N] [--bays-y N] [--storeys N] [--elements N] [--duration-s S] "
               "[--rate-hz HZ] [--chunk-elements N] [--no-alarms] [--no-steel] [--clearances] "
               "[--run-state 0..3]\n",
               why.c_str());
  return 64;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rig::render::testlog;
  std::string out;
  FrameParams frame;
  double duration_s = 5.0, rate_hz = 60.0;
  int chunk_elements = 1500;
  bool alarms = true;
  bool no_steel = false;
  bool clearances = false;
  int run_state = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--no-alarms") {
      alarms = false;
      continue;
    }
    if (flag == "--no-steel") {  // the reference scene of the benchmarks: cranes and load only
      no_steel = true;
      continue;
    }
    if (flag == "--clearances") {
      clearances = true;
      continue;
    }
    if (i + 1 >= argc) {
      return Usage(flag + " needs a value");
    }
    const std::string value = argv[++i];
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    const bool numeric = end && *end == '\0' && std::isfinite(number);
    auto need = [&](double lo, double hi) { return numeric && number >= lo && number <= hi; };
    if (flag == "--out") {
      out = value;
    } else if (flag == "--scene-file") {
      std::string error;
      if (!ReadFrameParamsFromYaml(value, &frame, &error)) {
        return Usage(error);
      }
    } else if (flag == "--bays-x" && need(1, 1000)) {
      frame.bays_x = static_cast<int>(number);
    } else if (flag == "--bays-y" && need(1, 1000)) {
      frame.bays_y = static_cast<int>(number);
    } else if (flag == "--storeys" && need(1, 500)) {
      frame.storeys = static_cast<int>(number);
    } else if (flag == "--elements" && need(0, 2e6)) {
      frame.element_count = static_cast<int>(number);
    } else if (flag == "--duration-s" && need(0.1, 3600)) {
      duration_s = number;
    } else if (flag == "--rate-hz" && need(1, 1000)) {
      rate_hz = number;
    } else if (flag == "--chunk-elements" && need(1, 1500)) {
      chunk_elements = static_cast<int>(number);
    } else if (flag == "--run-state" && need(0, 3)) {
      run_state = static_cast<int>(number);
    } else {
      return Usage("bad flag or value: " + flag + " " + value);
    }
  }
  if (out.empty()) {
    return Usage("--out FILE is required");
  }
  if (frame.element_count > FrameCapacity(frame)) {
    return Usage("--elements " + std::to_string(frame.element_count) + " exceeds the " +
                 std::to_string(FrameCapacity(frame)) + " members of the grid");
  }

  const auto elements = no_steel ? std::vector<crane_msgs::lcmt_steel_element>() : GenerateFrame(frame);
  const auto chunks = MakeSceneChunks(elements, chunk_elements);
  std::vector<std::vector<uint8_t>> chunk_bytes;
  for (const auto& c : chunks) {
    chunk_bytes.push_back(Encode(c));
  }

  lcm::LogFile log(out, "w");
  if (!log.good()) {
    std::fprintf(stderr, "make-test-log: cannot write '%s'\n", out.c_str());
    return 1;
  }
  const int state_count = static_cast<int>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
  const size_t n_chunks = chunk_bytes.size();
  size_t next_chunk = 0;  // chunks after the first full set, spread over each second
  for (size_t k = 0; k < n_chunks; ++k) {
    WriteMessage(&log, "scene_description", 0, chunk_bytes[k]);
  }
  for (int i = 0; i < state_count; ++i) {
    const double t = i / rate_hz;
    const int64_t utime = static_cast<int64_t>(std::llround(t * 1e6));
    // Repeat chunk j of every second s >= 1 at s + j / n_chunks.
    while (true) {
      const size_t second = 1 + next_chunk / n_chunks, j = next_chunk % n_chunks;
      const double due = second + static_cast<double>(j) / n_chunks;
      if (due > t) {
        break;
      }
      WriteMessage(&log, "scene_description", utime, chunk_bytes[j]);
      ++next_chunk;
    }
    auto state = MakeWorldState(t, static_cast<int64_t>(i) * 1000 / static_cast<int64_t>(rate_hz), alarms);
    state.run_state = static_cast<int8_t>(run_state);
    if (clearances) AddClearances(&state);
    WriteMessage(&log, "world_state", utime, Encode(state));
  }
  std::fprintf(stderr, "make-test-log: wrote %s: %zu steel members in %zu chunks, %d world states over %.2f s\n",
               out.c_str(), elements.size(), n_chunks, state_count, duration_s);
  return 0;
}
