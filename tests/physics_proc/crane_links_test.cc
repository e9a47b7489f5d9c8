// Ownership, sequence, arming, e-stop and watchdog rules of CraneLinks.
#include "physics-proc/crane_links.h"

#include <gtest/gtest.h>

namespace rig::physics_proc {
namespace {

crane_msgs::lcmt_operator_command Cmd(const std::string& station, int64_t seq, int crane = 0) {
  crane_msgs::lcmt_operator_command c{};
  c.utime = seq;
  c.sequence = seq;
  c.station_id = station;
  c.crane_index = static_cast<int8_t>(crane);
  c.claim = true;
  c.dead_man = true;
  return c;
}

constexpr int64_t kMs = 1000;

class CraneLinksTest : public ::testing::Test {
 protected:
  CraneLinks links{{"main", "tail"}, LinkSettings{0.5, 0.05}};
};

TEST_F(CraneLinksTest, FirstClaimOwnsAndOthersAreRefused) {
  EXPECT_EQ(links.OnCommand(Cmd("a", 1), 0), LinkVerdict::kAccepted);
  EXPECT_EQ(links.owner(0), "a");
  EXPECT_EQ(links.OnCommand(Cmd("b", 1), 10 * kMs), LinkVerdict::kRejectedNotOwner);
  EXPECT_EQ(links.rejected(LinkVerdict::kRejectedNotOwner), 1);
  EXPECT_EQ(links.owner(0), "a");
  auto free = Cmd("b", 2, 1);
  free.claim = false;
  EXPECT_EQ(links.OnCommand(free, 10 * kMs), LinkVerdict::kIgnoredUnclaimed);
  EXPECT_EQ(links.OnCommand(Cmd("b", 3, 1), 10 * kMs), LinkVerdict::kAccepted);
  EXPECT_EQ(links.owner(1), "b");
  EXPECT_EQ(links.OnCommand(Cmd("b", 4, 5), 10 * kMs), LinkVerdict::kRejectedBadCrane);
}

TEST_F(CraneLinksTest, StaleSequenceIsIgnored) {
  ASSERT_EQ(links.OnCommand(Cmd("a", 5), 0), LinkVerdict::kAccepted);
  EXPECT_EQ(links.OnCommand(Cmd("a", 5), 1), LinkVerdict::kIgnoredStale);
  EXPECT_EQ(links.OnCommand(Cmd("a", 4), 2), LinkVerdict::kIgnoredStale);
  EXPECT_EQ(links.OnCommand(Cmd("a", 6), 3), LinkVerdict::kAccepted);
}

TEST_F(CraneLinksTest, ArmsOnlyAtNeutralAndDrivesOnlyWithDeadMan) {
  auto c = Cmd("a", 1);
  c.hoist_up = 0.8f;
  links.OnCommand(c, 0);  // claims, but sticks are not neutral: held
  EXPECT_TRUE(links.drive(0).held);
  EXPECT_EQ(links.drive(0).sticks.hoist_up, 0.0);
  auto n = Cmd("a", 2);
  links.OnCommand(n, 1);  // neutral with dead-man: armed
  EXPECT_TRUE(links.armed(0));
  EXPECT_FALSE(links.drive(0).held);
  c.sequence = 3;
  links.OnCommand(c, 2);
  EXPECT_FLOAT_EQ(links.drive(0).sticks.hoist_up, 0.8f);
  c.sequence = 4;
  c.dead_man = false;
  links.OnCommand(c, 3);
  EXPECT_EQ(links.drive(0).sticks.hoist_up, 0.0) << "dead-man released: sticks ignored";
}

// Sends one command from `station` with the next sequence number.
class Sender {
 public:
  Sender(CraneLinks* links, std::string station, int crane = 0)
      : links_(links), station_(std::move(station)), crane_(crane) {}
  crane_msgs::lcmt_operator_command Base() {
    auto c = Cmd(station_, ++sequence_, crane_);
    return c;
  }
  LinkVerdict Send(crane_msgs::lcmt_operator_command c) {
    c.sequence = ++sequence_;
    now_us_ += 20 * kMs;
    return links_->OnCommand(c, now_us_);
  }
  LinkVerdict Neutral(bool dead_man = true) {
    auto c = Base();
    c.dead_man = dead_man;
    return Send(c);
  }
  LinkVerdict Slew(float value, bool dead_man = true) {
    auto c = Base();
    c.slew_left = value;
    c.dead_man = dead_man;
    return Send(c);
  }

