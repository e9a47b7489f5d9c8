// instructor-console: the instructor's station. This program is its command line: one action
// on the session, signed with the instructor's roster key, sent on instructor_command (every
// 0.2 s with one sequence number: physics acts once) until physics-proc's signed world_state
// shows it done, for at most --confirm-s.
//
//   instructor-console --roster ROSTER --key INSTRUCTOR.key [--lcm-url URL] ACTION [--crane C]
//     estop  [--crane main|tail|all]   latch the e-stop (default all cranes)
//     reset  [--crane main|tail|all]   reset e-stops (the instructor may reset any)
//     pause | resume                   freeze / continue the simulation
//     fault wind [--speed M/S] [--direction DEG] [--gust M/S] [--gust-length S] [--period S]
//     fault slip --crane main|tail [--speed M/S]          hoist brake slips while the hoist is idle
//     fault settle --crane main|tail --tilt DEG [--ramp S] [--axis DEG]   ground settles under it
//     fault lmi --crane C [--factor F]      that station's load reading frozen, or F x the truth
//     fault link --crane C                  that station's commands dropped (its watchdog holds)
//     fault latency --crane C --latency S   that station's commands act S later
//     fault stuck --crane C --stick travel|slew|luff|hoist --value V   one stick stuck at V
//       any fault: [--in S] (start after this much sim time) [--duration S] (0 = until fault-off)
//     fault-off KIND [--crane main|tail|all]
//     snapshot [--label TEXT]               keep the state now (numbered; listed on the reply)
//     backtrack N|last                      return the whole rig to snapshot N
// Faults, snapshots and backtracks are confirmed by physics-proc's signed report on
// instructor_events (taken or refused, with the reason); the others by the world state.
// Exit: 0 done, 1 cannot send (LCM, key), not confirmed in time or refused, 2 bad arguments.
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <map>
#include <vector>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/publisher.h"
#include "transport/subscriber.h"

namespace {

constexpr const char* kUsage =
    "usage: instructor-console --roster ROSTER --key INSTRUCTOR.key [--lcm-url URL] [--confirm-s S] ACTION\n"
    "                          [--crane C]\n"
    "  ACTION: estop | reset   (--crane main|tail|all, default all)\n"
    "          pause | resume\n"
    "          fault wind [--speed M/S] [--direction DEG] [--gust M/S] [--gust-length S] [--period S]\n"
    "          fault slip --crane main|tail [--speed M/S]\n"
    "          fault settle --crane main|tail --tilt DEG [--ramp S] [--axis DEG]\n"
    "            any fault: [--in S] [--duration S] (0 = until fault-off)\n"
    "          fault lmi --crane C [--factor F]   (no factor: the reading freezes)\n"
    "          fault link --crane C | fault latency --crane C --latency S\n"
    "          fault stuck --crane C --stick travel|slew|luff|hoist --value V\n"
    "          fault-off wind|slip|settle|lmi|link|latency|stuck [--crane main|tail|all]\n"
    "          snapshot [--label TEXT] | backtrack N|last\n";

int Fail(const std::string& why, int code) {
  std::fprintf(stderr, "instructor-console: %s\n%s", why.c_str(), code == 2 ? kUsage : "");
  return code;
}

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Whether world state `w` shows `action` done on `crane` (-1 = every crane).
bool Done(int8_t action, int8_t crane, const crane_msgs::lcmt_world_state& w) {
  if (action == 3) return w.run_state == 1;
  if (action == 4) return w.run_state != 1;
  bool all = !w.cranes.empty();
  for (int i = 0; i < static_cast<int>(w.cranes.size()); ++i) {
    if (crane >= 0 && i != crane) continue;
    const bool latched = w.cranes[i].control_state == 2;
    all = all && (action == 1 ? latched : !latched);
  }
  return all;
}

// A number option's value: finite, in [lo, hi].
bool Number(const std::string& text, double lo, double hi, double* out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) return false;
  *out = v;
  return true;
}

// Fault kind codes of lcmt_instructor_command.argument (libs/physics/faults.h).
int FaultCode(const std::string& name) {
  if (name == "wind") return 1;
  if (name == "slip") return 2;
  if (name == "settle") return 9;
  if (name == "lmi") return 4;
  if (name == "link") return 5;
  if (name == "latency") return 6;
  if (name == "stuck") return 7;
  return 0;
}

