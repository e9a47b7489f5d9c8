#include "spy/units.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace rig::spy {
namespace {

bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() > tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// Longest suffix first: "_rad_s" before "_s", "_m_s" before "_s" and "_m".
const std::pair<const char*, const char*> kSuffixes[] = {
    {"_rad_s", "rad/s"}, {"_m_s", "m/s"}, {"_n_m", "N m"}, {"_rad", "rad"}, {"_deg", "deg"}, {"_pct", "%"},
    {"_hz", "Hz"},       {"_us", "us"},   {"_kg", "kg"},   {"_m", "m"},     {"_n", "N"},     {"_s", "s"},
};

}  // namespace

std::string UnitOf(const std::string& field) {
  if (field == "utime") return "us";
  if (EndsWith(field, "_wxyz")) return "quaternion w, x, y, z";
  if (EndsWith(field, "_fraction")) return "fraction (0..1)";
  for (const auto& [suffix, unit] : kSuffixes) {
    if (!EndsWith(field, suffix)) continue;
    const std::string stem = field.substr(0, field.size() - std::string(suffix).size());
    return std::string(unit) + (EndsWith(stem, "_world") ? ", world frame" : "");
  }
  return "";
}

std::string AlsoAs(const std::string& field, double value) {
  if (!std::isfinite(value)) return "";
  char text[64] = "";
  const std::string unit = UnitOf(field);
  if (unit.rfind("rad/s", 0) == 0) {
    std::snprintf(text, sizeof(text), "= %.3f deg/s", value * 180.0 / M_PI);
  } else if (unit.rfind("rad", 0) == 0) {
    std::snprintf(text, sizeof(text), "= %.2f deg", value * 180.0 / M_PI);
  } else if (unit.rfind("N", 0) == 0 && unit.rfind("N m", 0) != 0) {
    std::snprintf(text, sizeof(text), "= %.1f kN", value * 1e-3);
  } else if (unit == "us") {
    std::snprintf(text, sizeof(text), "= %.3f s", value * 1e-6);
  }
  return text;
}

}  // namespace rig::spy
