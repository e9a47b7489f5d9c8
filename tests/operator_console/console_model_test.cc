// Physics link states, the banners a trainee sees, and the display figures.
#include "console/console_model.h"

#include <gtest/gtest.h>

#include "console/crane_figures.h"
#include "crane/crane_params.h"
#include "test_world.h"

namespace rig::console {
namespace {

using testing::WorldState;

constexpr int64_t kS = 1000000;

bool HasBanner(const std::vector<Banner>& banners, Level level, const std::string& start) {
  for (const Banner& b : banners) {
    if (b.level == level && b.text.rfind(start, 0) == 0) return true;
  }
  return false;
}

std::string All(const std::vector<Banner>& banners) {
  std::string out;
  for (const Banner& b : banners) out += b.text + "\n";
  return out;
}

TEST(ConsoleModelTest, LinkWaitsThenGoesUpThenIsLostAfterOneSecond) {
  ConsoleModel m(0, "station-a");
  m.Tick(5 * kS);
  EXPECT_EQ(m.link(), LinkState::kWaiting);
  EXPECT_EQ(m.world(), nullptr);
  EXPECT_TRUE(HasBanner(m.Banners({}, 5 * kS), Level::kDanger, "NO PHYSICS LINK"));
  m.OnWorldState(WorldState(1.0), 10 * kS);
  m.Tick(10 * kS + 999999);
  EXPECT_EQ(m.link(), LinkState::kUp);
  m.Tick(11 * kS + 1);
  EXPECT_EQ(m.link(), LinkState::kLost);
  EXPECT_EQ(m.link_losses(), 1);
  const auto banners = m.Banners({}, 12 * kS + 500000);
  ASSERT_FALSE(banners.empty());
  EXPECT_EQ(banners.front().level, Level::kDanger);
  EXPECT_EQ(banners.front().text, "PHYSICS LINK LOST - no world state for 2.5 s - sticks sent neutral");
  m.Tick(13 * kS);
  EXPECT_EQ(m.link_losses(), 1);  // one loss, however long
  m.OnWorldState(WorldState(2.0), 14 * kS);
  EXPECT_EQ(m.link(), LinkState::kUp);
  m.Tick(16 * kS);
  EXPECT_EQ(m.link_losses(), 2);
  EXPECT_EQ(m.world_states_received(), 2);
}

TEST(ConsoleModelTest, AStrayFarFutureStateIsRefusedARealJumpIsAdopted) {
  ConsoleModel m(0, "station-a");
  ASSERT_TRUE(m.OnWorldState(WorldState(10.0), 0));
  // One stray state 100 s ahead while states keep coming: refused, the view stays at 10 s.
  EXPECT_FALSE(m.OnWorldState(WorldState(110.0), 50000));
  EXPECT_TRUE(m.OnWorldState(WorldState(10.05), 60000));
  EXPECT_EQ(m.refused_time_jumps(), 1);
  // Physics really is far ahead (a high time scale across a short outage): the states that
  // follow agree with each other, and after kReanchorAfter of them the console follows.
  int refused = 0;
  for (int i = 0; i < ConsoleModel::kReanchorAfter; ++i) {
    if (!m.OnWorldState(WorldState(200.0 + 0.05 * i), 70000 + 20000 * i)) ++refused;
  }
  EXPECT_EQ(refused, ConsoleModel::kReanchorAfter - 1);
  EXPECT_NEAR(m.world()->utime * 1e-6, 200.0 + 0.05 * (ConsoleModel::kReanchorAfter - 1), 1e-6);
  EXPECT_EQ(m.time_jump_reanchors(), 1);
  // Alternating strays never agree: never adopted.
  for (int i = 0; i < 3 * ConsoleModel::kReanchorAfter; ++i) {
    const double t = i % 2 == 0 ? 1000.0 + i : 5000.0 + i;
    EXPECT_FALSE(m.OnWorldState(WorldState(t), 400000 + 20000 * i)) << i;
    m.OnWorldState(WorldState(201.0 + 0.01 * i), 410000 + 20000 * i);
  }
  // After a link loss the first state is adopted wherever it is.
  const int64_t later = 2 * kS;
  m.Tick(later);
  EXPECT_TRUE(m.OnWorldState(WorldState(900.0), later));
  EXPECT_EQ(m.time_jump_reanchors(), 2);
}

TEST(ConsoleModelTest, ABacktrackIsANewEpochAndAStateFromBeforeItIsRefused) {
  ConsoleModel m(0, "station-a");
  ASSERT_TRUE(m.OnWorldState(WorldState(20.0), 0));
  EXPECT_TRUE(m.TakeEpochChange().empty());
  crane_msgs::lcmt_world_state back = WorldState(10.0);
  back.epoch = 1;
  ASSERT_TRUE(m.OnWorldState(back, 20000));
  EXPECT_EQ(m.TakeEpochChange(), "backtrack");
  EXPECT_NEAR(m.world()->utime * 1e-6, 10.0, 1e-9);
  // Overtaken on the way: an epoch-0 state sent before the backtrack, and an older one of epoch 1.
  EXPECT_FALSE(m.OnWorldState(WorldState(20.016), 30000));
  crane_msgs::lcmt_world_state older = WorldState(9.98);
  older.epoch = 1;
  EXPECT_FALSE(m.OnWorldState(older, 40000));
  EXPECT_EQ(m.refused_out_of_order(), 2);
  EXPECT_TRUE(m.TakeEpochChange().empty()) << "a reordered packet made the console re-arm";
  EXPECT_NEAR(m.world()->utime * 1e-6, 10.0, 1e-9);
}

// A state at an exact sim time (us), and an event (a collision) raised at one.
crane_msgs::lcmt_world_state StateAt(int64_t utime_us, int32_t epoch = 0) {
  crane_msgs::lcmt_world_state w = WorldState(0.0);
  w.utime = utime_us;
  w.epoch = epoch;
  return w;
}

crane_msgs::lcmt_alarm EventAt(int64_t utime_us, const std::string& text) {
  crane_msgs::lcmt_alarm a{};
  a.utime = utime_us;
  a.code = 4;
  a.severity = 2;
  a.text = text;
  return a;
}

std::vector<std::string> EventTexts(const ConsoleModel& m) {
  std::vector<std::string> out;
  for (const EventEntry& e : m.events()) out.push_back(e.alarm.text);
  return out;
}

// Replay mode (rig-replay's player): going back, jumping more than three state intervals ahead,
// or into another epoch is a seek, adopted at once and never refused; the event list keeps only
// what the recording had shown up to the new time and says where the replay moved.
TEST(ConsoleModelTest, ReplaySeeksAreFollowedAndTheEventListShowsTheRecordingUpToThere) {
  ConsoleModel m(0, "", 1.0);
  m.set_replay(true);
  int64_t now = 0;
  // Played from sim 20 s to 25 s, a state every 0.1 s; events at 20.5 s and 22 s.
  for (int64_t t = 20000000; t <= 25000000; t += 100000) {
    ASSERT_TRUE(m.OnWorldState(StateAt(t), now)) << t;
    if (t == 20500000) m.OnEvent(EventAt(t, "clash at 20.5"), now);
    if (t == 22000000) m.OnEvent(EventAt(t, "clash at 22"), now);
    now += 12500;
  }
  EXPECT_EQ(m.replay_seeks(), 0);
  EXPECT_TRUE(m.TakeEpochChange().empty());
  EXPECT_EQ(EventTexts(m), (std::vector<std::string>{"clash at 22", "clash at 20.5"}));

  // seek 21: followed at once; the clash at 22 s had not happened yet there.
  ASSERT_TRUE(m.OnWorldState(StateAt(21000000), now));
  EXPECT_EQ(m.world()->utime, 21000000);
  EXPECT_EQ(m.replay_seeks(), 1);
  EXPECT_EQ(m.TakeEpochChange(), "replay moved to sim 21.0 s");
  EXPECT_EQ(EventTexts(m), (std::vector<std::string>{"replay moved to sim 21.0 s", "clash at 20.5"}));
  EXPECT_TRUE(m.events().front().replay_seek);

  // seek 10: nothing of the recording after 10 s stays listed.
  now += 12500;
  ASSERT_TRUE(m.OnWorldState(StateAt(10000000), now));
  EXPECT_EQ(m.TakeEpochChange(), "replay moved to sim 10.0 s");
  EXPECT_EQ(EventTexts(m), (std::vector<std::string>{"replay moved to sim 10.0 s"}));
  // Plays on to 12 s, with a state lost (0.2 s) and one shown twice (a paused session): no seek.
  for (int64_t t = 10100000; t <= 12000000; t += 100000) {
    if (t == 11000000) continue;
    ASSERT_TRUE(m.OnWorldState(StateAt(t), now += 12500));
    if (t == 11500000) {
      ASSERT_TRUE(m.OnWorldState(StateAt(t), now += 12500));
    }
  }
  EXPECT_EQ(m.replay_seeks(), 2);
  EXPECT_EQ(m.world()->utime, 12000000);
  // 0.3 s ahead (three intervals) is lost packets; 0.4 s is a seek; so is another epoch (a
  // backtrack in the recording), even ahead in sim time.
  ASSERT_TRUE(m.OnWorldState(StateAt(12300000), now += 12500));
  ASSERT_TRUE(m.OnWorldState(StateAt(12400000), now += 12500));
  EXPECT_EQ(m.replay_seeks(), 2);
  ASSERT_TRUE(m.OnWorldState(StateAt(12800000), now += 12500));
  EXPECT_EQ(m.replay_seeks(), 3);
  EXPECT_EQ(m.TakeEpochChange(), "replay moved to sim 12.8 s");
  ASSERT_TRUE(m.OnWorldState(StateAt(12900000, 1), now += 12500));
  EXPECT_EQ(m.replay_seeks(), 4);
  // A far jump (a minute ahead) is a seek too, not a stray state to refuse.
  ASSERT_TRUE(m.OnWorldState(StateAt(72800000, 1), now += 12500));
  EXPECT_EQ(m.replay_seeks(), 5);
  // A recording whose time scale went up eightfold: one seek, then followed as it plays.
  for (int i = 1; i <= 10; ++i) ASSERT_TRUE(m.OnWorldState(StateAt(72800000 + 800000 * i, 1), now += 12500));
  EXPECT_EQ(m.replay_seeks(), 5);
  ASSERT_TRUE(m.OnWorldState(StateAt(72800000, 1), now += 12500));  // and back to 72.8 s
  EXPECT_EQ(m.replay_seeks(), 6);
  EXPECT_EQ(m.refused_out_of_order(), 0);
  EXPECT_EQ(m.refused_time_jumps(), 0);
  EXPECT_EQ(m.physics_restarts(), 0);
  EXPECT_EQ(m.lowest_utime(), 10000000);
  EXPECT_EQ(m.highest_utime(), 80800000);

  // The banners say REPLAY and the sim time, name no key, ask for no claim.
  m.Tick(now);
  std::vector<Banner> banners = m.Banners({}, now);
  ASSERT_FALSE(banners.empty());
  EXPECT_TRUE(banners.front().replay);
  EXPECT_EQ(banners.front().text, "REPLAY - sim 72.8 s - a recorded session, read only: this console sends nothing");
  const std::string all = All(banners);
  EXPECT_EQ(all.find("CLAIM"), std::string::npos) << all;
  EXPECT_EQ(all.find("press"), std::string::npos) << all;
  EXPECT_EQ(all.find("PHYSICS"), std::string::npos) << all;
  // The player paused: no world state for 2.5 s.
  m.Tick(now + 2500000);
  banners = m.Banners({}, now + 2500000);
  EXPECT_EQ(banners.front().text, "REPLAY - sim 72.8 s - paused or ended: no world state for 2.5 s");
}

// Live, the same going back is refused: it is a packet overtaken on the way, not a seek.
TEST(ConsoleModelTest, WithoutReplayModeAStateFromTheRecordedPastIsRefused) {
  ConsoleModel m(0, "station-a", 1.0);
  ASSERT_TRUE(m.OnWorldState(StateAt(25000000), 0));
  EXPECT_FALSE(m.OnWorldState(StateAt(10000000), 12500));
  EXPECT_EQ(m.refused_out_of_order(), 1);
  EXPECT_EQ(m.world()->utime, 25000000);
}

TEST(ConsoleModelTest, HeartbeatsAreKeptPerSignerAndBounded) {
  ConsoleModel m(0, "station-a");
  crane_msgs::lcmt_heartbeat h{};
  for (int i = 0; i < 100; ++i) {
    h.process = "p" + std::to_string(i);
    h.station_id = "station-b";  // a member claiming another's name in the payload
    m.OnHeartbeat(h, "observer", i);
  }
  EXPECT_EQ(m.heartbeats().size(), ConsoleModel::kMaxHeartbeatSources);
  for (const auto& [key, entry] : m.heartbeats()) EXPECT_EQ(key.rfind("observer/", 0), 0u) << key;
  h.process = "physics-proc";
  m.OnHeartbeat(h, "physics", 1000);
  EXPECT_EQ(m.heartbeats().count("physics/physics-proc"), 1u) << "the newest source evicts the oldest";
  EXPECT_EQ(m.heartbeats().count("observer/p0"), 0u);
}

TEST(ConsoleModelTest, OwnAndPartnerCranesByIndexNotPosition) {
  ConsoleModel m(1, "station-b");
  auto w = WorldState(1.0);
  std::swap(w.cranes[0], w.cranes[1]);  // tail first
  m.OnWorldState(w, 0);
  ASSERT_NE(m.own_crane(), nullptr);
  EXPECT_EQ(m.own_crane()->name, "tail");
  ASSERT_NE(m.partner_crane(), nullptr);
  EXPECT_EQ(m.partner_crane()->name, "main");
  w.cranes.resize(1);
  w.num_cranes = 1;  // only the tail
  m.OnWorldState(w, 0);
  EXPECT_EQ(m.partner_crane(), nullptr);
}

TEST(ConsoleModelTest, NotArmedAndEStopBannersNameTheKeys) {
  ConsoleModel m(0, "station-a");
  auto w = WorldState(1.0);
  w.cranes[0].owner_station = "station-a";
  w.cranes[0].control_state = 1;
  m.OnWorldState(w, 0);
  LocalControls local;
  auto banners = m.Banners(local, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kWarning, "NOT ARMED - sticks to neutral, hold SPACE (dead-man) to arm"))
      << All(banners);
  EXPECT_FALSE(HasBanner(banners, Level::kWarning, "link")) << "not armed is not a link loss: " << All(banners);
  w.cranes[0].control_state = 2;
  w.cranes[0].e_stop_station = "station-b";
  m.OnWorldState(w, 0);
  banners = m.Banners(local, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kDanger,
                        "E-STOP latched by station-b - only station-b or the instructor can reset it"))
      << All(banners);
  w.cranes[0].e_stop_station = "station-a";
  m.OnWorldState(w, 0);
  banners = m.Banners(local, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kDanger, "E-STOP latched by station-a - hold BACKSPACE 1 s to reset"))
      << All(banners);
  w.cranes[0].e_stop_station = "station-b, station-a";  // both pressed: a resets its own press only
  m.OnWorldState(w, 0);
  banners = m.Banners(local, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kDanger,
                        "E-STOP latched by station-b, station-a - hold BACKSPACE 1 s to reset your press; the "
                        "others' presses hold it until they reset theirs"))
      << All(banners);
  w.cranes[0].e_stop_station = "station-ab";  // a longer id is not station-a's press
  m.OnWorldState(w, 0);
  banners = m.Banners(local, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kDanger, "E-STOP latched by station-ab - only station-ab or the instructor")) << All(banners);
  w.cranes[0].control_state = 0;
  w.cranes[0].e_stop_station = "";
  m.OnWorldState(w, 0);
  local.e_stop = true;  // pressed here, not yet seen by physics
  banners = m.Banners(local, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kDanger, "E-STOP pressed - hold BACKSPACE 1 s to reset")) << All(banners);
  w.cranes[0].control_state = 3;
  local.e_stop = false;
  m.OnWorldState(w, 0);
  EXPECT_TRUE(HasBanner(m.Banners(local, 0), Level::kWarning, "HELD by the watchdog"));
}

