#include "instructor/actions.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <map>

namespace rig::instructor {
namespace {

// A number option's value: finite, in [lo, hi].
bool Number(const std::string& text, double lo, double hi, double* out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) return false;
  *out = v;
  return true;
}

// Fault kind codes of lcmt_instructor_command.argument (libs/physics/faults.h).
int FaultCode(const std::string& name) {
  static const std::map<std::string, int> kCodes = {{"wind", 1},    {"slip", 2},  {"slew-brake", 3}, {"lmi", 4},
                                                    {"link", 5},    {"latency", 6}, {"stuck", 7},    {"stall", 8},
                                                    {"settle", 9}};
  auto it = kCodes.find(name);
  return it == kCodes.end() ? 0 : it->second;
}

int StickCode(const std::string& name) {
  static const char* const kSticks[] = {"travel", "slew", "luff", "hoist"};
  for (int i = 0; i < 4; ++i) {
    if (name == kSticks[i]) return i;
  }
  return -1;
}

int8_t ActionCode(const std::string& action) {
  static const std::map<std::string, int8_t> kCodes = {{"estop", 1},    {"reset", 2},     {"pause", 3},
                                                       {"resume", 4},   {"snapshot", 5},  {"backtrack", 6},
                                                       {"fault", 7},    {"fault-off", 8}, {"time-scale", 9}};
  auto it = kCodes.find(action);
  return it == kCodes.end() ? 0 : it->second;
}

std::string Range(double lo, double hi) {
  char text[64];
  std::snprintf(text, sizeof text, "[%g, %g]", lo, hi);
  return text;
}

// Fault values in SI: option -> (lo, hi, scale to SI, default; NaN = required).
struct Spec {
  const char* option;
  double lo, hi, scale, fallback;
};

struct Words {
  std::string action, kind, crane = "all", label, stick;
  std::map<std::string, std::string> numbers;
};

std::string Split(const std::vector<std::string>& words, Words* w) {
  static const char* const kNumberOptions[] = {"--speed", "--direction", "--gust",  "--gust-length", "--period",
                                               "--tilt",  "--ramp",      "--axis",  "--in",          "--duration",
                                               "--factor", "--latency",  "--value", "--resistance"};
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& a = words[i];
    const bool has_value = i + 1 < words.size();
    std::string* text = nullptr;
    if (a == "--crane") text = &w->crane;
    else if (a == "--label") text = &w->label;
    else if (a == "--stick") text = &w->stick;
    else if (std::find(std::begin(kNumberOptions), std::end(kNumberOptions), a) != std::end(kNumberOptions)) {
      text = &w->numbers[a];
    } else if (w->action.empty() && a.rfind("--", 0) != 0) {
      w->action = a;
      continue;
    } else if ((w->action == "fault" || w->action == "fault-off" || w->action == "backtrack" ||
                w->action == "time-scale") && w->kind.empty() &&
               a.rfind("--", 0) != 0) {
      w->kind = a;
      continue;
    } else {
      return "unknown argument '" + a + "'";
    }
    if (!has_value) return a + " needs a value";
    *text = words[++i];
  }
  return "";
}