int StickCode(const std::string& name) {
  static const char* const kSticks[] = {"travel", "slew", "luff", "hoist"};
  for (int i = 0; i < 4; ++i) {
    if (name == kSticks[i]) return i;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string roster, key, url, action, fault, crane = "all", confirm = "3", label, stick;
  std::map<std::string, std::string> numbers;  // fault options, checked below
  static const char* const kNumberOptions[] = {"--speed", "--direction", "--gust", "--gust-length", "--period",
                                               "--tilt", "--ramp", "--axis", "--in", "--duration",
                                               "--factor", "--latency", "--value"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    bool ok = true;
    if (a == "--roster") ok = value(&roster);
    else if (a == "--key") ok = value(&key);
    else if (a == "--lcm-url") ok = value(&url);
    else if (a == "--crane") ok = value(&crane);
    else if (a == "--confirm-s") ok = value(&confirm);
    else if (a == "--label") ok = value(&label);
    else if (a == "--stick") ok = value(&stick);
    else if (a == "--help" || a == "-h") return std::fputs(kUsage, stdout), 0;
    else if (std::find(std::begin(kNumberOptions), std::end(kNumberOptions), a) != std::end(kNumberOptions)) {
      ok = value(&numbers[a]);
    } else if (action.empty() && a.rfind("--", 0) != 0) action = a;
    else if ((action == "fault" || action == "fault-off" || action == "backtrack") && fault.empty() &&
             a.rfind("--", 0) != 0) fault = a;
    else return Fail("unknown argument '" + a + "'", 2);
    if (!ok) return Fail(a + " needs a value", 2);
  }
  int8_t code = 0;
  if (action == "estop") code = 1;
  else if (action == "reset") code = 2;
  else if (action == "pause") code = 3;
  else if (action == "resume") code = 4;
  else if (action == "fault") code = 7;
  else if (action == "fault-off") code = 8;
  else if (action == "snapshot") code = 5;
  else if (action == "backtrack") code = 6;
  else return Fail(action.empty() ? "no action" : "unknown action '" + action + "'", 2);
  const int8_t crane_index = crane == "main" ? 0 : crane == "tail" ? 1 : crane == "all" ? -1 : -2;
  if (crane_index == -2) return Fail("--crane '" + crane + "': expected main, tail or all", 2);
  const bool is_fault = code == 7 || code == 8;
  const bool reported = code >= 5 && code <= 8;  // confirmed on instructor_events
  if (!is_fault && !numbers.empty()) return Fail(numbers.begin()->first + " applies to faults only", 2);
  if (!label.empty() && code != 5) return Fail("--label applies to snapshot only", 2);
  if (label.size() > 48) return Fail("--label: at most 48 characters", 2);
  int32_t argument = 0;
  if (code == 6) {
    double n = 0;
    if (fault == "last") argument = -1;
    else if (Number(fault, 1, 1e9, &n) && n == std::floor(n)) argument = static_cast<int32_t>(n);
    else return Fail("backtrack: expected a snapshot number or 'last'", 2);
  }
  const int fault_code = FaultCode(fault);
  if (is_fault && fault_code == 0) return Fail("fault: expected wind, slip, settle, lmi, link, latency or stuck", 2);
  if (is_fault) argument = fault_code;
  if (!stick.empty() && fault_code != 7) return Fail("--stick applies to fault stuck only", 2);
  if (code == 7 && fault_code != 1 && crane_index < 0) return Fail("fault " + fault + " needs --crane main|tail", 2);
  // Fault values in SI: option -> (lo, hi, scale to SI, default).
  struct Spec { const char* option; double lo, hi, scale, fallback; };
  static const Spec kWind[] = {{"--speed", 0, 60, 1, 10}, {"--direction", -360, 360, M_PI / 180.0, 0},
                               {"--gust", 0, 60, 1, 0}, {"--gust-length", 0, 120, 1, 0}};
  static const Spec kSlip[] = {{"--speed", 0.001, 2, 1, 0.05}};
  static const Spec kSettle[] = {{"--tilt", -10, 10, M_PI / 180.0, NAN}, {"--ramp", 0, 3600, 1, 10},
                                 {"--axis", -360, 360, M_PI / 180.0, 0}};
  static const Spec kLatency[] = {{"--latency", 0.001, 5, 1, NAN}};
  static const Spec kStuck[] = {{"--value", -1, 1, 1, NAN}};
  static const Spec kLmi[] = {{"--factor", 0, 10, 1, NAN}};
  const Spec* specs = nullptr;
  size_t spec_count = 0;
  switch (fault_code) {
    case 1: specs = kWind; spec_count = std::size(kWind); break;
    case 2: specs = kSlip; spec_count = std::size(kSlip); break;
    case 6: specs = kLatency; spec_count = 1; break;
    case 9: specs = kSettle; spec_count = std::size(kSettle); break;
    default: break;
  }
  double values[4] = {0, 0, 0, 0};
  if (code == 7 && fault_code == 7) {  // stuck: the stick, then its value
    const int s = StickCode(stick);
    if (s < 0) return Fail("fault stuck needs --stick travel|slew|luff|hoist", 2);
    values[0] = s;
    specs = kStuck;
    spec_count = 1;
  }
  if (code == 7 && fault_code == 4) {  // LMI sensor: frozen without --factor, scaled with it
    const bool scaled = numbers.count("--factor") != 0;
    values[0] = scaled ? 1 : 0;
    if (scaled) specs = kLmi, spec_count = 1;
  }
  const int first_value = (fault_code == 7 || fault_code == 4) ? 1 : 0;
  double timing[3] = {0, 0, 0};
  if (code == 7) {
    for (size_t k = 0; k < spec_count; ++k) {
      const Spec& sp = specs[k];
      double v = sp.fallback;
      auto it = numbers.find(sp.option);
      if (it != numbers.end()) {
        if (!Number(it->second, sp.lo, sp.hi, &v)) {
          return Fail(std::string(sp.option) + " '" + it->second + "': expected a number in [" + std::to_string(sp.lo) +
                          ", " + std::to_string(sp.hi) + "]",
                      2);
        }
        numbers.erase(it);
      } else if (std::isnan(v)) {
        return Fail("fault " + fault + " needs " + sp.option, 2);
      }
      values[static_cast<size_t>(first_value) + k] = v * sp.scale;
    }
    const char* const kTiming[] = {"--in", "--duration", "--period"};
    for (int k = 0; k < (fault_code == 1 ? 3 : 2); ++k) {
      auto it = numbers.find(kTiming[k]);
      if (it == numbers.end()) continue;
      if (!Number(it->second, 0, 86400, &timing[k])) return Fail(std::string(kTiming[k]) + ": expected seconds >= 0", 2);
      numbers.erase(it);
    }
  }
  if (!numbers.empty()) return Fail(numbers.begin()->first + " does not apply to " + action + " " + fault, 2);
  if (roster.empty() || key.empty()) return Fail("--roster and --key are required: every action is signed", 2);
  char* end = nullptr;
  const double confirm_s = std::strtod(confirm.c_str(), &end);
  if (end == confirm.c_str() || *end != '\0' || !(confirm_s > 0.0 && confirm_s <= 60.0)) {
    return Fail("--confirm-s '" + confirm + "': expected seconds in (0, 60]", 2);
  }
  try {
    const rig::transport::SessionIdentity id = rig::transport::LoadSessionIdentity(roster, key);
    const std::string resolved = rig::transport::ResolveLcmUrl(url.empty() ? id.roster->lcm_url : url);
    lcm::LCM lcm(resolved);
    if (!lcm.good()) return Fail("cannot open LCM at " + resolved, 1);
    rig::transport::Publisher publisher(&lcm, std::make_unique<rig::transport::Signer>(*id.roster, id.key));
    crane_msgs::lcmt_instructor_command m{};
    m.utime = WallUs();
    m.sequence = m.utime;
    m.station_id = id.key.id;
    m.action = code;
    m.crane_index = crane_index;
    m.argument = argument;
    m.text = label;
    for (int k = 0; k < 4; ++k) m.values[k] = values[k];
    for (int k = 0; k < 3; ++k) m.timing_s[k] = timing[k];
    const std::string tag = "[seq " + std::to_string(m.sequence) + "]";
    std::string report;
    int8_t report_severity = 0;
    rig::transport::SafeSubscriberOptions options = rig::transport::DefaultSafeSubscriberOptions();
    options.verifier = std::make_shared<rig::transport::Verifier>(*id.roster);
    rig::transport::SafeSubscriber subscriber(&lcm, options);
    bool done = false;
    subscriber.Subscribe<crane_msgs::lcmt_world_state>(
        rig::transport::kWorldStateChannel, [&](const crane_msgs::lcmt_world_state& w, const lcm::ReceiveBuffer&) {
          if (subscriber.sender()->role != rig::transport::Role::kPhysics) return;
          if (!reported) done = done || Done(code, crane_index, w);
        });
    subscriber.Subscribe<crane_msgs::lcmt_alarm>(
        rig::transport::kInstructorEventsChannel, [&](const crane_msgs::lcmt_alarm& a, const lcm::ReceiveBuffer&) {
          if (subscriber.sender()->role != rig::transport::Role::kPhysics) return;
          if (!reported || a.text.find(tag) == std::string::npos) return;
          report = a.text;
          report_severity = a.severity;
          done = true;
        });
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(confirm_s);
    while (!done && std::chrono::steady_clock::now() < deadline) {
      if (!publisher.Publish(rig::transport::kInstructorCommandChannel, m)) return Fail("publish failed", 1);
      const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
      while (!done && std::chrono::steady_clock::now() < next) subscriber.HandleFor(20);
    }
    if (!done) {
      return Fail(action + " (" + crane + ") sent as " + id.key.id + " but physics-proc did not show it done within " +
                      confirm + " s (is physics-proc running with this roster?)",
                  1);
    }
    if (reported) {
      if (report_severity >= 2) return Fail("physics-proc refused it: " + report, 1);
      std::printf("instructor-console: physics-proc: %s\n", report.c_str());
      return 0;
    }
    std::printf("instructor-console: %s (%s) done, as %s\n", action.c_str(), crane.c_str(), id.key.id.c_str());
  } catch (const std::exception& e) {
    return Fail(e.what(), 1);
  }
  return 0;
}
