#include "spy/options.h"

#include <cmath>
#include <cstdlib>

namespace rig::spy {

const char* const kUsage =
    "usage: rig-spy-window LOG | --live [--lcm-url URL]  [--roster ROSTER.yaml] [--channel NAME]...\n"
    "                      [--python PATH] [--spy-script PATH] [--width W --height H --window-pos X,Y\n"
    "                      --title TEXT] [--select CHANNEL] [--open-depth N] [--duration-s S]\n"
    "                      [--screenshot FILE.png] [--stream-copy FILE]\n"
    "The channel spy's window: every channel with type, messages, rate, sizes, refusals by reason and\n"
    "senders, and the selected channel's last message as a tree of fields with their units. The\n"
    "decoding is tools/rig_spy.py's (run as a child with --stream); without a display run that in a\n"
    "terminal with the same arguments. Exit 0, 1 when the spy died (its last lines on stderr are\n"
    "shown and printed) or a file cannot be written, 2 on a bad command line or without a display.\n";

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

// One word for a shell: quoted unless it is plain.
std::string ShellWord(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                              "_-./:=+,@%") == std::string::npos) {
    return word;
  }
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// What the spy reads, its own flags.
std::vector<std::string> SpyArguments(const Options& o) {
  std::vector<std::string> args;
  if (o.live) {
    args.push_back("--live");
  } else {
    args.push_back(o.log_file);
  }
  if (!o.lcm_url.empty()) args.insert(args.end(), {"--lcm-url", o.lcm_url});
  if (!o.roster_file.empty()) args.insert(args.end(), {"--roster", o.roster_file});
  for (const std::string& c : o.channels) args.insert(args.end(), {"--channel", c});
  return args;
}

}  // namespace

std::string DefaultSpyScript() { return RIG_SPY_SCRIPT; }

std::vector<std::string> SpyCommand(const Options& o) {
  std::vector<std::string> command = {o.python, o.spy_script.empty() ? DefaultSpyScript() : o.spy_script};
  for (const std::string& a : SpyArguments(o)) command.push_back(a);
  command.push_back("--stream");
  return command;
}

std::string TerminalCommand(const Options& o) {
  std::string line = ShellWord(o.python) + " " + ShellWord(o.spy_script.empty() ? DefaultSpyScript() : o.spy_script);
  for (const std::string& a : SpyArguments(o)) line += " " + ShellWord(a);
  return line;
}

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
    } else if (flag == "--live") {
      o->live = true;
    } else if (flag.rfind("--", 0) == 0 && !has_value) {
      return bad("needs a value (or is unknown)");
    } else if (flag == "--lcm-url") {
      o->lcm_url = argv[++i];
      if (o->lcm_url.rfind("udpm://", 0) != 0) return *error = "--lcm-url '" + o->lcm_url + "': a udpm:// URL", false;
    } else if (flag == "--roster") {
      o->roster_file = argv[++i];
    } else if (flag == "--channel") {
      o->channels.push_back(argv[++i]);
    } else if (flag == "--python") {
      o->python = argv[++i];
    } else if (flag == "--spy-script") {
      o->spy_script = argv[++i];
    } else if (flag == "--width" || flag == "--height") {
      if (!Number(argv[i + 1], &x) || x < 200 || x > 8192 || x != std::floor(x)) return bad("pixels, 200 to 8192");
      (flag == "--width" ? o->width : o->height) = static_cast<int>(x);
      ++i;
    } else if (flag == "--window-pos") {
      if (!Pair(argv[i + 1], &x, &y) || x < 0 || y < 0 || x > 16384 || y > 16384) {
        return bad("X,Y: pixels, 0 to 16384");
      }
      o->window_x = static_cast<int>(x);
      o->window_y = static_cast<int>(y);
      ++i;
    } else if (flag == "--title") {
      o->title = argv[++i];
    } else if (flag == "--select") {
      o->select_channel = argv[++i];
    } else if (flag == "--open-depth") {
      if (!Number(argv[i + 1], &x) || x < 0 || x > 8 || x != std::floor(x)) return bad("a whole number, 0 to 8");
      o->open_depth = static_cast<int>(x);
      ++i;
    } else if (flag == "--duration-s") {
      if (!Number(argv[i + 1], &x) || x <= 0.0) return bad("a time in seconds, more than 0");
      o->duration_s = x;
      ++i;
    } else if (flag == "--screenshot") {
      o->screenshot_file = argv[++i];
    } else if (flag == "--stream-copy") {
      o->stream_copy_file = argv[++i];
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
  if (o->log_file.empty() == !o->live) {
    *error = o->live ? "--live and a log '" + o->log_file + "': one of them" : "give a LOG or --live";
    return false;
  }
  if (!o->lcm_url.empty() && !o->live) return *error = "--lcm-url needs --live", false;
  return true;
}

}  // namespace rig::spy