 private:
  CraneLinks* links_;
  std::string station_;
  int crane_;
  int64_t sequence_ = 0;
  int64_t now_us_ = 0;
};

TEST_F(CraneLinksTest, EStopLatchesThroughASecondPressAndStopsAtOnce) {
  Sender a(&links, "a");
  a.Neutral();
  ASSERT_EQ(links.drive(0).state, ControlState::kRunning);
  auto e = a.Base();
  e.e_stop = true;
  a.Send(e);
  EXPECT_TRUE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).state, ControlState::kEStop);
  EXPECT_EQ(links.drive(0).e_stop_station, "a");
  // The key released and pressed again (the console would keep e_stop set; a console that
  // toggled would send it clear): neither clears the latch.
  a.Neutral();
  EXPECT_TRUE(links.drive(0).e_stop) << "e-stop cleared by a message without it";
  a.Send(e);
  a.Neutral();
  EXPECT_TRUE(links.drive(0).e_stop) << "e-stop cleared by a second press";
  a.Slew(0.5f);
  EXPECT_TRUE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
}

TEST_F(CraneLinksTest, EStopSurvivesReleaseAndReClaimOnlyResetClearsIt) {
  Sender a(&links, "a"), b(&links, "b");
  a.Neutral();
  auto e = a.Base();
  e.e_stop = true;
  a.Send(e);
  auto release = a.Base();
  release.release_claim = true;
  a.Send(release);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_TRUE(links.drive(0).e_stop) << "releasing the claim cleared the e-stop";
  b.Neutral();  // another station claims: still latched, not armed
  EXPECT_EQ(links.owner(0), "b");
  EXPECT_TRUE(links.drive(0).e_stop) << "a new claim cleared the e-stop";
  EXPECT_FALSE(links.armed(0));
  auto reset = b.Base();
  reset.e_stop_reset = true;
  reset.e_stop = true;  // reset while the e-stop is still pressed: refused
  b.Send(reset);
  EXPECT_TRUE(links.drive(0).e_stop);
  reset.e_stop = false;
  reset.e_stop_reset = false;
  b.Send(reset);
  reset.e_stop_reset = true;  // rising edge with e-stop clear: reset
  b.Send(reset);
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).e_stop_station, "");
  EXPECT_FALSE(links.armed(0)) << "a reset must not arm: the owner re-arms at neutral";
  EXPECT_EQ(links.drive(0).state, ControlState::kNotArmed);
  b.Neutral();
  EXPECT_TRUE(links.armed(0));
}

TEST_F(CraneLinksTest, EStopSurvivesTheWatchdog) {
  Sender a(&links, "a");
  a.Neutral();
  auto e = a.Base();
  e.e_stop = true;
  a.Send(e);
  links.Tick(10 * 1000 * kMs);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_TRUE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).state, ControlState::kEStop);
}

TEST_F(CraneLinksTest, DeadManReGripWithDeflectedStickMovesNothingUntilNeutral) {
  Sender a(&links, "a");
  a.Neutral();
  a.Slew(0.8f);
  EXPECT_FLOAT_EQ(links.drive(0).sticks.slew_left, 0.8f);
  a.Slew(0.8f, /*dead_man=*/false);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
  EXPECT_EQ(links.drive(0).state, ControlState::kDeadManReleased);
  EXPECT_EQ(links.drive(0).interlock_mask, kAllAxesInterlocked);
  a.Slew(0.8f);  // dead-man gripped again, stick still over: nothing moves
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
  EXPECT_EQ(links.drive(0).interlock_mask, 1u << crane::kSlew) << "the neutral axes are free, slew is not";
  EXPECT_EQ(links.drive(0).state, ControlState::kRunning);
  a.Slew(0.0f);
  EXPECT_EQ(links.drive(0).interlock_mask, 0);
  a.Slew(0.8f);
  EXPECT_FLOAT_EQ(links.drive(0).sticks.slew_left, 0.8f);
}

