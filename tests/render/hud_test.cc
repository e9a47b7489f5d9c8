// HudOf: what the heads-up overlay says for a hand-made world state (no ImGui, no GL).
#include "render/hud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace rig::render {
namespace {

constexpr double kG_m_s2 = 9.80665;  // standard gravity, as the rig shows tonnes

crane_msgs::lcmt_crane_state Crane(int index, const std::string& name, double hook_load_n, double capacity_pct,
                                   int lmi_state) {
  crane_msgs::lcmt_crane_state c{};
  c.crane_index = static_cast<int8_t>(index);
  c.name = name;
  c.hook_load_n = hook_load_n;
  c.rated_capacity_n = 100.0e3 * kG_m_s2;
  c.capacity_pct = capacity_pct;
  c.lmi_rated = true;
  c.lmi_state = static_cast<int8_t>(lmi_state);
  return c;
}

crane_msgs::lcmt_alarm Alarm(int severity, const std::string& text) {
  crane_msgs::lcmt_alarm a{};
  a.code = 11;
  a.severity = static_cast<int8_t>(severity);
  a.crane_index = -1;
  a.text = text;
  return a;
}

crane_msgs::lcmt_clearance Clearance(const std::string& part, int crane, const std::string& nearest, double distance_m,
                                     int level) {
  crane_msgs::lcmt_clearance c{};
  c.part = part;
  c.crane_index = static_cast<int8_t>(crane);
  c.nearest = nearest;
  c.nearest_kind = nearest.empty() ? 0 : 1;
  c.distance_m = distance_m;
  c.level = static_cast<int8_t>(level);
  return c;
}

// Paused at 42.5 s; the main crane holds 12.5 t (122.58 kN) at 45 %, the tail crane 30 t at
// 91 % (LMI warning); two alarms; the tail boom is nearest overall, the main rope nearest of
// the main crane's parts.
crane_msgs::lcmt_world_state PausedWorld() {
  crane_msgs::lcmt_world_state w{};
  w.utime = 42500000;
  w.run_state = 1;
  w.cranes = {Crane(0, "main", 12.5e3 * kG_m_s2, 45.0, 0), Crane(1, "tail", 30.0e3 * kG_m_s2, 91.0, 1)};
  w.num_cranes = 2;
  w.alarms = {Alarm(1, "tail at 91 % of rated capacity"), Alarm(2, "main hook within 1.0 m of steel/7")};
  w.num_alarms = 2;
  w.clearances = {Clearance("load", -1, "steel/3 (column)", 4.0, 0),
                  Clearance("main/hook", 0, "steel/7 (beam)", 3.5, 1),
                  Clearance("main/rope", 0, "steel/8 (beam)", 1.25, 2),
                  Clearance("main/boom", 0, "", 25.0, 0),
                  Clearance("tail/hook", 1, "", 25.0, 0),
                  Clearance("tail/boom", 1, "main/boom", 0.75, 2)};
  w.num_clearances = static_cast<int8_t>(w.clearances.size());
  return w;
}

TEST(HudTest, CabCameraShowsItsOwnCraneWithLoadInTonnesAtStandardGravity) {
  const HudLines hud = HudOf(PausedWorld(), 0, "station-a", CameraMode::kCabMain);
  EXPECT_EQ(hud.title, "station-a - main crane - cab view");
  EXPECT_EQ(hud.sim_time.text, "sim time 42.50 s");
  ASSERT_EQ(hud.cranes.size(), 1u);
  // 122.583 kN of rope tension is 12.5 t at g = 9.80665 m/s^2 (12.74 t at 9.81 would be wrong).
  EXPECT_NEAR(hud.cranes[0].hook_load_t, 12.5, 1e-9);
  EXPECT_NEAR(122.583125e3 / kHudGravity_m_s2 / 1000.0, 12.5, 1e-9);
  EXPECT_EQ(hud.cranes[0].lmi, "ok");
  EXPECT_EQ(hud.cranes[0].line.text, "main: hook load 12.5 t, 45 % of rated, LMI ok");
  EXPECT_EQ(hud.cranes[0].line.tone, HudTone::kNormal);
}

TEST(HudTest, WindInMetresPerSecondAndWhereItBlowsTo) {
  crane_msgs::lcmt_world_state w = PausedWorld();
  EXPECT_EQ(HudOf(w, 0, "", CameraMode::kCabMain).wind.text, "wind calm");
  w.wind_world_m_s[0] = 0.0;
  w.wind_world_m_s[1] = -12.0;  // toward -y: heading 270 deg
  const HudLines hud = HudOf(w, 0, "", CameraMode::kCabMain);
  EXPECT_EQ(hud.wind.text, "wind 12.0 m/s toward 270 deg");
  EXPECT_EQ(hud.wind.tone, HudTone::kWarning);  // 10 m/s and more
  EXPECT_NEAR(hud.wind_toward_rad, -M_PI / 2, 1e-12);
}

TEST(HudTest, PausedRunStateGivesTheInstructorBanner) {
  EXPECT_EQ(HudOf(PausedWorld(), 0, "station-a", CameraMode::kCabMain).banner, "PAUSED by the instructor");
  crane_msgs::lcmt_world_state w = PausedWorld();
  w.run_state = 0;
  EXPECT_EQ(HudOf(w, 0, "", CameraMode::kCabMain).banner, "");
  EXPECT_EQ(HudBanner(2), "FINISHED");
  EXPECT_EQ(HudBanner(3), "STOPPED");
}

TEST(HudTest, AlarmLinesAreColouredBySeverityMostSevereFirst) {
  const HudLines hud = HudOf(PausedWorld(), 0, "station-a", CameraMode::kCabMain);
  ASSERT_EQ(hud.alarms.size(), 2u);
  EXPECT_EQ(hud.alarms[0].text, "main hook within 1.0 m of steel/7");
  EXPECT_EQ(hud.alarms[0].tone, HudTone::kCritical);
  EXPECT_EQ(hud.alarms[1].text, "tail at 91 % of rated capacity");
  EXPECT_EQ(hud.alarms[1].tone, HudTone::kWarning);
}

TEST(HudTest, ManyAlarmsEndInOneLineSayingHowManyMore) {
  crane_msgs::lcmt_world_state w = PausedWorld();
  w.alarms.clear();
  for (int i = 0; i < 9; ++i) w.alarms.push_back(Alarm(0, "event " + std::to_string(i)));
  w.num_alarms = 9;
  const HudLines hud = HudOf(w, -1, "", CameraMode::kOrbit);
  ASSERT_EQ(static_cast<int>(hud.alarms.size()), kHudMaxAlarmLines);
  EXPECT_EQ(hud.alarms[0].text, "event 0");
  EXPECT_EQ(hud.alarms[0].tone, HudTone::kInfo);
  EXPECT_EQ(hud.alarms.back().text, "+5 more alarms");
}

TEST(HudTest, NearestObstacleIsTheSmallestDistanceOfTheOwnCranesParts) {
  const HudLines hud = HudOf(PausedWorld(), 0, "station-a", CameraMode::kCabMain);
  EXPECT_DOUBLE_EQ(hud.nearest_m, 1.25);
  EXPECT_EQ(hud.nearest.text, "nearest: steel/8 (beam) 1.2 m from main/rope");  // %.1f of 1.25
  EXPECT_EQ(hud.nearest.tone, HudTone::kCritical);
}

TEST(HudTest, OrbitCameraShowsBothCranesAndTheNearestOverall) {
  const HudLines hud = HudOf(PausedWorld(), CameraCraneIndex(CameraMode::kOrbit), "station-b", CameraMode::kOrbit);
  EXPECT_EQ(hud.title, "station-b - orbit view");
  ASSERT_EQ(hud.cranes.size(), 2u);
  EXPECT_EQ(hud.cranes[1].line.text, "tail: hook load 30.0 t, 91 % of rated, LMI warning");
  EXPECT_EQ(hud.cranes[1].line.tone, HudTone::kWarning);
  EXPECT_DOUBLE_EQ(hud.nearest_m, 0.75);
  EXPECT_EQ(hud.nearest.text, "nearest: main/boom 0.8 m from tail/boom");
}

TEST(HudTest, CameraNamesTheCraneItBelongsTo) {
  EXPECT_EQ(CameraCraneIndex(CameraMode::kCabMain), 0);
  EXPECT_EQ(CameraCraneIndex(CameraMode::kHookMain), 0);
  EXPECT_EQ(CameraCraneIndex(CameraMode::kCabTail), 1);
  EXPECT_EQ(CameraCraneIndex(CameraMode::kHookTail), 1);
  EXPECT_EQ(CameraCraneIndex(CameraMode::kFree), -1);
  EXPECT_EQ(HudOf(PausedWorld(), 1, "", CameraMode::kHookTail).title, "tail crane - hook view");
}

TEST(HudTest, OffChartAndBlockingReadInWordsAndBadNumbersAsDashes) {
  crane_msgs::lcmt_world_state w = PausedWorld();
  w.cranes[0].lmi_rated = false;
  w.cranes[0].capacity_pct = 1e6;
  w.cranes[1].lmi_state = 2;
  w.cranes[1].hook_load_n = std::numeric_limits<double>::quiet_NaN();
  const HudLines hud = HudOf(w, -1, "", CameraMode::kOrbit);
  ASSERT_EQ(hud.cranes.size(), 2u);
  EXPECT_EQ(hud.cranes[0].line.text, "main: hook load 12.5 t, -- % (not rated), LMI off chart");
  EXPECT_EQ(hud.cranes[0].line.tone, HudTone::kCritical);
  EXPECT_EQ(hud.cranes[1].line.text, "tail: hook load -- t, 91 % of rated, LMI blocking");
}

TEST(HudTest, NothingNearSaysSoWithTheWatchDistance) {
  crane_msgs::lcmt_world_state w = PausedWorld();
  w.clearances = {Clearance("main/hook", 0, "", 25.0, 0)};
  w.num_clearances = 1;
  const HudLines hud = HudOf(w, 0, "", CameraMode::kCabMain);
  EXPECT_EQ(hud.nearest.text, "nearest obstacle: none within 25.0 m");
  EXPECT_EQ(HudOf(crane_msgs::lcmt_world_state{}, 1, "", CameraMode::kCabTail).nearest.text,
            "nearest obstacle: none reported");
}

}  // namespace
}  // namespace rig::render
