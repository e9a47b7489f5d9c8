// instructor-console: the instructor's station. This program is its command line: one action on
// the session, or a lesson script of them, signed with the instructor's roster key and sent on
// instructor_command (every 0.2 s with one sequence number: physics acts once) until
// physics-proc shows it done, for at most --confirm-s.
//
//   instructor-console --roster ROSTER --key INSTRUCTOR.key [--lcm-url URL] [--confirm-s S] ACTION
//     estop  [--crane main|tail|all]   latch the e-stop (default all cranes)
//     reset  [--crane main|tail|all]   reset e-stops (the instructor may reset any)
//     pause | resume                   freeze / continue the simulation
//     fault wind [--speed M/S] [--direction DEG] [--gust M/S] [--gust-length S] [--period S]
//     fault slip --crane main|tail [--speed M/S]          hoist brake slips while the hoist is idle
//     fault settle --crane main|tail --tilt DEG [--ramp S] [--axis DEG]   ground settles under it
//     fault slew-brake --crane C [--resistance NMS]  the slew brake fails (default 1e8 N m s/rad)
//     fault stall --crane C                 the engine stalls: it restarts at neutral after the fault
//     fault lmi --crane C [--factor F]      that station's load reading frozen, or F x the truth
//     fault link --crane C                  that station's commands dropped (its watchdog holds)
//     fault latency --crane C --latency S   that station's commands act S later
//     fault stuck --crane C --stick travel|slew|luff|hoist --value V   one stick stuck at V
//       any fault: [--in S] (start after this much sim time) [--duration S] (0 = until fault-off)
//     fault-off KIND [--crane main|tail|all]
//     snapshot [--label TEXT]               keep the state now (numbered; listed on the reply)
//     backtrack N|last|start                return the whole rig to snapshot N (start: the session's start)
//     time-scale X                          the session runs at X sim seconds per wall second
//     lesson FILE.yaml                      a lesson script (instructor-console/instructor/lesson.h)
//     window [--width PX] [--height PX] [--x PX] [--y PX] [--title T] [--screenshot F.png]
//            [--duration-s S] [--max-fps N (20)]              the instructor's window (needs a display): site
//                                          overview, both cranes' figures, tilt, controls, timeline
// Faults, snapshots and backtracks are confirmed by physics-proc's signed report on
// instructor_events (taken or refused, with the reason); the others by the world state.
// Exit: 0 done, 1 cannot send (LCM, key), not confirmed in time or refused, 2 bad arguments or
// a bad lesson file (file:line, key and rule), 3 window without a display.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "config/yaml_reader.h"
#include "instructor/actions.h"
#include "instructor/lesson.h"
#include "instructor/link.h"
#include "instructor/window.h"
#include "transport/roster.h"

