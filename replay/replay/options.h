// rig-replay's command line:
//   rig-replay LOG [flags]
//   --lcm-url URL       where to publish (default udpm://239.255.76.68:7668?ttl=0: a group and
//                       port of their own, never a live session's; ttl above 1 refused)
//   --speed X           0.1 to 10 (1: as recorded)
//   --start SIM_S       seek there before playing (default: the log's first event; with --loop and no
//                       --start: the loop's start)
//   --paused            start paused (play with `play` / `p` or the window's button)
//   --loop A,B          loop sim times A to B (s)
//   --channels A,B      publish only these channels (default: all)
//   --until SIM_S       exit 0 once the playhead's sim time reaches SIM_S
//   --exit-at-end       exit 0 at the end of the log (default: wait there, paused)
//   --duration-s S      exit 0 after S s of wall time (a bound for scripts)
//   --no-stdin          read no commands from standard input
//   --window            the ImGui window (timeline, markers, controls) besides the terminal
//   --width 1000 --height 260 --window-pos X,Y --title TEXT   the window
//   --screenshot FILE.png   with --window: the last frame, at exit
// Commands on standard input: see commands.h.
#pragma once

#include <string>
#include <vector>

namespace rig::replay {

struct Options {
  std::string log_file;
  std::string lcm_url;
  double speed = 1.0;
  double start_s = -1.0;  // < 0: the first event
  bool paused = false;
  bool loop = false;
  double loop_begin_s = 0.0, loop_end_s = 0.0;
  std::vector<std::string> channels;
  double until_s = -1.0;  // < 0: none
  bool exit_at_end = false;
  double duration_s = 0.0;  // 0: none
  bool read_stdin = true;
  bool window = false;
  int width = 1000, height = 260;
  int window_x = -1, window_y = -1;
  std::string title = "rig-replay";
  std::string screenshot_file;
  bool help = false;
};

// False with *error naming the flag, its value and the rule.
bool ParseOptions(int argc, const char* const* argv, Options* options, std::string* error);

extern const char* const kUsage;

}  // namespace rig::replay
