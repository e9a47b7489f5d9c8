// One instructor action, parsed from the command line's words or a lesson step: what physics-proc
// receives in lcmt_instructor_command. One parser for both, so a lesson can do exactly what the
// command line can and is checked the same way.
//
// Words: ACTION [KIND | N] [--option value]...
//   estop | reset [--crane main|tail|all]      pause | resume
//   fault wind [--speed M/S] [--direction DEG] [--gust M/S] [--gust-length S] [--period S]
//   fault slip --crane C [--speed M/S]
//   fault settle --crane C --tilt DEG [--ramp S] [--axis DEG]
//   fault slew-brake --crane C [--resistance N*M*S/RAD]   fault stall --crane C
//   fault lmi --crane C [--factor F]           fault link --crane C
//   fault latency --crane C --latency S        fault stuck --crane C --stick AXIS --value V
//     any fault: [--in S] [--duration S]
//   fault-off KIND [--crane main|tail|all]
//   snapshot [--label TEXT]                    backtrack N|last|start
//   time-scale X                               X sim seconds per wall second, [0.01, 100]
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_instructor_command.hpp"

namespace rig::instructor {

struct Action {
  int8_t code = 0;         // lcmt_instructor_command.action
  int8_t crane_index = -1;
  int32_t argument = 0;    // fault kind, snapshot number (-1: the latest)
  double values[4] = {0, 0, 0, 0};
  double timing_s[3] = {0, 0, 0};
  std::string text;        // snapshot label
  std::string words;       // the action as it was written, for reports

  // Confirmed on instructor_events (faults, snapshots, backtracks), not by the world state.
  bool reported() const { return code >= 5 && code <= 9; }
};

// Parses `words` into *out. Returns "" on success, otherwise what is wrong (one line, naming the
// option and the allowed values).
std::string ParseAction(const std::vector<std::string>& words, Action* out);

// The message for `action` with this sequence number and sender.
crane_msgs::lcmt_instructor_command ToCommand(const Action& action, int64_t sequence, int64_t utime_us,
                                              const std::string& station_id);

}  // namespace rig::instructor