TEST(ConsoleModelTest, InterlockNamesTheAxesToReturnToNeutral) {
  ConsoleModel m(0, "station-a");
  auto w = WorldState(1.0);
  w.cranes[0].owner_station = "station-a";
  w.cranes[0].control_state = 0;
  w.cranes[0].interlock_mask = (1 << 1) | (1 << 3) | (1 << 0);
  m.OnWorldState(w, 0);
  LocalControls local;
  local.deflected_mask = (1 << 1) | (1 << 3) | (1 << 2);  // travel interlocked but at neutral
  auto banners = m.Banners(local, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kWarning, "INTERLOCK - return slew, hoist to neutral")) << All(banners);
  local.deflected_mask = 0;
  banners = m.Banners(local, 0);
  EXPECT_FALSE(HasBanner(banners, Level::kWarning, "INTERLOCK")) << "nothing to bring back: " << All(banners);
}

TEST(ConsoleModelTest, AnotherStationOwningTheCraneIsAWarning) {
  ConsoleModel m(0, "station-a");
  auto w = WorldState(1.0);
  w.cranes[0].owner_station = "station-x";
  w.cranes[0].control_state = 1;
  m.OnWorldState(w, 0);
  EXPECT_TRUE(m.owned_by_other());
  const auto banners = m.Banners({}, 0);
  EXPECT_TRUE(HasBanner(banners, Level::kWarning, "Crane driven by station 'station-x' - this console's sticks are ignored"))
      << All(banners);
  EXPECT_FALSE(HasBanner(banners, Level::kWarning, "NOT ARMED")) << All(banners);  // not ours to re-arm
  w.cranes[0].owner_station = "";
  m.OnWorldState(w, 0);
  EXPECT_FALSE(m.owned_by_other());
}

