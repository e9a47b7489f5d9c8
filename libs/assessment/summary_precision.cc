#include "assessment/summary_precision.h"

#include <cmath>
#include <string>

namespace rig::assessment {
namespace {

constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
constexpr int kMaxDecimals = 15;
constexpr double kExactIntegers = 4503599627370496.0;  // 2^52: from here a double has no fraction

struct Rule {
  std::string_view name;
  int digits;
  bool significant;
};

Precision Of(const Rule& r) { return Precision{r.digits, r.significant, r.name.data()}; }

// Whole keys whose meaning overrides their unit's row. Names are literals: rule points at them.
constexpr Rule kExact[] = {
    {"max_joint_error_m", 3, true},
    {"by_m", 3, true},
    {"dt_s", 6, false},
    {"depth_m", 4, false},
    {"deepest_clash_m", 4, false},
    {"share", 3, false},
    {"peak_main_share", 3, false},
    {"real_time_factor", 2, false},
    {"time_scale", 3, false},
    {"score", 1, false},
    {"score_before_set_down", 1, false},
    {"penalty", 1, false},
};

// Unit suffixes, the longer ones that end like a shorter one first (_m_s before _s).
constexpr Rule kSuffix[] = {
    {"_m_s2", 3, false}, {"_m_s", 3, false}, {"_deg_s2", 3, false}, {"_deg_s", 3, false},
    {"_kN", 1, false},   {"_ms", 1, false},  {"_pct", 2, false},    {"_deg", 2, false},
    {"_s", 3, false},    {"_t", 2, false},   {"_m", 3, false},
};

// The assessment breakdown's unit texts.
constexpr Rule kUnit[] = {
    {"unit s", 3, false},     {"unit m", 3, false},  {"unit deg", 2, false}, {"unit m/s", 3, false},
    {"unit deg/s", 3, false}, {"unit kN", 1, false}, {"unit t", 2, false},   {"unit count", 0, false},
};

bool EndsWith(std::string_view text, std::string_view end) {
  return text.size() >= end.size() && text.substr(text.size() - end.size()) == end;
}

void Walk(nlohmann::json* j, std::string_view key, std::string_view unit) {
  if (j->is_number_float()) {
    *j = RoundTo(j->get<double>(), PrecisionOf(key, unit));
  } else if (j->is_array()) {
    for (nlohmann::json& element : *j) Walk(&element, key, unit);
  } else if (j->is_object()) {
    const auto u = j->find("unit");
    const std::string unit_text = u != j->end() && u->is_string() ? u->get<std::string>() : std::string();
    for (auto it = j->begin(); it != j->end(); ++it) Walk(&it.value(), it.key(), unit_text);
  }
}

}  // namespace

Precision PrecisionOf(std::string_view key, std::string_view unit) {
  if (key == "value" && !unit.empty()) {
    if (unit.front() == '%') return Precision{2, false, "unit %"};
    for (const Rule& r : kUnit) {
      if (r.name.substr(5) == unit) return Of(r);
    }
    return Precision{};
  }
  for (const Rule& r : kExact) {
    if (key == r.name) return Of(r);
  }
  for (const Rule& r : kSuffix) {
    if (EndsWith(key, r.name)) return Of(r);
  }
  return Precision{};
}

double RoundHalfAwayFromZero(double x, int decimals) {
  if (!std::isfinite(x) || decimals < 0 || decimals > kMaxDecimals) return x;
  const double scale = kPowersOfTen[decimals];
  const double scaled = x * scale;
  if (std::abs(scaled) >= kExactIntegers) return x;
  // std::round rounds halfway cases away from zero; the division by an exact power of ten gives
  // the double nearest to the decimal, which JSON writers print with no more digits.
  return std::round(scaled) / scale;
}

double RoundSignificant(double x, int digits) {
  if (!std::isfinite(x) || x == 0.0 || digits < 1 || digits > kMaxDecimals) return x;
  const int decimals = digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(x))));
  if (decimals >= 0 && decimals <= kMaxDecimals) return RoundHalfAwayFromZero(x, decimals);
  if (decimals < 0) {
    if (-decimals > kMaxDecimals) return x;
    const double scale = kPowersOfTen[-decimals];
    return std::round(x / scale) * scale;
  }
  // A residue below about 1e-12: past the table; std::pow gives 10^decimals (exact up to 1e22).
  const double scale = std::pow(10.0, decimals);
  return std::isfinite(scale) ? std::round(x * scale) / scale : x;
}

double RoundTo(double x, const Precision& precision) {
  const double r =
      precision.significant ? RoundSignificant(x, precision.digits) : RoundHalfAwayFromZero(x, precision.digits);
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

void RoundForPeople(nlohmann::json* j) { Walk(j, "", ""); }

}  // namespace rig::assessment
