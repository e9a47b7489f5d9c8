// Lesson scripts: an instructor's session as a YAML file, so that a lesson can be repeated,
// shared between training centres and tested. Each step is one instructor action written as on
// the command line (`do:`), with the moment it is taken:
//
//   lesson:
//     name: gusts during the tailing
//     step_timeout_s: 300          # wall seconds a step may wait for its moment (default 300)
//     steps:
//       - {at_s: 5, do: snapshot, label: start}                    # at sim time 5 s
//       - {when_tilt_deg: 20, do: "fault wind --speed 8 --gust 6 --gust-length 4 --period 12"}
//       - {after_s: 10, do: "fault link --crane tail --duration 2"} # 10 s of sim after the last
//       - {at_s: 60, do: "backtrack last"}
//
// Moments: at_s (sim time reached), when_tilt_deg (the load's axis at least this far above the
// horizontal), after_s (sim seconds after the previous step was taken); none = at once. Steps run
// in order, each once. After a backtrack, sim time runs again from the snapshot: at_s means the
// sim time, whichever epoch.
#pragma once

#include <string>
#include <vector>

#include "instructor/actions.h"
#include "instructor/link.h"

namespace rig::instructor {

struct LessonStep {
  double at_s = -1.0;           // < 0: not this trigger
  double when_tilt_deg = -1.0;
  double after_s = -1.0;
  Action action;
  int line = 0;                 // in the lesson file, for reports
};

struct Lesson {
  std::string name, file;
  double step_timeout_s = 300.0;
  std::vector<LessonStep> steps;
};

// Reads and checks a lesson (every step's action parsed as the command line would). Throws
// config::ConfigError naming file:line, the key and the rule.
Lesson LoadLesson(const std::string& path);

// Runs the lesson on `link`, printing each step as it is taken and physics-proc's reply.
// Returns 0 when every step was confirmed, 1 at the first refused, unconfirmed or timed-out step
// (the lesson stops there).
int RunLesson(const Lesson& lesson, Link* link, double confirm_s);

}  // namespace rig::instructor
