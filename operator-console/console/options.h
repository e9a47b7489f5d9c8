// Command line of operator-console.
//
//   operator-console --roster ROSTER.yaml --key STATION.key [--crane main|tail] [--lcm-url URL]
//                    [--mapping FILE] [--headless] [--scenario SCENARIO.yaml [--script PLAN.yaml]]
//                    [--duration-s N] [--summary OUT.json] [--screenshot OUT.png]
//                    [--dump-figures OUT.txt] [--window WIDTHxHEIGHT] [--window-pos X,Y]
//                    [--gamepad-index N] [--virtual-gamepad FILE]
//   operator-console --replay [--crane main|tail] [--roster ROSTER.yaml] [--lcm-url URL]
//                    [--scenario SCENARIO.yaml] [--headless] [--duration-s N] [--summary OUT.json]
//                    [--screenshot OUT.png] [--dump-figures OUT.txt] [--window WxH] [--window-pos X,Y]
//
//   --replay      show a recorded session that rig-replay plays (console_app.h, replay mode):
//                 listen on its URL (--lcm-url, default transport::kReplayLcmUrl), publish
//                 nothing, no key (--key, --station and --script are refused); with --roster every
//                 packet is verified against the recorded session's roster (signatures and
//                 senders; not their age)
//   --crane       the crane this console drives: main (crane_index 0, default) or tail (1)
//   --roster      the session roster (rig-keys): who may send what, and the session's LCM URL
//   --key         this station's private key file (mode 0600); its id is the station id
//   --station     station_id check: must equal the key's id if given (default: the key's id)
//   --lcm-url     LCM URL; default the roster's (with --replay: kReplayLcmUrl)
//                 (ttl > 1 is refused, see libs/transport/channels.h)
//   --mapping     gamepad mapping (default configs/input/gamepad.yaml; if that default is
//                 missing the built-in mapping is used, an explicit file must exist)
//   --headless    no window: the sticks are neutral, or the script's
//   --script      a plan (configs/plans/*.yaml) run as the scripted trainee; needs --scenario
//   --scenario    the session's scenario: axis limits for the motion panel (maximum rates,
//                 where each axis will stop) and, with --script, the plan's crane names
//   --duration-s  exit after N s of wall time; 0 (default) = until the plan ends (script),
//                 the session ends (headless: world state run_state finished / guard; not with
//                 --replay, whose player may seek back) or the window is closed
//   --summary     counters and final crane state as JSON at exit
//   --screenshot  windowed mode: the last frame as a PNG at exit (for checks and docs)
//   --dump-figures  windowed mode: the text that frame drew, at exit, one line per item
//                 "PANEL | LABEL | TEXT" with the world state's utime and step first
//                 (console/panels.h DrawnText); the same frame as --screenshot's
//   --window      window size in pixels, default 1280x720
//   --window-pos  top-left corner of the window on the screen, pixels (default: centred)
//   --gamepad-index  which game controller drives this console (0 = the first SDL finds);
//                 two stations on one machine use 0 and 1
//   --virtual-gamepad  attach an SDL virtual game controller playing this timeline (tests;
//                 console/virtual_gamepad.h)
#pragma once

#include <string>

namespace rig::console {

struct ConsoleOptions {
  int crane_index = 0;
  std::string crane_name = "main";
  std::string station_id;  // filled with the default by ParseOptions
  std::string lcm_url;     // empty: the roster's URL
  std::string roster_file;
  std::string key_file;
  std::string mapping_file = "configs/input/gamepad.yaml";
  bool mapping_explicit = false;  // --mapping given: a missing file is an error
  bool headless = false;
  std::string script_file;
  std::string scenario_file;
  double duration_s = 0.0;
  std::string summary_file;
  std::string screenshot_file;
  std::string figures_file;  // --dump-figures
  int window_width = 1280;
  int window_height = 720;
  int window_x = -1;  // -1: centred
  int window_y = -1;
  int gamepad_index = 0;
  // Window frames per second (the keyboard and pads are read far more often, see
  // ConsoleAppSettings::input_poll_s). 15: figures still read as live (a crane's load moment
  // indicator shows a few a second), and on a machine that also renders the 3D views in software
  // each console frame costs them about 8 ms of CPU: at 20 the tail crane's cab view showed a
  // key 45-49 ms after it at p99, at 15 37-39 ms (bench/RESULTS.md).
  int max_fps = 15;
  std::string virtual_gamepad_file;
  bool replay = false;  // --replay: listen to rig-replay, publish nothing
  bool help = false;
};

// Parses argv. Returns false with *error naming the flag and what is allowed.
bool ParseOptions(int argc, const char* const* argv, ConsoleOptions* options, std::string* error);

// The usage text above, for --help and errors.
const char* UsageText();

}  // namespace rig::console
