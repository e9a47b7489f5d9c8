#include "render/options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rig::render {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) {
    return false;
  }
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && std::isfinite(*value);
}

}  // namespace

const char* UsageText() {
  return "usage: render-proc [--headless] [--roster FILE --key FILE] [--log FILE | --replay] [--lcm-url URL]\n"
         "                   [--screenshot FILE.png --at SIM_SECONDS] [--timeout-s S]\n"
         "                   [--bench SECONDS [--bench-times FILE]] [--width 1280] [--height 720]\n"
         "                   [--camera orbit|cab-main|cab-tail|hook-main|hook-tail|free|setdown]\n"
         "                   [--orbit-distance M] [--orbit-yaw-deg DEG] [--orbit-pitch-deg DEG]\n"
         "                   [--ibeam-distance M] [--ibeam-above-px PX] [--line-below-px PX]\n"
         "                   [--chunk-members N (0 = automatic)]\n"
         "                   [--speed X] [--title TEXT] [--window-pos X,Y]\n"
         "                   [--station NAME] [--no-hud] [--max-fps N (60; 0 = no cap)]\n"
         "                   [--frame-log FILE (per frame: present us, drawn state utime, ...)]\n"
         "Window keys: 1 orbit, 2 cab-main, 3 cab-tail, 4 hook-main, 5 hook-tail, 6 free (WASD/QE fly),\n"
         "7 set-down (frames the foundation); in a cab J/L and I/K (or a left drag) look around, O looks\n"
         "ahead again; elsewhere a left drag orbits, the wheel zooms; Esc quits.\n";
}

