#include "console/options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rig::console {

const char* UsageText() {
  return "usage: operator-console --roster ROSTER.yaml --key STATION.key [--crane main|tail]\n"
         "                        [--station NAME] [--lcm-url URL]\n"
         "                        [--mapping FILE] [--headless]\n"
         "                        [--scenario SCENARIO.yaml [--script PLAN.yaml]]\n"
         "                        [--duration-s N] [--summary OUT.json] [--screenshot OUT.png]\n"
         "                        [--dump-figures OUT.txt] [--window WIDTHxHEIGHT] [--window-pos X,Y]\n"
         "                        [--gamepad-index N] [--virtual-gamepad FILE] [--max-fps N (15)]\n"
         "       operator-console --replay [--crane main|tail] [--roster ROSTER.yaml] [--lcm-url URL]\n"
         "                        [--scenario SCENARIO.yaml] [--headless] [--duration-s N] [--summary OUT.json]\n"
         "                        [--screenshot OUT.png] [--dump-figures OUT.txt] [--window WxH] [--window-pos X,Y]\n"
         "  --replay: show a session that rig-replay plays back (default URL udpm://239.255.76.68:7668?ttl=0);\n"
         "            nothing is sent, no key is taken; --roster verifies the recorded signatures.\n"
         "Keys: C = claim the crane, X = release it, Space = dead-man (hold),\n"
         "      W/S hoist up/down, A/D slew left/right, Up/Down boom up/down,\n"
         "      Left/Right travel back/forward, Shift = fine (30 %),\n"
         "      E = e-stop (latches), Backspace held 1 s = e-stop reset, T = tie, R = release,\n"
         "      F1 = help, Esc = close (asks first).\n"
         "Exit: 0 done, 1 bad file, 2 bad arguments, 3 LCM or window could not be opened,\n"
         "      4 plan failed, 5 plan did not finish (duration elapsed or interrupted).\n";
}

bool ParseOptions(int argc, const char* const* argv, ConsoleOptions* o, std::string* error) {
  *o = ConsoleOptions();
  auto fail = [error](const std::string& text) {
    *error = text;
    return false;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    std::string v;
    const bool takes_value = a == "--crane" || a == "--station" || a == "--lcm-url" || a == "--mapping" ||
                             a == "--roster" || a == "--key" ||
                             a == "--script" || a == "--scenario" || a == "--duration-s" || a == "--summary" ||
                             a == "--screenshot" || a == "--dump-figures" || a == "--window" || a == "--window-pos" ||
                             a == "--gamepad-index" || a == "--virtual-gamepad" || a == "--max-fps";
    if (takes_value && !value(&v)) return fail(a + " needs a value");
    if (a == "--crane") {
      if (v == "main") {
        o->crane_index = 0;
      } else if (v == "tail") {
        o->crane_index = 1;
      } else {
        return fail("--crane '" + v + "': expected main or tail");
      }
      o->crane_name = v;
    } else if (a == "--station") {
      if (v.empty() || v.size() > 64) return fail("--station: expected 1 to 64 characters");
      o->station_id = v;
    } else if (a == "--lcm-url") {
      o->lcm_url = v;
    } else if (a == "--roster") {
      o->roster_file = v;
    } else if (a == "--key") {
      o->key_file = v;
    } else if (a == "--mapping") {
      o->mapping_file = v;
      o->mapping_explicit = true;
    } else if (a == "--headless") {
      o->headless = true;
    } else if (a == "--script") {
      o->script_file = v;
    } else if (a == "--scenario") {
      o->scenario_file = v;
    } else if (a == "--duration-s") {
      char* end = nullptr;
      o->duration_s = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(o->duration_s) || o->duration_s < 0.0 ||
          o->duration_s > 1e6) {
        return fail("--duration-s '" + v + "': expected seconds in [0, 1e6]");
      }
    } else if (a == "--summary") {
      o->summary_file = v;
    } else if (a == "--screenshot") {
      o->screenshot_file = v;
    } else if (a == "--dump-figures") {
      o->figures_file = v;
    } else if (a == "--window") {
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(v.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 320 || h < 240 || w > 7680 || h > 4320) {
        return fail("--window '" + v + "': expected WIDTHxHEIGHT within 320x240 .. 7680x4320");
      }
      o->window_width = w;
      o->window_height = h;
    } else if (a == "--window-pos") {
      int x = 0, y = 0;
      char tail = 0;
      if (std::sscanf(v.c_str(), "%d,%d%c", &x, &y, &tail) != 2 || x < 0 || y < 0 || x > 16384 || y > 16384) {
        return fail("--window-pos '" + v + "': expected X,Y in pixels within 0..16384");
      }
      o->window_x = x;
      o->window_y = y;
    } else if (a == "--gamepad-index") {
      char tail = 0;
      if (std::sscanf(v.c_str(), "%d%c", &o->gamepad_index, &tail) != 1 || o->gamepad_index < 0 ||
          o->gamepad_index > 15) {
        return fail("--gamepad-index '" + v + "': expected 0..15");
      }
    } else if (a == "--max-fps") {
      char tail = 0;
      if (std::sscanf(v.c_str(), "%d%c", &o->max_fps, &tail) != 1 || o->max_fps < 5 || o->max_fps > 120) {
        return fail("--max-fps '" + v + "': expected frames per second in 5..120");
      }
    } else if (a == "--virtual-gamepad") {
      o->virtual_gamepad_file = v;
    } else if (a == "--replay") {
      o->replay = true;
    } else if (a == "--help" || a == "-h") {
      o->help = true;
    } else {
      return fail("unknown argument '" + a + "'");
    }
  }
  if (o->help) return true;
  if (o->replay) {
    // A replay console only listens: nothing it could sign, no crane it could drive.
    if (!o->key_file.empty()) {
      return fail("--replay takes no --key: a replay console sends nothing (--roster alone checks the recorded "
                  "signatures)");
    }
    if (!o->script_file.empty()) {
      return fail("--replay takes no --script: a recorded session cannot be driven (drop --script)");
    }
    if (!o->station_id.empty()) {
      return fail("--replay takes no --station: a replay console sends nothing in any station's name");
    }
  } else if (o->roster_file.empty() || o->key_file.empty()) {
    return fail("--roster and --key are required: every message is signed (make a session with rig-keys new-session)");
  }
  if (!o->script_file.empty() && o->scenario_file.empty()) {
    return fail("--script needs --scenario (the plan's crane names and axis limits)");
  }
  if (o->headless && !o->screenshot_file.empty()) {
    return fail("--screenshot needs a window (drop --headless)");
  }
  if (o->headless && !o->figures_file.empty()) {
    return fail("--dump-figures needs a window (drop --headless): it writes what a frame drew");
  }
  if (o->headless && !o->virtual_gamepad_file.empty()) {
    return fail("--virtual-gamepad needs a window (drop --headless)");
  }
  return true;
}

}  // namespace rig::console
