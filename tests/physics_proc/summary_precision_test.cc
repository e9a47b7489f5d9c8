// The summary physics-proc writes is for people: every number carries the digits its unit calls
// for (assessment/summary_precision.h), rounded half away from zero, and no more. Checked on the
// rounding itself, on the precision of each key the writers use, and on the text of a summary
// written from a real (short) headless run.
#include "assessment/summary_precision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "config/rig_config.h"
#include "physics-proc/headless.h"
#include "summary_digits.h"

namespace rig::physics_proc {
namespace {

using assessment::Precision;
using assessment::PrecisionOf;
using assessment::RoundHalfAwayFromZero;
using assessment::RoundSignificant;
using assessment::RoundTo;

const std::string kSource = RIG_SOURCE_DIR;

TEST(SummaryPrecisionTest, HalvesRoundAwayFromZero) {
  // Exact binary halves, so the rule and not the representation decides.
  EXPECT_EQ(RoundHalfAwayFromZero(0.125, 2), 0.13);
  EXPECT_EQ(RoundHalfAwayFromZero(-0.125, 2), -0.13);
  EXPECT_EQ(RoundHalfAwayFromZero(2.5, 0), 3.0) << "not to even (2)";
  EXPECT_EQ(RoundHalfAwayFromZero(-2.5, 0), -3.0);
  EXPECT_EQ(RoundHalfAwayFromZero(0.0625, 3), 0.063);
  EXPECT_EQ(RoundHalfAwayFromZero(1.0 / 1024, 3), 0.001) << "0.0009765625";
  EXPECT_EQ(RoundHalfAwayFromZero(0.4999, 0), 0.0);
  EXPECT_EQ(RoundHalfAwayFromZero(15.999999999999995, 3), 16.0);
  EXPECT_EQ(RoundHalfAwayFromZero(191.09900000000002, 3), 191.099);
  EXPECT_EQ(RoundSignificant(4.073362513523656e-07, 3), 4.07e-07);
  EXPECT_EQ(RoundSignificant(-0.00012345, 2), -0.00012);
  EXPECT_EQ(RoundSignificant(123456.0, 3), 123000.0);
  EXPECT_EQ(RoundHalfAwayFromZero(1e9, 2), 1e9) << "a 'not rated' 1e9 % stays";
  EXPECT_TRUE(std::isnan(RoundHalfAwayFromZero(std::nan(""), 2)));
  EXPECT_EQ(RoundHalfAwayFromZero(1e300, 3), 1e300) << "beyond 2^52 there is no fraction to round";
  // Nothing rounds to a signed zero.
  const double zero = RoundTo(-1.4033418597069752e-14, PrecisionOf("slew_deg"));
  EXPECT_EQ(zero, 0.0);
  EXPECT_FALSE(std::signbit(zero));
  EXPECT_EQ(nlohmann::json(zero).dump(), "0.0");
}

TEST(SummaryPrecisionTest, EachKeyOfTheWritersHasTheRowOfItsUnit) {
  struct Row {
    const char* key;
    const char* unit;
    int digits;
    bool significant;
  };
  const Row rows[] = {
      // lengths and positions: 1 mm; penetrations 0.1 mm; residues 3 significant digits
      {"set_down_error_m", "", 3, false},
      {"point_part_m", "", 3, false},
      {"travel_m", "", 3, false},
      {"least_m", "", 3, false},
      {"depth_m", "", 4, false},
      {"deepest_clash_m", "", 4, false},
      {"max_joint_error_m", "", 3, true},
      {"by_m", "", 3, true},
      // angles 0.01 deg, rates 0.001
      {"final_tilt_deg", "", 2, false},
      {"slew_deg", "", 2, false},
      {"max_speed_deg_s", "", 3, false},
      {"max_accel_deg_s2", "", 3, false},
      {"slew_mismatch_tandem_peak_deg_s", "", 3, false},
      {"max_speed_m_s", "", 3, false},
      {"max_accel_m_s2", "", 3, false},
      {"liftoff_mismatch_rms_m_s", "", 3, false},
      // loads: 0.1 kN, 0.01 t; percentages 0.01 %; fractions 0.001
      {"max_hook_load_kN", "", 1, false},
      {"hook_load_t", "", 2, false},
      {"capacity_pct", "", 2, false},
      {"peak_main_share", "", 3, false},
      {"share", "", 3, false},
      // times 1 ms; the step itself 1 us; e-stop stop times 0.1 ms
      {"sim_time_s", "", 3, false},
      {"wall_time_s", "", 3, false},
      {"at_or_above_90_pct_s", "", 3, false},
      {"lmi_first_block_s", "", 3, false},
      {"last_link_loss_detect_s", "", 3, false},
      {"dt_s", "", 6, false},
      {"stopped_after_ms", "", 1, false},
      // ratios and points
      {"real_time_factor", "", 2, false},
      {"time_scale", "", 3, false},
      {"score", "", 1, false},
      {"score_before_set_down", "", 1, false},
      {"penalty", "", 1, false},
      // the assessment breakdown: the value's precision from its unit
      {"value", "%", 2, false},
      {"value", "% of rated", 2, false},
      {"value", "s", 3, false},
      {"value", "m", 3, false},
      {"value", "deg", 2, false},
      {"value", "m/s", 3, false},
      {"value", "deg/s", 3, false},
      {"value", "count", 0, false},
  };
  for (const Row& r : rows) {
    const Precision p = PrecisionOf(r.key, r.unit);
    EXPECT_EQ(p.digits, r.digits) << r.key << " [" << r.unit << "] by " << p.rule;
    EXPECT_EQ(p.significant, r.significant) << r.key << " [" << r.unit << "] by " << p.rule;
  }
  EXPECT_STREQ(PrecisionOf("frobnication").rule, "default") << "a key without a unit";
  EXPECT_STREQ(PrecisionOf("value", "furlong").rule, "default");
}

TEST(SummaryPrecisionTest, DigitCountsOfTheTestItself) {
  using summary_digits::DecimalsShown;
  using summary_digits::SignificantShown;
  EXPECT_EQ(DecimalsShown("16.0"), 0);
  EXPECT_EQ(DecimalsShown("15.999999999999995"), 15);
  EXPECT_EQ(DecimalsShown("0.125"), 3);
  EXPECT_EQ(DecimalsShown("4.07e-07"), 9);
  EXPECT_EQ(DecimalsShown("1e-05"), 5);
  EXPECT_EQ(DecimalsShown("1.5e+03"), 0);
  EXPECT_EQ(SignificantShown("4.07e-07"), 3);
  EXPECT_EQ(SignificantShown("1200.0"), 2);
  EXPECT_EQ(SignificantShown("-0.0125"), 3);
  EXPECT_EQ(SignificantShown("0.0"), 0);
}

// Each float of `rounded` against the same path of `exact`: within half a unit of its last digit.
void ExpectWithinHalfAUnit(const nlohmann::json& exact, const nlohmann::json& rounded, const std::string& path,
                           const std::string& key, const std::string& unit, int* compared) {
  if (exact.is_number_float()) {
    ASSERT_TRUE(rounded.is_number()) << path;
    const Precision p = PrecisionOf(key, unit);
    const double x = exact.get<double>(), r = rounded.get<double>();
    const double unit_of_last_digit =
        p.significant ? std::pow(10.0, std::floor(std::log10(std::abs(x) > 0 ? std::abs(x) : 1.0)) - p.digits + 1)
                      : std::pow(10.0, -p.digits);
    EXPECT_LE(std::abs(r - x), 0.5 * unit_of_last_digit * (1 + 1e-9) + 1e-12 * std::abs(x))
        << path << ": " << x << " written " << r;
    ++*compared;
  } else if (exact.is_array()) {
    ASSERT_TRUE(rounded.is_array() && rounded.size() == exact.size()) << path;
    for (size_t i = 0; i < exact.size(); ++i) {
      ExpectWithinHalfAUnit(exact[i], rounded[i], path + "[" + std::to_string(i) + "]", key, unit, compared);
    }
  } else if (exact.is_object()) {
    const auto u = exact.find("unit");
    const std::string unit_text = u != exact.end() && u->is_string() ? u->get<std::string>() : std::string();
    for (auto it = exact.begin(); it != exact.end(); ++it) {
      ASSERT_TRUE(rounded.contains(it.key())) << path << "." << it.key();
      ExpectWithinHalfAUnit(it.value(), rounded[it.key()], path + "." + it.key(), it.key(), unit_text, compared);
    }
  } else {
    EXPECT_EQ(exact, rounded) << path << ": only floats change";
  }
}

TEST(SummaryPrecisionTest, AWrittenHeadlessSummaryHasNoValueWithMoreDigitsThanItsPrecision) {
  const physics::Scenario scenario = config::LoadScenario(kSource + "/configs/tailing_lift.yaml");
  const physics::Plan plan = config::LoadPlan(kSource + "/configs/plans/tailing_lift.yaml", scenario);
  physics::Simulation sim(scenario);
  HeadlessOptions options;
  options.max_wall_time_s = 1.0;  // a few seconds of sim: the plan's first steps, both cranes loaded
  const nlohmann::json exact = RunHeadless(&sim, plan, options);
  ASSERT_GT(exact["sim_time_s"].get<double>(), 0.5);

  const std::string text = SummaryText(exact);
  const summary_digits::Report report = summary_digits::Check(text);
  EXPECT_GT(report.floats, 150) << "the check must have seen the summary's numbers";
  EXPECT_TRUE(report.too_many.empty()) << report.too_many.size() << " values, first " << report.too_many.front();
  EXPECT_TRUE(report.by_default.empty()) << "a float without a unit in its key: " << report.by_default.front();
  EXPECT_TRUE(report.long_literals.empty()) << report.long_literals.front();
  EXPECT_FALSE(std::regex_search(text, std::regex(R"(-0\.0(?![0-9]))"))) << "no signed zero";
  EXPECT_EQ(text.find("15.999999"), std::string::npos);

  // Rounded, not cut: each within half a unit of its last digit of the exact figure; null stays
  // null ("never"), integers, strings and booleans as they were.
  const nlohmann::json written = nlohmann::json::parse(text);
  int compared = 0;
  ExpectWithinHalfAUnit(exact, written, "", "", "", &compared);
  EXPECT_EQ(compared, report.floats);
  EXPECT_TRUE(written["cranes"][0]["released_at_s"].is_null());
  EXPECT_EQ(written["state_hash"], exact["state_hash"]);
  EXPECT_EQ(written["steps"], exact["steps"]);
  // The summary in memory is not touched by writing it.
  EXPECT_EQ(exact["dt_s"].get<double>(), sim.dt_s());
}

}  // namespace
}  // namespace rig::physics_proc
