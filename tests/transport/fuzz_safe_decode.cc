// libFuzzer target for SafeDecode over every crane_msgs type.
//
// Input: byte 0 picks the type (low 4 bits, modulo 9) and whether the rest is the whole packet
// (bit 7 clear) or a body to put behind the type's own fingerprint (bit 7 set, so that the
// fuzzer spends its time past the fingerprint check). Properties checked on every input:
//   * SafeDecode returns (no crash, no sanitizer report, no allocation beyond the type's bound);
//   * a rejection comes with a non-empty detail that starts with the type name;
//   * an accepted packet re-encodes to exactly the same bytes (what was decoded was sent).
//
// Build and run (clang only; RIG_FUZZ is off by default):
//   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DRIG_FUZZ=ON
//   cmake --build build-fuzz -j2 --target fuzz_safe_decode
//   mkdir -p /tmp/fuzz-corpus
//   RIG_FUZZ_WRITE_SEEDS=/tmp/fuzz-corpus build-fuzz/tests/transport/fuzz_safe_decode  # seeds
//   build-fuzz/tests/transport/fuzz_safe_decode /tmp/fuzz-corpus -max_total_time=60 \
//       -rss_limit_mb=512 -max_len=70000
// A -rss_limit_mb well under the gigabytes that the raw generated decoders allocate on a huge
// count turns any such allocation into a reported crash.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_body_pose.hpp"
#include "crane_msgs/lcmt_crane_geometry.hpp"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_steel_element.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/safe_decode.h"
#include "transport/testing/sample_messages.h"

namespace {

using namespace crane_msgs;
using rig::transport::DecodeError;

template <class T>
void Fuzz(const uint8_t* data, size_t size, bool behind_fingerprint) {
  std::vector<uint8_t> packet;
  if (behind_fingerprint) {
    packet.resize(8 + size);
    const auto hash = static_cast<uint64_t>(T::getHash());
    for (int i = 0; i < 8; ++i) packet[i] = static_cast<uint8_t>(hash >> (56 - 8 * i));
    if (size > 0) std::memcpy(packet.data() + 8, data, size);
  } else {
    packet.assign(data, data + size);
  }
  T message;
  std::string detail;
  const DecodeError error =
      rig::transport::SafeDecode(packet.data(), static_cast<int64_t>(packet.size()), &message,
                                 &detail);
  if (error != DecodeError::kOk) {
    if (detail.rfind(std::string(T::getTypeName()) + ": ", 0) != 0) {
      std::fprintf(stderr, "rejection without a proper detail: '%s'\n", detail.c_str());
      std::abort();
    }
    return;
  }
  if (rig::transport::testing::Encode(message) != packet) {
    std::fprintf(stderr, "%s accepted but re-encodes differently\n", T::getTypeName());
    std::abort();
  }
}

template <class T>
void WriteSeed(const char* directory, int index) {
  const std::vector<uint8_t> bytes =
      rig::transport::testing::Encode(rig::transport::testing::SampleMessage<T>(1));
  // Both framings: whole packet, and body behind the fingerprint.
  for (int framing = 0; framing < 2; ++framing) {
    const std::string path = std::string(directory) + "/seed_" + T::getTypeName() +
                             (framing ? "_body" : "_packet");
    FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr) continue;
    const uint8_t selector = static_cast<uint8_t>(index | (framing ? 0x80 : 0));
    std::fwrite(&selector, 1, 1, file);
    const size_t skip = framing ? 8 : 0;
    std::fwrite(bytes.data() + skip, 1, bytes.size() - skip, file);
    std::fclose(file);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The type order here matches the switch below.
  if (const char* directory = std::getenv("RIG_FUZZ_WRITE_SEEDS")) {
    WriteSeed<lcmt_alarm>(directory, 0);
    WriteSeed<lcmt_body_pose>(directory, 1);
    WriteSeed<lcmt_crane_geometry>(directory, 2);
    WriteSeed<lcmt_crane_state>(directory, 3);
    WriteSeed<lcmt_heartbeat>(directory, 4);
    WriteSeed<lcmt_operator_command>(directory, 5);
    WriteSeed<lcmt_scene_description>(directory, 6);
    WriteSeed<lcmt_steel_element>(directory, 7);
    WriteSeed<lcmt_world_state>(directory, 8);
    std::fprintf(stderr, "wrote 18 seeds to %s\n", directory);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const bool behind_fingerprint = (data[0] & 0x80) != 0;
  const int type = (data[0] & 0x0f) % 9;
  ++data;
  --size;
  switch (type) {
    case 0: Fuzz<lcmt_alarm>(data, size, behind_fingerprint); break;
    case 1: Fuzz<lcmt_body_pose>(data, size, behind_fingerprint); break;
    case 2: Fuzz<lcmt_crane_geometry>(data, size, behind_fingerprint); break;
    case 3: Fuzz<lcmt_crane_state>(data, size, behind_fingerprint); break;
    case 4: Fuzz<lcmt_heartbeat>(data, size, behind_fingerprint); break;
    case 5: Fuzz<lcmt_operator_command>(data, size, behind_fingerprint); break;
    case 6: Fuzz<lcmt_scene_description>(data, size, behind_fingerprint); break;
    case 7: Fuzz<lcmt_steel_element>(data, size, behind_fingerprint); break;
    default: Fuzz<lcmt_world_state>(data, size, behind_fingerprint); break;
  }
  return 0;
}