TEST_F(CraneLinksTest, StickParkedAtNeutralWithoutDeadManStaysInterlocked) {
  Sender a(&links, "a");
  a.Neutral();
  a.Slew(0.8f);
  a.Slew(0.8f, false);
  a.Slew(0.0f, false);  // neutral, but the dead-man is not held: does not count
  a.Slew(0.8f, false);
  a.Slew(0.8f, true);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0) << "motion restarted on the dead-man grip";
}

TEST_F(CraneLinksTest, InterlockAppliesPerAxis) {
  Sender a(&links, "a");
  a.Neutral();
  auto both = a.Base();
  both.slew_left = 0.5f;
  both.hoist_up = -0.5f;
  both.dead_man = false;
  a.Send(both);
  both.dead_man = true;
  both.hoist_up = 0.0f;  // hoist back to neutral, slew still over
  a.Send(both);
  both.hoist_up = 0.7f;
  a.Send(both);
  EXPECT_FLOAT_EQ(links.drive(0).sticks.hoist_up, 0.7f);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
}

TEST_F(CraneLinksTest, UnclaimedCommandsAreIgnoredAndReleaseFreesTheCrane) {
  Sender a(&links, "a");
  auto c = a.Base();
  c.claim = false;
  EXPECT_EQ(a.Send(c), LinkVerdict::kIgnoredUnclaimed);
  EXPECT_EQ(links.drive(0).state, ControlState::kFree);
  EXPECT_EQ(a.Neutral(), LinkVerdict::kAccepted);
  EXPECT_EQ(links.drive(0).state, ControlState::kRunning);
  auto release = a.Base();
  release.release_claim = true;
  EXPECT_EQ(a.Send(release), LinkVerdict::kAccepted);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_TRUE(links.drive(0).held);
  EXPECT_EQ(links.drive(0).state, ControlState::kFree);
  // A late message of the same station (claim still set, e.g. the console's last tick) does not
  // take the crane back unless it claims again; here it does claim, so it owns it again, held.
  EXPECT_EQ(a.Slew(0.5f), LinkVerdict::kAccepted);
  EXPECT_EQ(links.drive(0).state, ControlState::kNotArmed);
}

TEST_F(CraneLinksTest, WatchdogHoldsTheCraneAndDropsTheOwner) {
  links.OnCommand(Cmd("a", 1), 0);
  auto c = Cmd("a", 2);
  c.travel_forward = 1.0f;
  links.OnCommand(c, 10 * kMs);
  ASSERT_FALSE(links.drive(0).held);
  links.Tick(500 * kMs);  // 490 ms of silence: still fine
  EXPECT_FALSE(links.drive(0).held);
  links.Tick(511 * kMs);  // 501 ms
  EXPECT_TRUE(links.drive(0).held);
  EXPECT_EQ(links.drive(0).state, ControlState::kLinkLost);
  EXPECT_EQ(links.drive(0).sticks.travel_forward, 0.0);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_EQ(links.link_losses(), 1);
  EXPECT_NEAR(links.last_loss_detect_s(), 0.501, 1e-9);
  // The restarted console (new sequence from 1) claims again and must re-arm at neutral.
  c.sequence = 1;
  links.OnCommand(c, 600 * kMs);
  EXPECT_EQ(links.owner(0), "a");
  EXPECT_TRUE(links.drive(0).held);
  links.OnCommand(Cmd("a", 2), 610 * kMs);
  EXPECT_FALSE(links.drive(0).held);
  bool lost_event = false;
  for (const auto& e : links.TakeEvents()) lost_event |= e.alarm && e.code == 5;
  EXPECT_TRUE(lost_event);
}

TEST_F(CraneLinksTest, RiggingRequestsActOnRisingEdgeFromArmedOwner) {
  auto t = Cmd("a", 1);
  t.rigging_tie = true;
  links.OnCommand(t, 0);  // not armed yet at the first message? neutral + dead-man arms first
  EXPECT_TRUE(links.drive(0).tie_requested);
  links.TakeRequests(0);
  t.sequence = 2;
  links.OnCommand(t, 1);  // still held down: no new edge
  EXPECT_FALSE(links.drive(0).tie_requested);
  auto r = Cmd("a", 3);
  r.rigging_release = true;
  links.OnCommand(r, 2);
  EXPECT_TRUE(links.drive(0).release_requested);
}

}  // namespace
}  // namespace rig::physics_proc
