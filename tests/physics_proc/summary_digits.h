// Checks on the text of a written summary JSON, for the tests of every summary writer
// (physics-proc, operator-console): no number shows more digits than the precision of its key
// (assessment/summary_precision.h), none fell to the "default" row (a float whose key names no
// unit), and no number literal in the raw text has 7 or more digits after the point.
// Header-only test support.
#pragma once

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "assessment/summary_precision.h"

namespace rig::summary_digits {

// Digits after the point a JSON number text shows, trailing zeros not counted: "16.0" 0,
// "0.125" 3, "4.07e-07" 9, "1e-05" 5, "1200.0" 0.
inline int DecimalsShown(const std::string& text) {
  const size_t e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  const size_t dot = mantissa.find('.');
  std::string fraction = dot == std::string::npos ? "" : mantissa.substr(dot + 1);
  while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
  return std::max(0, static_cast<int>(fraction.size()) - exponent);
}

// Significant digits a JSON number text shows: "4.07e-07" 3, "1200.0" 2, "0.0" 0, "-0.0125" 3.
inline int SignificantShown(const std::string& text) {
  std::string digits;
  for (char c : text.substr(0, text.find_first_of("eE"))) {
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  }
  const size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 0;
  const size_t last = digits.find_last_not_of('0');
  return static_cast<int>(last - first + 1);
}

struct Report {
  int floats = 0;                          // floating-point numbers seen
  std::vector<std::string> too_many;       // "path = text (rule, digits)"
  std::vector<std::string> by_default;     // paths of floats whose key names no unit
  std::vector<std::string> long_literals;  // raw-text literals with >= 7 decimals
};

namespace internal {

inline void Walk(const nlohmann::json& j, const std::string& path, const std::string& key, const std::string& unit,
                 Report* r) {
  if (j.is_number_float()) {
    ++r->floats;
    const assessment::Precision p = assessment::PrecisionOf(key, unit);
    const std::string text = j.dump();  // the writer's own serialiser: the file's text
    const int shown = p.significant ? SignificantShown(text) : DecimalsShown(text);
    if (shown > p.digits) {
      r->too_many.push_back(path + " = " + text + " (" + p.rule + ", " + std::to_string(p.digits) +
                            (p.significant ? " significant)" : " decimals)"));
    }
    if (std::string(p.rule) == "default") r->by_default.push_back(path + " = " + text);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) Walk(j[i], path + "[" + std::to_string(i) + "]", key, unit, r);
  } else if (j.is_object()) {
    const auto u = j.find("unit");
    const std::string unit_text = u != j.end() && u->is_string() ? u->get<std::string>() : std::string();
    for (auto it = j.begin(); it != j.end(); ++it) Walk(it.value(), path + "." + it.key(), it.key(), unit_text, r);
  }
}

}  // namespace internal

// Parses `text` (throws nlohmann::json::parse_error if it is no JSON) and reports.
inline Report Check(const std::string& text) {
  Report r;
  internal::Walk(nlohmann::json::parse(text), "", "", "", &r);
  // Outside strings, "key": 1.2345678 and array elements; strings hold no such pattern here
  // (plan logs print figures with at most 3 decimals).
  static const std::regex kLong(R"([:\[,]\s*-?[0-9]+\.[0-9]{7,})");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kLong); it != std::sregex_iterator(); ++it) {
    r.long_literals.push_back(it->str());
  }
  return r;
}

}  // namespace rig::summary_digits