TEST(ConsoleModelTest, ClaimAndDeadManHintsOnlyForAHuman) {
  ConsoleModel m(0, "station-a");
  auto w = WorldState(1.0);
  w.cranes[0].control_state = 4;  // free
  m.OnWorldState(w, 0);
  LocalControls human;
  human.claimed = false;
  EXPECT_TRUE(HasBanner(m.Banners(human, 0), Level::kWarning, "NOT CLAIMED - press C to claim main"));
  w.cranes[0].owner_station = "station-a";
  w.cranes[0].control_state = 5;  // armed, dead-man released
  m.OnWorldState(w, 0);
  human.claimed = true;
  EXPECT_TRUE(HasBanner(m.Banners(human, 0), Level::kInfo, "Dead-man released - hold SPACE"));
  LocalControls scripted;
  scripted.scripted = true;
  EXPECT_TRUE(m.Banners(scripted, 0).empty()) << All(m.Banners(scripted, 0));
}

TEST(ConsoleModelTest, EventsAreKeptNewestFirstAndBounded) {
  ConsoleModel m(0, "station-a");
  for (int i = 0; i < 40; ++i) {
    crane_msgs::lcmt_alarm a{};
    a.code = 4;
    a.text = "event " + std::to_string(i);
    m.OnEvent(a, i);
  }
  ASSERT_EQ(m.events().size(), ConsoleModel::kMaxEvents);
  EXPECT_EQ(m.events().front().alarm.text, "event 39");
  EXPECT_EQ(m.events().back().alarm.text, "event 8");
  EXPECT_EQ(m.events_received(), 40);
}

