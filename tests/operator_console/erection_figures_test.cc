// The erection figures the console adds to physics' messages: heights above ground and target,
// the distance to the target, load shares, the tandem-derated capacity and its margin, the top
// view's bounds, the events raised from the world state's active alarms and the physics line.
// Every expected number is worked out by hand in the test.
#include <gtest/gtest.h>

#include <cmath>

#include "console/console_model.h"
#include "config/rig_config.h"
#include "console/crane_figures.h"
#include "test_world.h"

namespace rig::console {
namespace {

constexpr double kG = 9.80665;  // the console shows masses at standard gravity

// A site with its foundation's top centre at (13, 9, 1) m, a 30 m load with its centre of mass
// at its middle.
ConsoleSite Site() {
  ConsoleSite site;
  site.known = true;
  site.foundation_top_m[0] = 13.0;
  site.foundation_top_m[1] = 9.0;
  site.foundation_top_m[2] = 1.0;
  site.foundation_size_m[0] = site.foundation_size_m[1] = 6.0;
  site.foundation_size_m[2] = 2.0;
  site.load_length_m = 30.0;
  return site;
}

crane_msgs::lcmt_body_pose LoadBody(double x, double y, double z, double qw, double qx, double qy, double qz) {
  crane_msgs::lcmt_body_pose b{};
  b.kind = 3;
  b.crane_index = -1;
  b.position_m[0] = static_cast<float>(x);
  b.position_m[1] = static_cast<float>(y);
  b.position_m[2] = static_cast<float>(z);
  b.quaternion_wxyz[0] = static_cast<float>(qw);
  b.quaternion_wxyz[1] = static_cast<float>(qx);
  b.quaternion_wxyz[2] = static_cast<float>(qy);
  b.quaternion_wxyz[3] = static_cast<float>(qz);
  return b;
}

TEST(ErectionFiguresTest, HookHeightAndLoadAboveGroundAndAboveTheTarget) {
  crane_msgs::lcmt_world_state w = testing::WorldState(10.0);
  w.cranes[0].hook_world_m[2] = 12.5;
  w.load_clearance_m = 3.2;
  EXPECT_DOUBLE_EQ(FiguresOf(w.cranes[0]).hook_height_m, 12.5);
  EXPECT_DOUBLE_EQ(LoadFiguresOf(w).clearance_m, 3.2);
  const TargetFigures t = TargetOf(w, Site());
  ASSERT_TRUE(t.known);
  EXPECT_NEAR(t.above_target_m, 2.2, 1e-12) << "3.2 m above ground - foundation top at 1.0 m";
  EXPECT_FALSE(TargetOf(w, ConsoleSite()).known) << "no scenario: no foundation";
}

TEST(ErectionFiguresTest, DistanceToTargetFromTheLoadsBottomCentre) {
  crane_msgs::lcmt_world_state w = testing::WorldState(10.0);
  // Standing (body z = world z) with its centre of mass at (10, 5, 18): bottom centre (10, 5, 3),
  // 3 m and 4 m from the foundation's centre (13, 9): 5 m.
  w.bodies = {LoadBody(10.0, 5.0, 18.0, 1.0, 0.0, 0.0, 0.0)};
  w.num_bodies = 1;
  const TargetFigures t = TargetOf(w, Site());
  EXPECT_TRUE(t.from_bottom);
  EXPECT_NEAR(t.to_target_m, 5.0, 1e-5);
  const LoadAxis axis = LoadAxisOf(w, Site());
  EXPECT_NEAR(axis.bottom_m[2], 3.0, 1e-5);
  EXPECT_NEAR(axis.top_m[2], 33.0, 1e-5);

  // Lying along world +x (90 deg about y: q = (cos 45, 0, sin 45, 0)), centre of mass 2 m toward
  // the top from the middle: the middle is at x 18, the bottom at x 3, 10 m from x 13 and 4 m off
  // in y: sqrt(100 + 16).
  ConsoleSite site = Site();
  site.load_cog_m[2] = 2.0;
  const double h = std::sqrt(0.5);
  w.bodies = {LoadBody(20.0, 5.0, 3.0, h, 0.0, h, 0.0)};
  const LoadAxis lying = LoadAxisOf(w, site);
  EXPECT_NEAR(lying.bottom_m[0], 3.0, 1e-5);
  EXPECT_NEAR(lying.top_m[0], 33.0, 1e-5);
  EXPECT_NEAR(lying.bottom_m[2], 3.0, 1e-5);
  EXPECT_NEAR(TargetOf(w, site).to_target_m, std::sqrt(116.0), 1e-5);

  // No load body: the centre of mass, and it says so.
  w.bodies.clear();
  w.num_bodies = 0;
  w.load_cog_world_m[0] = 13.0;
  w.load_cog_world_m[1] = 11.0;
  const TargetFigures cog = TargetOf(w, Site());
  EXPECT_FALSE(cog.from_bottom);
  EXPECT_NEAR(cog.to_target_m, 2.0, 1e-12);
}

TEST(ErectionFiguresTest, WindSpeedAndWhereItBlowsTo) {
  crane_msgs::lcmt_world_state w = testing::WorldState(10.0);
  w.wind_world_m_s[0] = -6.0;
  w.wind_world_m_s[1] = 8.0;  // 10 m/s toward 126.87 deg
  const LoadFigures f = LoadFiguresOf(w);
  EXPECT_NEAR(f.wind_m_s, 10.0, 1e-12);
  EXPECT_NEAR(f.wind_toward_deg, 180.0 - 53.130102354, 1e-6);
  w.wind_world_m_s[0] = 0.0;
  w.wind_world_m_s[1] = -3.0;
  EXPECT_NEAR(LoadFiguresOf(w).wind_toward_deg, 270.0, 1e-9);
}

TEST(ErectionFiguresTest, LoadShareIsEachHookLoadOverTheirSum) {
  CraneFigures own, partner;
  own.hook_load_t = 25.0;
  partner.hook_load_t = 75.0;
  const LoadShare s = LoadShareOf(own, partner);
  ASSERT_TRUE(s.known);
  EXPECT_DOUBLE_EQ(s.own_pct, 25.0);
  EXPECT_DOUBLE_EQ(s.partner_pct, 75.0);
  own.hook_load_t = partner.hook_load_t = 0.0;
  EXPECT_FALSE(LoadShareOf(own, partner).known) << "nothing on the hooks";
  // From the messages: 100 t (k = 1) and 200 t (k = 2) in testing::CraneState: 1/3 and 2/3.
  const crane_msgs::lcmt_world_state w = testing::WorldState(1.0);
  const LoadShare m = LoadShareOf(FiguresOf(w.cranes[0]), FiguresOf(w.cranes[1]));
  EXPECT_NEAR(m.own_pct, 100.0 / 3.0, 1e-9);
  EXPECT_NEAR(m.partner_pct, 200.0 / 3.0, 1e-9);
}

TEST(ErectionFiguresTest, TandemDeratedCapacityAndMargin) {
  crane_msgs::lcmt_crane_state c = testing::CraneState(0, "main");
  c.rated_capacity_n = 100.0e3 * kG;  // 100 t
  c.hook_load_n = 60.0e3 * kG;        // 60 t
  const TandemFigures t = TandemOf(FiguresOf(c));
  ASSERT_TRUE(t.rated);
  EXPECT_NEAR(t.derated_capacity_t, 83.333, 1e-3) << "100 t / 1.2";
  EXPECT_NEAR(t.margin_t, 23.333, 1e-3) << "83.3 t - 60 t";
  EXPECT_NEAR(t.margin_pct, 28.0, 1e-9) << "23.3 t of 83.3 t";
  // Over the rule: 90 t under a 83.3 t derated capacity: 6.7 t, 8 % short.
  c.hook_load_n = 90.0e3 * kG;
  EXPECT_NEAR(TandemOf(FiguresOf(c)).margin_t, -6.667, 1e-3);
  EXPECT_NEAR(TandemOf(FiguresOf(c)).margin_pct, -8.0, 1e-9);
  // A scenario's own factor: 100 t / 1.25 = 80 t.
  EXPECT_NEAR(TandemOf(FiguresOf(c), 1.25).derated_capacity_t, 80.0, 1e-9);
  c.lmi_rated = 0;
  EXPECT_FALSE(TandemOf(FiguresOf(c)).rated) << "outside the chart there is nothing to derate";
}

TEST(ErectionFiguresTest, SiteFromTheScenario) {
  EXPECT_FALSE(SiteOf(nullptr).known);
  EXPECT_DOUBLE_EQ(SiteOf(nullptr).load_length_m, ConsoleSite::kAssumedLoadLength_m);
  physics::Scenario s = testing::TwoCraneScenario();
  s.foundation.center_m = Eigen::Vector3d(40.0, 20.0, 0.5);
  s.foundation.size_m = Eigen::Vector3d(6.0, 6.0, 1.0);
  s.load.length_m = 24.0;
  s.cranes[1].crane.tandem_factor = 1.25;
  s.cranes[0].crane.geometry.a2_m = 1.5;
  s.cranes[0].crane.geometry.d4_m = 60.0;
  physics::SteelElement beam;
  beam.kind = physics::SteelKind::kBeam;
  beam.start_m = Eigen::Vector3d(1.0, 2.0, 8.0);
  beam.end_m = Eigen::Vector3d(7.0, 2.0, 8.0);
  s.steel = {beam};
  const ConsoleSite site = SiteOf(&s);
  EXPECT_TRUE(site.known);
  EXPECT_DOUBLE_EQ(site.foundation_top_m[2], 1.0) << "centre 0.5 m + half of 1.0 m";
  EXPECT_DOUBLE_EQ(site.foundation_top_m[0], 40.0);
  EXPECT_DOUBLE_EQ(site.load_length_m, 24.0);
  EXPECT_DOUBLE_EQ(site.tandem_factor[0], 1.2);
  EXPECT_DOUBLE_EQ(site.tandem_factor[1], 1.25);
  EXPECT_DOUBLE_EQ(site.max_radius_m[0], 61.5);
  ASSERT_EQ(site.steel.size(), 1u);
  EXPECT_EQ(site.steel[0].kind, 1);
  EXPECT_DOUBLE_EQ(site.steel[0].to_m[0], 7.0);
}

TEST(ErectionFiguresTest, TheTopViewKeepsOneLinePerPlanSegment) {
  physics::Scenario s;
  auto member = [](physics::SteelKind kind, Eigen::Vector3d a, Eigen::Vector3d b) {
    physics::SteelElement e;
    e.kind = kind;
    e.start_m = a;
    e.end_m = b;
    return e;
  };
  using K = physics::SteelKind;
  s.steel = {
      member(K::kBeam, {0, 0, 4}, {8, 0, 4}),        // kept
      member(K::kBeam, {0, 0, 8}, {8, 0, 8}),        // the storey above: a repeat
      member(K::kBeam, {8, 0, 12}, {0, 0, 12}),      // laid the other way: a repeat
      member(K::kBrace, {0, 0, 4}, {8, 0, 8}),       // a brace over it: kept (another kind)
      member(K::kColumn, {8, 0, 0}, {8, 0, 4}),      // kept (a point)
      member(K::kColumn, {8, 0, 4}, {8, 0, 8}),      // the column above: a repeat
      member(K::kBeam, {0, 0.02, 4}, {8, 0.02, 4}),  // 2 cm off: kept
      member(K::kBeam, {0, 0.004, 16}, {8, 0, 16}),  // 4 mm off: a repeat (to the centimetre)
  };
  const ConsoleSite site = SiteOf(&s);
  ASSERT_EQ(site.steel.size(), 4u);
  EXPECT_EQ(site.steel[0].kind, 1);
  EXPECT_EQ(site.steel[1].kind, 2);
  EXPECT_EQ(site.steel[2].kind, 0);
  EXPECT_DOUBLE_EQ(site.steel[3].from_m[1], 0.02);
}

TEST(ErectionFiguresTest, TheShippedFramesTopViewIsItsGridOnce) {
  // The shipped scenario's frame (configs/tailing_lift.yaml names configs/scenes/frame_2682.yaml):
  // 12 x 7 bays of 10 storeys, 2682 members erected storey by storey, so every storey below the top is whole: (13 x 8) column points, 12 x 8 beams along x
  // and 7 x 13 along y.
  const physics::Scenario s = config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml");
  ASSERT_EQ(s.steel.size(), 2682u);
  const ConsoleSite site = SiteOf(&s);
  EXPECT_EQ(site.steel.size(), static_cast<size_t>(13 * 8 + 12 * 8 + 7 * 13));
}

TEST(ErectionFiguresTest, TopViewBoundsHoldBothCranesCirclesTheLoadAndTheTarget) {
  crane_msgs::lcmt_world_state w = testing::WorldState(1.0);
  // Bases at x 10 and 20 (y 0), working radii 19 and 20 m: x from -9 to 40, y from -20 to 20.
  w.bodies = {LoadBody(10.0, 5.0, 18.0, 1.0, 0.0, 0.0, 0.0)};
  w.num_bodies = 1;
  ConsoleSite site = Site();
  site.foundation_top_m[0] = 50.0;  // further out than the circles: x up to 50 + 3
  PlanLine far, near;               // a beam 200 m off, a column 30 m from the tail crane's base at (20, 0)
  far.from_m[0] = far.to_m[0] = 200.0;
  near.from_m[0] = near.to_m[0] = 20.0;
  near.from_m[1] = near.to_m[1] = 30.0;  // within 20 m + 15 m of (20, 0)
  site.steel = {far, near};
  const PlanBounds b = PlanBoundsOf(w, site, 5.0);
  EXPECT_DOUBLE_EQ(b.min_m[0], -9.0 - 5.0);
  EXPECT_DOUBLE_EQ(b.max_m[0], 53.0 + 5.0) << "the far beam is left out";
  EXPECT_DOUBLE_EQ(b.min_m[1], -20.0 - 5.0);
  EXPECT_DOUBLE_EQ(b.max_m[1], 30.0 + 5.0) << "the near column is in";
}

TEST(ErectionFiguresTest, EventListShowsAlarmsRiggingAndControlEvents) {
  for (int code : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}) EXPECT_TRUE(ShownInEventList(code)) << code;
  EXPECT_FALSE(ShownInEventList(12)) << "instructor actions are the instructor's";
  EXPECT_FALSE(ShownInEventList(0));
  ConsoleModel m(0, "station-a");
  crane_msgs::lcmt_alarm tail_release{};
  tail_release.code = 8;
  tail_release.text = "tail rigging released";
  m.OnEvent(tail_release, 1);
  crane_msgs::lcmt_alarm instructor{};
  instructor.code = 12;
  m.OnEvent(instructor, 2);
  ASSERT_EQ(m.events().size(), 1u);
  EXPECT_EQ(m.events().front().alarm.text, "tail rigging released");
  EXPECT_EQ(m.events_received(), 2);
}

crane_msgs::lcmt_alarm Active(int code, int crane, const std::string& part, int severity, const std::string& text) {
  crane_msgs::lcmt_alarm a{};
  a.code = static_cast<int8_t>(code);
  a.crane_index = static_cast<int8_t>(crane);
  a.object_a = part;
  a.severity = static_cast<int8_t>(severity);
  a.text = text;
  return a;
}

TEST(ConsoleModelTest, AnActiveAlarmIsLoggedOnceWhenItAppears) {
  ConsoleModel m(0, "station-a");
  crane_msgs::lcmt_world_state w = testing::WorldState(1.0);
  const crane_msgs::lcmt_alarm lmi = Active(1, 0, "", 1, "main above 90 % of chart");
  const crane_msgs::lcmt_alarm e_stop = Active(6, 0, "", 2, "main e-stop latched");  // also on "events"
  w.alarms = {lmi, e_stop};
  w.num_alarms = 2;
  int64_t now = 0;
  for (int i = 0; i < 60; ++i) {  // one second at 60 Hz
    w.utime = 1000000 + i * 16667;
    ASSERT_TRUE(m.OnWorldState(w, now += 16667));
  }
  ASSERT_EQ(m.events().size(), 1u) << "logged once, and the e-stop comes on the events channel";
  EXPECT_TRUE(m.events().front().from_world_state);
  EXPECT_EQ(m.events().front().alarm.text, "main above 90 % of chart");
  EXPECT_EQ(m.events().front().alarm.utime, 1000000);
  // Escalates to a clearance alarm of the rope: a new one. The LMI warning goes away for 1 s and
  // comes back: not again; after 3 s away: again.
  w.alarms = {Active(11, 0, "main/rope", 2, "main/rope 0.8 m from steel/3")};
  w.num_alarms = 1;
  w.utime += 16667;
  m.OnWorldState(w, now += 16667);
  EXPECT_EQ(m.events().size(), 2u);
  EXPECT_EQ(m.events().front().alarm.code, 11);
  w.alarms = {lmi};
  w.utime += 1000000;
  m.OnWorldState(w, now += 1000000);
  EXPECT_EQ(m.events().size(), 2u) << "back within 2 s: not logged again";
  w.alarms.clear();
  w.num_alarms = 0;
  w.utime += 3000000;
  m.OnWorldState(w, now += 3000000);
  w.alarms = {lmi};
  w.num_alarms = 1;
  w.utime += 16667;
  m.OnWorldState(w, now += 16667);
  EXPECT_EQ(m.events().size(), 3u) << "gone 3 s: logged again";
  EXPECT_EQ(m.alarms_raised(), 3);
}

TEST(ConsoleModelTest, WorldStateRateAndThePhysicsLineInWords) {
  ConsoleModel m(0, "station-a");
  EXPECT_EQ(PhysicsStatusText(m.link(), 0.0, 0.0, -1.0), "physics: waiting for the first world state");
  crane_msgs::lcmt_world_state w = testing::WorldState(1.0);
  w.real_time_factor = 4.0;
  m.Tick(0);
  for (int i = 1; i <= 60; ++i) {  // 60 states over one second of the console's clock
    w.utime += 250000 / 60 * 4;
    m.OnWorldState(w, i * 16667);
    m.Tick(i * 16667);
  }
  EXPECT_NEAR(m.world_state_rate_hz(), 60.0, 0.1);
  EXPECT_EQ(PhysicsStatusText(m.link(), m.world_state_rate_hz(), w.real_time_factor, 0.01),
            "physics: up, 60 world states/s,\nreal-time factor 4.00 (sim s per wall s)");
  EXPECT_EQ(PhysicsStatusText(LinkState::kLost, 0.0, 4.0, 2.54), "physics: LOST - no world state for 2.5 s");
}

}  // namespace
}  // namespace rig::console
