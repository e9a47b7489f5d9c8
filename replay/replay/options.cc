#include "replay/options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "replay/playhead.h"
#include "transport/channels.h"

namespace rig::replay {

const char* const kUsage =
    "usage: rig-replay LOG [--lcm-url URL] [--speed X] [--start SIM_S] [--paused] [--loop A,B]\n"
    "                  [--channels A,B] [--until SIM_S] [--exit-at-end] [--duration-s S] [--no-stdin]\n"
    "                  [--window [--width W --height H --window-pos X,Y --title TEXT --screenshot FILE.png]]\n"
    "Plays a recorded session (an lcm-logger file) onto LCM as it was recorded: renderers started\n"
    "with --replay on the same URL show it. Default URL udpm://239.255.76.68:7668?ttl=0.\n";

namespace {

bool Number(const char* text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(*value);
}

bool Pair(const std::string& text, double* a, double* b) {
  const size_t comma = text.find(',');
  return comma != std::string::npos && Number(text.substr(0, comma).c_str(), a) &&
         Number(text.substr(comma + 1).c_str(), b);
}

std::vector<std::string> List(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

bool ParseOptions(int argc, const char* const* argv, Options* o, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto bad = [&](const std::string& rule) {
      *error = flag + (i + 1 < argc ? " '" + std::string(argv[i + 1]) + "'" : "") + ": " + rule;
      return false;
    };
    const bool has_value = i + 1 < argc;
    double x = 0.0, y = 0.0;
    if (flag == "--help" || flag == "-h") {
      o->help = true;
    } else if (flag == "--paused") {
      o->paused = true;
    } else if (flag == "--exit-at-end") {
      o->exit_at_end = true;
    } else if (flag == "--no-stdin") {
      o->read_stdin = false;
    } else if (flag == "--window") {
      o->window = true;
    } else if (flag.rfind("--", 0) == 0 && !has_value) {
      return bad("needs a value (or is unknown)");
    } else if (flag == "--lcm-url") {
      o->lcm_url = argv[++i];
      if (!transport::CheckLcmUrl(o->lcm_url, error)) return false;
    } else if (flag == "--speed") {
      if (!Number(argv[i + 1], &x) || x < Playhead::kMinSpeed || x > Playhead::kMaxSpeed) return bad("from 0.1 to 10");
      o->speed = x;
      ++i;
    } else if (flag == "--start" || flag == "--until" || flag == "--duration-s") {
      if (!Number(argv[i + 1], &x) || x < 0.0) return bad("a time in seconds, 0 or more");
      (flag == "--start" ? o->start_s : flag == "--until" ? o->until_s : o->duration_s) = x;
      ++i;
    } else if (flag == "--loop") {
      if (!Pair(argv[i + 1], &x, &y) || x < 0.0 || y <= x) return bad("A,B: sim seconds, 0 <= A < B");
      o->loop = true;
      o->loop_begin_s = x;
      o->loop_end_s = y;
      ++i;
    } else if (flag == "--channels") {
      o->channels = List(argv[++i]);
    } else if (flag == "--width" || flag == "--height") {
      if (!Number(argv[i + 1], &x) || x < 200 || x > 8192 || x != std::floor(x)) return bad("pixels, 200 to 8192");
      (flag == "--width" ? o->width : o->height) = static_cast<int>(x);
      ++i;
    } else if (flag == "--window-pos") {
      if (!Pair(argv[i + 1], &x, &y) || x < 0 || y < 0) return bad("X,Y: pixels, 0 or more");
      o->window_x = static_cast<int>(x);
      o->window_y = static_cast<int>(y);
      ++i;
    } else if (flag == "--title") {
      o->title = argv[++i];
    } else if (flag == "--screenshot") {
      o->screenshot_file = argv[++i];
    } else if (flag.rfind("--", 0) == 0) {
      *error = "unknown flag " + flag;
      return false;
    } else if (o->log_file.empty()) {
      o->log_file = flag;
    } else {
      *error = "one log only ('" + o->log_file + "' and '" + flag + "')";
      return false;
    }
  }
  if (o->help) return true;
  if (o->log_file.empty()) return *error = "no log given", false;
  if (!o->screenshot_file.empty() && !o->window) return *error = "--screenshot needs --window", false;
  return true;
}

}  // namespace rig::replay
