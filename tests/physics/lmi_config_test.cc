// The scenario's `lmi:` section: the shipped values, the defaults of keys left out, and the
// errors (file:line, key path, range or rule) of bad values. Edited copies of the shipped
// scenario, as in tests/config.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "../config/config_test_files.h"
#include "config/rig_config.h"

namespace rig::config {
namespace {

using test::LineOf;
using test::Replace;
using test::ScenarioError;
using test::ShippedScenario;
using test::TempFile;
using ::testing::HasSubstr;

const char kMainLmi[] =
    "      lmi: {warn_pct: 90.0, warn_release_pct: 87.0, block_pct: 100.0, release_pct: 97.0,\n"
    "            filter_window_s: 2.0, tandem_factor: 1.2}\n";

std::string WithMainLmi(const std::string& lmi_line) { return Replace(ShippedScenario(), kMainLmi, lmi_line); }

std::string At(int line, const std::string& key, const std::string& message) {
  return "_bad_scenario_test.yaml:" + std::to_string(line) + ": key 'scenario.cranes[0].lmi." + key + "': " + message;
}

physics::Scenario Load(const std::string& text) {
  TempFile f("lmi_scenario_test.yaml", text);
  return LoadScenario(f.path());
}

TEST(LmiConfigTest, ShippedScenarioStatesTheDefaults90_87_100_97And2s) {
  const physics::Scenario s = Load(ShippedScenario());
  const crane::CraneParams defaults;
  for (const physics::CraneSetup& c : s.cranes) {
    SCOPED_TRACE(c.crane.name);
    EXPECT_DOUBLE_EQ(c.crane.lmi_warn_fraction, 0.90);
    EXPECT_DOUBLE_EQ(c.crane.lmi_warn_release_fraction, 0.87);
    EXPECT_DOUBLE_EQ(c.crane.lmi_block_fraction, 1.00);
    EXPECT_DOUBLE_EQ(c.crane.lmi_release_fraction, 0.97);
    EXPECT_DOUBLE_EQ(c.crane.lmi_filter_window_s, 2.0);
    // The file shows the defaults of CraneParams.
    EXPECT_DOUBLE_EQ(c.crane.lmi_warn_release_fraction, defaults.lmi_warn_release_fraction);
    EXPECT_DOUBLE_EQ(c.crane.lmi_release_fraction, defaults.lmi_release_fraction);
    EXPECT_DOUBLE_EQ(c.crane.lmi_filter_window_s, defaults.lmi_filter_window_s);
  }
}

// Keys left out take their defaults; a release left out follows its threshold, 3 below.
TEST(LmiConfigTest, ReleaseLeftOutIs3PctBelowItsThreshold) {
  const physics::Scenario s = Load(WithMainLmi("      lmi: {warn_pct: 80.0, block_pct: 95.0}\n"));
  const crane::CraneParams& c = s.cranes[0].crane;
  EXPECT_DOUBLE_EQ(c.lmi_warn_fraction, 0.80);
  EXPECT_DOUBLE_EQ(c.lmi_warn_release_fraction, 0.77);
  EXPECT_DOUBLE_EQ(c.lmi_block_fraction, 0.95);
  EXPECT_DOUBLE_EQ(c.lmi_release_fraction, 0.92);
  EXPECT_DOUBLE_EQ(c.lmi_filter_window_s, 2.0);
  const physics::Scenario raw = Load(WithMainLmi("      lmi: {filter_window_s: 0}\n"));
  EXPECT_DOUBLE_EQ(raw.cranes[0].crane.lmi_filter_window_s, 0.0) << "0 s: the raw reading";
  EXPECT_DOUBLE_EQ(raw.cranes[0].crane.lmi_release_fraction, 0.97);
}

TEST(LmiConfigTest, ReleaseAtOrAboveBlockIsRefusedNamingTheLineAndBlockPct) {
  const std::string text = WithMainLmi("      lmi: {block_pct: 100.0, release_pct: 100.0}\n");
  EXPECT_THAT(ScenarioError(text), HasSubstr(At(LineOf(text, "      lmi: {block_pct"), "release_pct",
                                                "must be below block_pct (100): the block clears below it")));
  const std::string warn = WithMainLmi("      lmi: {warn_pct: 90.0, warn_release_pct: 91.0}\n");
  EXPECT_THAT(ScenarioError(warn), HasSubstr(At(LineOf(warn, "      lmi: {warn_pct"), "warn_release_pct",
                                                "must be below warn_pct (90): the warning clears below it")));
}

TEST(LmiConfigTest, FilterWindowOutside0To10sIsRefused) {
  for (const char* value : {"-0.5", "12"}) {
    const std::string text = WithMainLmi(std::string("      lmi: {filter_window_s: ") + value + "}\n");
    EXPECT_THAT(ScenarioError(text),
                HasSubstr(At(LineOf(text, "      lmi: {filter_window_s"), "filter_window_s",
                             std::string("value ") + value + " is outside the allowed range [0, 10]")));
  }
  const std::string text = WithMainLmi("      lmi: {filter_window_s: soon}\n");
  EXPECT_THAT(ScenarioError(text), HasSubstr(At(LineOf(text, "      lmi: {filter_window_s"), "filter_window_s",
                                                "expected a number in [0, 10]")));
}

TEST(LmiConfigTest, ReleasePctOutside5To200IsRefused) {
  const std::string text = WithMainLmi("      lmi: {release_pct: 2}\n");
  EXPECT_THAT(ScenarioError(text), HasSubstr(At(LineOf(text, "      lmi: {release_pct"), "release_pct",
                                                "value 2 is outside the allowed range [5, 200]")));
}

TEST(LmiConfigTest, UnknownLmiKeyIsRefused) {
  const std::string text = WithMainLmi("      lmi: {block_pct: 100.0, filter_time_constant_s: 0.5}\n");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(LineOf(text, "      lmi: {block_pct"), "filter_time_constant_s", "unknown key")));
}

}  // namespace
}  // namespace rig::config