namespace {

constexpr const char* kUsage =
    "usage: instructor-console --roster ROSTER --key INSTRUCTOR.key [--lcm-url URL] [--confirm-s S] ACTION\n"
    "  ACTION: estop | reset   (--crane main|tail|all, default all)\n"
    "          pause | resume\n"
    "          fault wind [--speed M/S] [--direction DEG] [--gust M/S] [--gust-length S] [--period S]\n"
    "          fault slip --crane main|tail [--speed M/S]\n"
    "          fault settle --crane main|tail --tilt DEG [--ramp S] [--axis DEG]\n"
    "          fault slew-brake --crane C [--resistance N*M*S/RAD] | fault stall --crane C\n"
    "          fault lmi --crane C [--factor F]   (no factor: the reading freezes)\n"
    "          fault link --crane C | fault latency --crane C --latency S\n"
    "          fault stuck --crane C --stick travel|slew|luff|hoist --value V\n"
    "            any fault: [--in S] [--duration S] (0 = until fault-off)\n"
    "          fault-off KIND [--crane main|tail|all]\n"
    "          snapshot [--label TEXT] | backtrack N|last|start | time-scale X\n"
    "          lesson FILE.yaml\n"
    "          window [--width PX] [--height PX] [--x PX] [--y PX] [--title T] [--screenshot F.png] [--duration-s S]\n"
    "                 [--max-fps N (20)]\n";

int Fail(const std::string& why, int code) {
  std::fprintf(stderr, "instructor-console: %s\n%s", why.c_str(), code == 2 ? kUsage : "");
  return code;
}

// The window's options after the word "window"; "" or what is wrong.
std::string ParseWindow(const std::vector<std::string>& words, rig::instructor::WindowOptions* o) {
  for (size_t i = 1; i < words.size(); i += 2) {
    const std::string& a = words[i];
    if (i + 1 >= words.size()) return a + " needs a value";
    const std::string& v = words[i + 1];
    char* end = nullptr;
    const double n = std::strtod(v.c_str(), &end);
    const bool number = end != v.c_str() && *end == '\0';
    if (a == "--title") o->title = v;
    else if (a == "--screenshot") o->screenshot_file = v;
    else if (a == "--duration-s" && number && n > 0 && n <= 86400) o->duration_s = n;
    else if (a == "--width" && number && n >= 320 && n <= 8192) o->width = static_cast<int>(n);
    else if (a == "--height" && number && n >= 240 && n <= 8192) o->height = static_cast<int>(n);
    else if (a == "--x" && number && n >= 0 && n <= 16384) o->x = static_cast<int>(n);
    else if (a == "--y" && number && n >= 0 && n <= 16384) o->y = static_cast<int>(n);
    else if (a == "--max-fps" && number && n >= 5 && n <= 120 && n == std::floor(n)) o->max_fps = static_cast<int>(n);
    else return "window: '" + a + " " + v + "': expected --width 320..8192, --height 240..8192, --x/--y >= 0 pixels, "
                "--max-fps 5..120, --duration-s (0, 86400], --title or --screenshot";
  }
  return "";
}

bool HaveDisplay() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER"}) {
    const char* v = std::getenv(name);
    if (v != nullptr && *v != '\0') return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::string roster, key, url, confirm = "3", lesson_path;
  std::vector<std::string> words;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::string* out = nullptr;
    if (a == "--roster") out = &roster;
    else if (a == "--key") out = &key;
    else if (a == "--lcm-url") out = &url;
    else if (a == "--confirm-s") out = &confirm;
    else if (a == "--help" || a == "-h") return std::fputs(kUsage, stdout), 0;
    else if (words.empty() && a == "lesson") {
      if (i + 1 >= argc) return Fail("lesson needs a file", 2);
      lesson_path = argv[++i];
      continue;
    } else {
      words.push_back(a);
      continue;
    }
    if (i + 1 >= argc) return Fail(a + " needs a value", 2);
    *out = argv[++i];
  }
  rig::instructor::Action action;
  rig::instructor::Lesson lesson;
  rig::instructor::WindowOptions window;
  const bool windowed = !words.empty() && words[0] == "window";
  if (windowed) {
    if (std::string why = ParseWindow(words, &window); !why.empty()) return Fail(why, 2);
    if (!HaveDisplay()) return Fail("window: no display (DISPLAY / WAYLAND_DISPLAY unset); the command-line actions need none", 3);
  } else if (!lesson_path.empty()) {
    if (!words.empty()) return Fail("a lesson takes no action words ('" + words[0] + "')", 2);
    try {
      lesson = rig::instructor::LoadLesson(lesson_path);
    } catch (const rig::config::ConfigError& e) {
      return Fail(e.what(), 2);
    }
  } else if (std::string why = rig::instructor::ParseAction(words, &action); !why.empty()) {
    return Fail(why, 2);
  }
  if (roster.empty() || key.empty()) return Fail("--roster and --key are required: every action is signed", 2);
  char* end = nullptr;
  const double confirm_s = std::strtod(confirm.c_str(), &end);
  if (end == confirm.c_str() || *end != '\0' || !(confirm_s > 0.0 && confirm_s <= 60.0)) {
    return Fail("--confirm-s '" + confirm + "': expected seconds in (0, 60]", 2);
  }
  try {
    const rig::transport::SessionIdentity id = rig::transport::LoadSessionIdentity(roster, key);
    rig::instructor::Link link(id, url);
    if (windowed) {
      window.confirm_s = confirm_s;
      return rig::instructor::RunWindow(&link, id.key.id, window);
    }
    if (!lesson_path.empty()) return rig::instructor::RunLesson(lesson, &link, confirm_s);
    const rig::instructor::Outcome o = link.Send(action, confirm_s);
    if (o.publish_failed) return Fail(action.words + ": cannot publish on LCM at " + link.url(), 1);
    if (!o.confirmed) {
      return Fail(action.words + " sent as " + id.key.id + " but physics-proc did not show it done within " + confirm +
                      " s (is physics-proc running with this roster?)",
                  1);
    }
    if (o.refused) return Fail("physics-proc refused it: " + o.report, 1);
    if (action.reported()) {
      std::printf("instructor-console: physics-proc: %s\n", o.report.c_str());
    } else {
      std::printf("instructor-console: %s done, as %s\n", action.words.c_str(), id.key.id.c_str());
    }
  } catch (const std::exception& e) {
    return Fail(e.what(), 1);
  }
  return 0;
}
