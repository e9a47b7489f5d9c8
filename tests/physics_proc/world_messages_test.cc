// What physics-proc publishes: the messages carry the simulation's figures exactly, stay within
// one datagram, and pass the receivers' own SafeDecode checks.
#include "physics-proc/world_messages.h"

#include <gtest/gtest.h>

#include <cmath>

#include "config/rig_config.h"
#include "transport/safe_decode.h"

namespace rig::physics_proc {
namespace {

const std::string kScenario = std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml";

template <class T>
std::vector<uint8_t> Encode(const T& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

TEST(WorldMessagesTest, WorldStateCarriesTheReadingsAndPassesSafeDecode) {
  const physics::Scenario s = config::LoadScenario(kScenario);
  physics::Simulation sim(s);
  ASSERT_TRUE(sim.Tie(0));
  ASSERT_TRUE(sim.Tie(1));
  for (int i = 0; i < 2000; ++i) ASSERT_TRUE(sim.Step());
  std::vector<crane_msgs::lcmt_alarm> alarms = {MakeAlarm(sim.time_s(), kAlarmLmiWarning, 1, 0, "test")};
  const auto ws = MakeWorldState(sim, 12.5, 0, {{0, 0, "station-a", ""}, {2, 0, "", "station-b"}}, alarms);
  EXPECT_EQ(ws.utime, 2000000);
  ASSERT_EQ(ws.num_cranes, 2);
  for (int i = 0; i < 2; ++i) {
    const auto& c = ws.cranes[i];
    const auto& r = sim.readings(i);
    EXPECT_EQ(c.name, s.cranes[i].crane.name);
    EXPECT_DOUBLE_EQ(c.hook_load_n, r.hook_load_n);
    EXPECT_EQ(c.capacity_pct, r.lmi.filtered_capacity_pct) << "the LMI's reading is the filtered one";
    EXPECT_EQ(c.dynamic_capacity_pct, r.lmi.capacity_pct);
    EXPECT_EQ(c.lmi_rated, r.lmi.rated);
    EXPECT_DOUBLE_EQ(c.working_radius_m, r.boom.working_radius_m);
    EXPECT_DOUBLE_EQ(c.rope_length_m, sim.control(i).joints.position[crane::kHoist]);
    EXPECT_DOUBLE_EQ(c.boom_tip_world_m[2], r.boom.tip_world_m.z());
    EXPECT_EQ(c.rigging_attached, r.tied_slings);
    for (int k = 0; k < 2; ++k) {
      const bool has = k < static_cast<int>(s.cranes[i].rigging.lugs.size());
      EXPECT_EQ(c.sling_tension_n[k], has ? sim.suspension().SlingTension_n(i, k) : 0.0);
    }
  }
  EXPECT_EQ(ws.cranes[0].owner_station, "station-a");
  EXPECT_EQ(ws.cranes[1].control_state, 2);
  EXPECT_EQ(ws.cranes[1].e_stop_station, "station-b");
  EXPECT_EQ(ws.num_bodies, static_cast<int>(sim.suspension().bodies().size()));
  EXPECT_DOUBLE_EQ(ws.load_tilt_rad, sim.load_tilt_rad());
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(ws.wind_world_m_s[k], sim.wind_m_s()[k]);
  const auto buf = Encode(ws);
  EXPECT_LT(buf.size(), 16000u) << "a world state must stay well inside one datagram";
  crane_msgs::lcmt_world_state back;
  std::string detail;
  EXPECT_EQ(transport::SafeDecode(buf.data(), static_cast<int64_t>(buf.size()), &back, &detail),
            transport::DecodeError::kOk)
      << detail;
  EXPECT_EQ(back.cranes[1].name, "tail");
}

TEST(WorldMessagesTest, AWindFaultReachesTheWorldState) {
  const physics::Scenario s = config::LoadScenario(kScenario);
  physics::Simulation sim(s);
  physics::Fault wind;
  wind.kind = physics::FaultKind::kWind;
  wind.values = {12.0, 1.5 * M_PI, 0.0, 0.0};  // 12 m/s toward -y
  sim.AddFault(wind);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(sim.Step());
  const auto ws = MakeWorldState(sim, 1.0, 0, {{4, 0, "", ""}, {4, 0, "", ""}}, {});
  EXPECT_NEAR(std::hypot(ws.wind_world_m_s[0], ws.wind_world_m_s[1]), 12.0, 1e-9);
  EXPECT_NEAR(ws.wind_world_m_s[1], -12.0, 1e-9);
}

TEST(WorldMessagesTest, SceneDescriptionChunksCoverEverySteelMember) {
  const physics::Scenario s = config::LoadScenario(kScenario);
  const auto chunks = MakeSceneDescription(s);
  ASSERT_EQ(chunks.size(), 2u);  // 2682 members, 1500 per chunk
  int total = 0;
  for (const auto& c : chunks) {
    total += c.num_elements;
    EXPECT_EQ(c.chunk_count, 2);
    EXPECT_EQ(c.total_elements, 2682);
    const auto buf = Encode(c);
    EXPECT_LT(buf.size(), 64000u);
    crane_msgs::lcmt_scene_description back;
    std::string detail;
    EXPECT_EQ(transport::SafeDecode(buf.data(), static_cast<int64_t>(buf.size()), &back, &detail),
              transport::DecodeError::kOk)
        << detail;
  }
  EXPECT_EQ(total, 2682);
  EXPECT_EQ(chunks[1].elements.back().id, 2681);
  EXPECT_NEAR(chunks[0].cranes[0].boom_length_m, 60.0, 1e-12);
}

TEST(WorldMessagesTest, CollisionAlarmNamesBothObjects) {
  physics::CollisionEvent e;
  e.time_s = 3.5;
  e.a = {physics::GeomKind::kHookBlock, 1, 0};
  e.b = {physics::GeomKind::kSteel, -1, 42};
  e.clash = true;
  e.depth_m = 0.01;
  const auto a = MakeCollisionAlarm(e, {"main", "tail"});
  EXPECT_EQ(a.code, kAlarmCollision);
  EXPECT_EQ(a.object_a, "tail/hook_block");
  EXPECT_EQ(a.object_b, "steel/42");
  EXPECT_EQ(a.crane_index, 1);
  EXPECT_EQ(a.utime, 3500000);
}

}  // namespace
}  // namespace rig::physics_proc