std::string FaultValues(const Words& w, int fault, Action* out) {
  static const Spec kWind[] = {{"--speed", 0, 60, 1, 10}, {"--direction", -360, 360, M_PI / 180.0, 0},
                               {"--gust", 0, 60, 1, 0}, {"--gust-length", 0, 120, 1, 0}};
  static const Spec kSlip[] = {{"--speed", 0.001, 2, 1, 0.05}};
  static const Spec kSettle[] = {{"--tilt", -10, 10, M_PI / 180.0, NAN}, {"--ramp", 0, 3600, 1, 10},
                                 {"--axis", -360, 360, M_PI / 180.0, 0}};
  static const Spec kLatency[] = {{"--latency", 0.001, 5, 1, NAN}};
  static const Spec kStuck[] = {{"--value", -1, 1, 1, NAN}};
  static const Spec kLmi[] = {{"--factor", 0, 10, 1, NAN}};
  static const Spec kSlewBrake[] = {{"--resistance", 1e3, 1e12, 1, 1e8}};
  std::map<std::string, std::string> numbers = w.numbers;
  const Spec* specs = nullptr;
  size_t count = 0, first = 0;
  switch (fault) {
    case 1: specs = kWind, count = std::size(kWind); break;
    case 2: specs = kSlip, count = 1; break;
    case 3: specs = kSlewBrake, count = 1; break;
    case 6: specs = kLatency, count = 1; break;
    case 9: specs = kSettle, count = std::size(kSettle); break;
    case 7: {  // stuck: the stick, then its value
      const int s = StickCode(w.stick);
      if (s < 0) return "fault stuck needs --stick travel|slew|luff|hoist";
      out->values[0] = s;
      specs = kStuck, count = 1, first = 1;
      break;
    }
    case 4:  // LMI sensor: frozen without --factor, scaled with it
      out->values[0] = numbers.count("--factor") != 0 ? 1 : 0;
      if (out->values[0] == 1) specs = kLmi, count = 1;
      first = 1;
      break;
    default: break;
  }
  for (size_t k = 0; k < count; ++k) {
    const Spec& sp = specs[k];
    double v = sp.fallback;
    auto it = numbers.find(sp.option);
    if (it != numbers.end()) {
      if (!Number(it->second, sp.lo, sp.hi, &v)) {
        return std::string(sp.option) + " '" + it->second + "': expected a number in " + Range(sp.lo, sp.hi);
      }
      numbers.erase(it);
    } else if (std::isnan(v)) {
      return "fault " + w.kind + " needs " + sp.option;
    }
    out->values[first + k] = v * sp.scale;
  }
  const char* const kTiming[] = {"--in", "--duration", "--period"};
  for (int k = 0; k < (fault == 1 ? 3 : 2); ++k) {
    auto it = numbers.find(kTiming[k]);
    if (it == numbers.end()) continue;
    if (!Number(it->second, 0, 86400, &out->timing_s[k])) {
      return std::string(kTiming[k]) + " '" + it->second + "': expected seconds in [0, 86400]";
    }
    numbers.erase(it);
  }
  if (!numbers.empty()) return numbers.begin()->first + " does not apply to fault " + w.kind;
  return "";
}

}  // namespace

std::string ParseAction(const std::vector<std::string>& words, Action* out) {
  *out = Action{};
  for (const std::string& word : words) out->words += (out->words.empty() ? "" : " ") + word;
  Words w;
  if (std::string why = Split(words, &w); !why.empty()) return why;
  out->code = ActionCode(w.action);
  if (out->code == 0) return w.action.empty() ? "no action" : "unknown action '" + w.action + "'";
  const int crane = w.crane == "main" ? 0 : w.crane == "tail" ? 1 : w.crane == "all" ? -1 : -2;
  if (crane == -2) return "--crane '" + w.crane + "': expected main, tail or all";
  out->crane_index = static_cast<int8_t>(crane);
  const bool fault_action = out->code == 7 || out->code == 8;
  if (!fault_action && !w.numbers.empty()) return w.numbers.begin()->first + " applies to faults only";
  if (!w.label.empty() && out->code != 5) return "--label applies to snapshot only";
  if (w.label.size() > 48) return "--label: at most 48 characters";
  if (!w.stick.empty() && !(out->code == 7 && w.kind == "stuck")) return "--stick applies to fault stuck only";
  out->text = w.label;
  if (out->code == 6) {
    double n = 0;
    if (w.kind == "last") out->argument = -1;
    else if (w.kind == "start") out->argument = 0;
    else if (Number(w.kind, 1, 1e9, &n) && n == std::floor(n)) out->argument = static_cast<int32_t>(n);
    else return "backtrack: expected a snapshot number, 'last' or 'start' (the session's start)";
    return "";
  }
  if (out->code == 9) {
    if (!Number(w.kind, 0.01, 100, &out->values[0])) return "time-scale: expected sim seconds per wall second in [0.01, 100]";
    return "";
  }
  if (!fault_action) return "";
  out->argument = FaultCode(w.kind);
  if (out->argument == 0) return "fault: expected wind, slip, slew-brake, stall, settle, lmi, link, latency or stuck";
  if (out->code == 8) return w.numbers.empty() ? "" : w.numbers.begin()->first + " does not apply to fault-off";
  if (out->argument != 1 && crane < 0) return "fault " + w.kind + " needs --crane main|tail";
  return FaultValues(w, out->argument, out);
}

crane_msgs::lcmt_instructor_command ToCommand(const Action& a, int64_t sequence, int64_t utime_us,
                                              const std::string& station_id) {
  crane_msgs::lcmt_instructor_command m{};
  m.utime = utime_us;
  m.sequence = sequence;
  m.station_id = station_id;
  m.action = a.code;
  m.crane_index = a.crane_index;
  m.argument = a.argument;
  for (int k = 0; k < 4; ++k) m.values[k] = a.values[k];
  for (int k = 0; k < 3; ++k) m.timing_s[k] = a.timing_s[k];
  m.text = a.text;
  return m;
}

}  // namespace rig::instructor
