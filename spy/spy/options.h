// rig-spy-window's command line:
//   rig-spy-window LOG | --live [--lcm-url URL]   what the spy reads (tools/rig_spy.py's own
//                          flags, passed on; a log that lcm-logger is still writing is followed)
//   --roster ROSTER.yaml   verify every message against the session roster (rig_spy.py --roster)
//   --channel NAME         only this channel (repeatable; rig_spy.py --channel)
//   --python PATH          the Python that runs the spy (default python3, found on PATH)
//   --spy-script PATH      the spy (default: tools/rig_spy.py of the source tree this was built from)
//   --width 1280 --height 800 --window-pos X,Y --title TEXT   the window (pixels; default centred)
//   --select CHANNEL       the channel whose last message is shown first (default world_state if
//                          it is there, else the first one)
//   --open-depth N         levels of the message tree open at first sight, 0 to 8 (default 1:
//                          the message's own structs and arrays show their elements)
//   --duration-s S         exit after S s of wall time (a bound for scripts); with it a dead spy
//                          ends the program at once instead of when the window is closed
//   --screenshot FILE.png  the last frame, at exit
//   --stream-copy FILE     every line taken from the spy, as it came, one per line (for tests)
#pragma once

#include <string>
#include <vector>

namespace rig::spy {

struct Options {
  // What the spy reads.
  std::string log_file;
  bool live = false;
  std::string lcm_url;  // "": the spy's default (LCM_DEFAULT_URL or the rig's group)
  std::string roster_file;
  std::vector<std::string> channels;
  // The child.
  std::string python = "python3";
  std::string spy_script;  // "": DefaultSpyScript()
  // The window.
  int width = 1280, height = 800;
  int window_x = -1, window_y = -1;  // < 0: centred
  std::string title = "rig-spy-window";
  std::string select_channel;
  int open_depth = 1;
  double duration_s = 0.0;  // 0: until the window is closed
  std::string screenshot_file;
  std::string stream_copy_file;
  bool help = false;
};

// False with *error naming the flag, its value and the rule.
bool ParseOptions(int argc, const char* const* argv, Options* options, std::string* error);

// tools/rig_spy.py of the source tree this program was built from.
std::string DefaultSpyScript();

// The child's command line: python, the spy, what it reads, --stream.
std::vector<std::string> SpyCommand(const Options& options);

// The same spy for a terminal (no --stream), one line for a message: what to run without a display.
std::string TerminalCommand(const Options& options);

extern const char* const kUsage;

}  // namespace rig::spy