bool ParseOptions(int argc, const char* const* argv, Options* o, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      o->help = true;
      continue;
    }
    if (flag == "--headless") {
      o->headless = true;
      continue;
    }
    if (flag == "--no-hud") {
      o->hud = false;
      continue;
    }
    if (flag == "--replay") {
      o->replay = true;
      continue;
    }
    if (i + 1 >= argc) {
      *error = flag.rfind("--", 0) == 0 ? flag + " needs a value" : "unexpected argument '" + flag + "'";
      return false;
    }
    const std::string value = argv[++i];
    double number = 0.0;
    // Parses the value as a number in [lo, hi] or fails naming flag, value and range.
    auto numeric = [&](double lo, double hi) {
      if (ParseDouble(value, &number) && number >= lo && number <= hi) {
        return true;
      }
      *error = flag + " " + value + ": must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
      return false;
    };
    if (flag == "--lcm-url") {
      o->lcm_url = value;
    } else if (flag == "--log") {
      o->log_file = value;
    } else if (flag == "--roster") {
      o->roster_file = value;
    } else if (flag == "--key") {
      o->key_file = value;
    } else if (flag == "--screenshot") {
      o->screenshot_file = value;
    } else if (flag == "--at") {
      if (!numeric(0.0, 1e9)) {
        return false;
      }
      o->at_s = number;
    } else if (flag == "--timeout-s") {
      if (!numeric(0.1, 1e6)) {
        return false;
      }
      o->timeout_s = number;
    } else if (flag == "--bench") {
      if (!numeric(0.1, 1e5)) {
        return false;
      }
      o->bench_s = number;
    } else if (flag == "--bench-times") {
      o->bench_times_file = value;
    } else if (flag == "--frame-log") {
      o->frame_log_file = value;
    } else if (flag == "--width") {
      if (!numeric(16, 8192)) {
        return false;
      }
      o->width = static_cast<int>(number);
    } else if (flag == "--height") {
      if (!numeric(16, 8192)) {
        return false;
      }
      o->height = static_cast<int>(number);
    } else if (flag == "--camera") {
      if (!ParseCameraMode(value, &o->camera)) {
        *error = "--camera " + value + ": must be one of orbit, cab-main, cab-tail, hook-main, hook-tail, free, setdown";
        return false;
      }
    } else if (flag == "--orbit-distance") {
      if (!numeric(0.0, 1e5)) {
        return false;
      }
      o->orbit.distance_m = static_cast<float>(number);
    } else if (flag == "--orbit-yaw-deg") {
      if (!numeric(-3600.0, 3600.0)) {
        return false;
      }
      o->orbit.yaw_rad = static_cast<float>(number * kDegToRad);
    } else if (flag == "--orbit-pitch-deg") {
      if (!numeric(-89.0, 89.0)) {
        return false;
      }
      o->orbit.pitch_rad = static_cast<float>(number * kDegToRad);
    } else if (flag == "--ibeam-distance") {
      if (!numeric(0.0, 1e5)) {
        return false;
      }
      o->ibeam_distance_m = static_cast<float>(number);
    } else if (flag == "--ibeam-above-px") {
      if (!numeric(0.0, 1000.0)) {
        return false;
      }
      o->ibeam_above_px = static_cast<float>(number);
    } else if (flag == "--line-below-px") {
      if (!numeric(0.0, 100.0)) {
        return false;
      }
      o->line_below_px = static_cast<float>(number);
    } else if (flag == "--chunk-members") {
      if (!numeric(0, 1e6)) {
        return false;
      }
      if (number != std::floor(number)) {
        *error = "--chunk-members: expected a whole number of members (0 = automatic)";
        return false;
      }
      o->chunk_members = static_cast<int>(number);
    } else if (flag == "--title") {
      if (value.empty() || value.size() > 200) {
        *error = "--title: expected 1 to 200 characters";
        return false;
      }
      o->title = value;
    } else if (flag == "--station") {
      if (value.empty() || value.size() > 64) {
        *error = "--station: expected 1 to 64 characters";
        return false;
      }
      o->station = value;
    } else if (flag == "--window-pos") {
      int x = 0, y = 0;
      char tail = 0;
      if (std::sscanf(value.c_str(), "%d,%d%c", &x, &y, &tail) != 2 || x < 0 || y < 0 || x > 16384 || y > 16384) {
        *error = "--window-pos " + value + ": expected X,Y in pixels within 0..16384";
        return false;
      }
      o->window_x = x;
      o->window_y = y;
    } else if (flag == "--max-fps") {
      if (!numeric(0.0, 1000.0)) {
        return false;
      }
      o->max_fps = number;
    } else if (flag == "--speed") {
      if (!numeric(0.01, 1000.0)) {
        return false;
      }
      o->speed = number;
    } else {
      *error = "unknown flag '" + flag + "'";
      return false;
    }
  }
  if (!o->screenshot_file.empty() && o->at_s < 0.0) {
    *error = "--screenshot needs --at SIM_SECONDS";
    return false;
  }
  if (o->screenshot_file.empty() && o->at_s >= 0.0) {
    *error = "--at is only meaningful with --screenshot FILE.png";
    return false;
  }
  if (!o->screenshot_file.empty() && o->bench_s > 0.0) {
    *error = "--screenshot and --bench cannot be combined";
    return false;
  }
  if (!o->screenshot_file.empty() && !o->frame_log_file.empty()) {
    *error = "--frame-log logs the frame loop; a --screenshot draws one frame and has none";
    return false;
  }
  if (o->replay && (!o->log_file.empty() || !o->key_file.empty())) {
    *error = "--replay listens to rig-replay and only reads: no --log, no --key (--roster checks the signatures)";
    return false;
  }
  if (o->log_file.empty() && !o->replay && o->bench_s <= 0.0 && !o->help &&
      (o->roster_file.empty() || o->key_file.empty())) {
    *error = "live input needs --roster and --key (every message is signed; make a session with rig-keys)";
    return false;
  }
  if (!o->key_file.empty() && o->roster_file.empty()) {
    *error = "--key needs --roster";
    return false;
  }
  if (!o->log_file.empty() && !o->lcm_url.empty()) {
    *error = "--log replays a file; --lcm-url is for live input: give one of them";
    return false;
  }
  return true;
}

}  // namespace rig::render