TEST(CraneFiguresTest, LmiColourThresholds) {
  EXPECT_EQ(LmiLevelOf(0, true), Level::kOk);
  EXPECT_EQ(LmiLevelOf(1, true), Level::kWarning);
  EXPECT_EQ(LmiLevelOf(2, true), Level::kDanger);
  EXPECT_EQ(LmiLevelOf(0, false), Level::kDanger) << "outside the chart is not rated: never green";
}

TEST(CraneFiguresTest, BlockedMotionsInOperatorWords) {
  using crane::BlockBit;
  EXPECT_EQ(BlockedMotions(0), "");
  // At 100 %: hoist up (rope shortens, axis -), boom down (luff +), travel forward.
  const auto mask =
      static_cast<int32_t>(BlockBit(crane::kHoist, -1) | BlockBit(crane::kLuff, 1) | BlockBit(crane::kTravel, 1));
  EXPECT_EQ(BlockedMotions(mask), "travel forward, boom down, hoist up");
  EXPECT_EQ(BlockedMotions(static_cast<int32_t>(BlockBit(crane::kSlew, -1))), "slew right");
}

TEST(CraneFiguresTest, UnitsAtTheEdge) {
  const auto c = testing::CraneState(1, "tail");  // 200 t at the hook, 200 t rated
  const CraneFigures f = FiguresOf(c);
  EXPECT_NEAR(f.hook_load_t, 200.0, 1e-9);
  EXPECT_NEAR(f.rated_capacity_t, 200.0, 1e-9);
  EXPECT_EQ(f.lmi_level, Level::kDanger);
  EXPECT_NEAR(f.boom_angle_deg, 57.29577951308232, 1e-9);
  EXPECT_NEAR(f.slew_deg, 0.5 * 57.29577951308232, 1e-9);
  EXPECT_NEAR(f.cable_angle_deg, 0.02 * 57.29577951308232, 1e-9);
  EXPECT_EQ(f.travel_m, 3.0);
  const LoadFigures l = LoadFiguresOf(WorldState(1.0));
  EXPECT_NEAR(l.tilt_deg, 0.7 * 57.29577951308232, 1e-9);
  EXPECT_EQ(l.clearance_m, 1.25);
  EXPECT_EQ(l.speed_m_s, 0.12);
  EXPECT_NEAR(l.supported_pct, 35.0, 1e-12);
}

}  // namespace
}  // namespace rig::console
