// Ownership, identity, sequence, arming, e-stop (latch, shared load, who may reset),
// zero-position interlock and watchdog rules of CraneLinks.
#include "physics-proc/crane_links.h"

#include <gtest/gtest.h>

namespace rig::physics_proc {
namespace {

constexpr int64_t kMs = 1000;

Station Operator(const std::string& id, int crane) { return {id, true, crane, false}; }
const Station kInstructor{"instructor", false, -1, true};

// One signed station sending commands for a crane with increasing sequences and clocks.
class Sender {
 public:
  Sender(CraneLinks* links, Station station, int crane = -1)
      : links_(links), station_(std::move(station)), crane_(crane < 0 ? station_.crane : crane) {}
  crane_msgs::lcmt_operator_command Base() const {
    crane_msgs::lcmt_operator_command c{};
    c.station_id = station_.id;
    c.crane_index = static_cast<int8_t>(crane_);
    c.claim = true;
    c.dead_man = true;
    return c;
  }
  LinkVerdict Send(crane_msgs::lcmt_operator_command c) {
    c.sequence = ++sequence_;
    c.utime = c.sequence;
    now_us_ += 20 * kMs;
    return links_->OnCommand(c, station_, now_us_, now_us_ * 1e-6);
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
  LinkVerdict EStop() {
    auto c = Base();
    c.e_stop = true;
    return Send(c);
  }
  // The console's reset pulse: a message without and one with the reset bit (a rising edge).
  LinkVerdict Reset() {
    Neutral();
    auto c = Base();
    c.e_stop_reset = true;
    return Send(c);
  }
  const Station& station() const { return station_; }
  int64_t now_us() const { return now_us_; }
  void set_sequence(int64_t s) { sequence_ = s; }

 private:
  CraneLinks* links_;
  Station station_;
  int crane_;
  int64_t sequence_ = 0;
  int64_t now_us_ = 0;
};

class CraneLinksTest : public ::testing::Test {
 protected:
  CraneLinks links{{"main", "tail"}, LinkSettings{0.5, 1.0, 0.05, true}};
  Sender a{&links, Operator("station-a", 0)};
  Sender b{&links, Operator("station-b", 1)};
};

TEST_F(CraneLinksTest, FirstClaimOwnsAndOthersAreRefused) {
  EXPECT_EQ(a.Neutral(), LinkVerdict::kAccepted);
  EXPECT_EQ(links.owner(0), "station-a");
  Sender intruder(&links, Operator("station-c", 0));
  EXPECT_EQ(intruder.Neutral(), LinkVerdict::kRejectedNotOwner);
  EXPECT_EQ(links.rejected(LinkVerdict::kRejectedNotOwner), 1);
  EXPECT_EQ(links.owner(0), "station-a");
  auto unclaimed = b.Base();
  unclaimed.claim = false;
  EXPECT_EQ(b.Send(unclaimed), LinkVerdict::kIgnoredUnclaimed);
  EXPECT_EQ(b.Neutral(), LinkVerdict::kAccepted);
  EXPECT_EQ(links.owner(1), "station-b");
}

TEST_F(CraneLinksTest, IdentityAndCraneComeFromTheSigner) {
  auto forged = a.Base();
  forged.station_id = "station-b";  // signed by station-a, claims to be station-b
  EXPECT_EQ(a.Send(forged), LinkVerdict::kRejectedIdentity);
  Sender wrong(&links, Operator("station-a", 0), /*crane=*/1);
  EXPECT_EQ(wrong.Neutral(), LinkVerdict::kRejectedWrongCrane) << "station-a may drive main only";
  EXPECT_EQ(links.owner(1), "");
  Sender observer(&links, Station{"spy", false, -1, false}, 0);
  EXPECT_EQ(observer.Neutral(), LinkVerdict::kRejectedIdentity) << "an observer drives nothing";
}

TEST_F(CraneLinksTest, StaleSequenceIsIgnoredAlsoAfterARelease) {
  a.set_sequence(5);
  ASSERT_EQ(a.Neutral(), LinkVerdict::kAccepted);  // sequence 6
  a.set_sequence(5);
  EXPECT_EQ(a.Neutral(), LinkVerdict::kIgnoredStale);
  a.set_sequence(10);
  auto release = a.Base();
  release.release_claim = true;
  ASSERT_EQ(a.Send(release), LinkVerdict::kAccepted);  // 11
  ASSERT_EQ(links.owner(0), "");
  a.set_sequence(8);  // an old claim message played back after the release
  EXPECT_EQ(a.Neutral(), LinkVerdict::kIgnoredStale);
  EXPECT_EQ(links.owner(0), "") << "a replayed claim took the crane back";
}

TEST_F(CraneLinksTest, AnOwnerThatStopsClaimingHasReleased) {
  a.Neutral();
  a.Slew(0.5f);
  auto let_go = a.Base();
  let_go.claim = false;
  let_go.slew_left = 0.5f;
  EXPECT_EQ(a.Send(let_go), LinkVerdict::kAccepted);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
  EXPECT_EQ(links.drive(0).state, ControlState::kFree);
}

TEST_F(CraneLinksTest, ArmsOnlyAtNeutralAndDrivesOnlyWithDeadMan) {
  auto c = a.Base();
  c.hoist_up = 0.8f;
  a.Send(c);  // claims, but sticks are not neutral: not armed
  EXPECT_TRUE(links.drive(0).held);
  EXPECT_EQ(links.drive(0).sticks.hoist_up, 0.0);
  a.Neutral();
  EXPECT_TRUE(links.armed(0));
  EXPECT_FALSE(links.drive(0).held);
  a.Send(c);
  EXPECT_FLOAT_EQ(links.drive(0).sticks.hoist_up, 0.8f);
  c.dead_man = false;
  a.Send(c);
  EXPECT_EQ(links.drive(0).sticks.hoist_up, 0.0) << "dead-man released: sticks ignored";
}

TEST_F(CraneLinksTest, SticksInsideTheNeutralBandDoNotCreepButFineApproachWorks) {
  a.Neutral();
  a.Slew(0.049f);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0) << "a stick resting inside the band crept";
  a.Slew(0.06f);
  EXPECT_FLOAT_EQ(links.drive(0).sticks.slew_left, 0.06f);
  a.Slew(0.03f);  // easing off toward a target: still applied
  EXPECT_FLOAT_EQ(links.drive(0).sticks.slew_left, 0.03f);
  a.Slew(0.0f);
  a.Slew(0.03f);  // from neutral again: inside the band, nothing
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
  a.Slew(0.049f, false);  // and after a dead-man re-grip, a resting stick does not creep
  a.Slew(0.049f, true);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
}

TEST_F(CraneLinksTest, EStopLatchesThroughASecondPressAndStopsAtOnce) {
  a.Neutral();
  ASSERT_EQ(links.drive(0).state, ControlState::kRunning);
  a.EStop();
  EXPECT_TRUE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).state, ControlState::kEStop);
  EXPECT_EQ(links.drive(0).e_stop_station, "station-a");
  a.Neutral();
  EXPECT_TRUE(links.drive(0).e_stop) << "e-stop cleared by a message without it";
  a.EStop();
  a.Neutral();
  EXPECT_TRUE(links.drive(0).e_stop) << "e-stop cleared by a second press";
  a.Slew(0.5f);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
}

TEST_F(CraneLinksTest, EStopSurvivesReleaseAndReClaimOnlyItsPresserResetsIt) {
  a.Neutral();
  a.EStop();
  auto release = a.Base();
  release.release_claim = true;
  a.Send(release);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_TRUE(links.drive(0).e_stop) << "releasing the claim cleared the e-stop";
  a.Neutral();  // claims again: still latched, not armed
  EXPECT_EQ(links.owner(0), "station-a");
  EXPECT_TRUE(links.drive(0).e_stop) << "a new claim cleared the e-stop";
  EXPECT_FALSE(links.armed(0));
  auto pressed_and_reset = a.Base();
  pressed_and_reset.e_stop_reset = true;
  pressed_and_reset.e_stop = true;  // reset while the e-stop is still pressed: refused
  a.Send(pressed_and_reset);
  EXPECT_TRUE(links.drive(0).e_stop);
  a.Reset();
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).e_stop_station, "");
  EXPECT_FALSE(links.armed(0)) << "a reset must not arm: the owner re-arms at neutral";
  EXPECT_EQ(links.drive(0).state, ControlState::kNotArmed);
  a.Neutral();
  EXPECT_TRUE(links.armed(0));
}

TEST_F(CraneLinksTest, PartnerEStopIsAcceptedAndHoldsBothOnASharedLoad) {
  a.Neutral();
  b.Neutral();
  links.set_shared_load(true, 0);
  b.EStop();
  EXPECT_TRUE(links.drive(0).e_stop) << "the partner's e-stop did not hold the main crane";
  EXPECT_TRUE(links.drive(1).e_stop);
  EXPECT_EQ(links.drive(0).e_stop_station, "station-b");
  // The main crane's owner may not reset station-b's e-stop; station-b resets both.
  a.Reset();
  EXPECT_TRUE(links.drive(0).e_stop);
  bool refused = false;
  for (const auto& e : links.TakeEvents()) refused |= e.text.find("refused: only station-b") != std::string::npos;
  EXPECT_TRUE(refused);
  b.Reset();
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_FALSE(links.drive(1).e_stop);
}

TEST_F(CraneLinksTest, OverlappingPressesHoldTheLatchUntilEachPresserWithdraws) {
  a.Neutral();
  b.Neutral();
  links.set_shared_load(true, 0);
  a.EStop();
  b.EStop();
  EXPECT_EQ(links.drive(0).e_stop_station, "station-a, station-b");
  EXPECT_EQ(links.drive(1).e_stop_station, "station-a, station-b");
  // station-a's reset withdraws its own press only: station-b's press still holds both cranes.
  a.Reset();
  EXPECT_TRUE(links.drive(0).e_stop) << "one presser's reset cleared the other's press";
  EXPECT_TRUE(links.drive(1).e_stop);
  EXPECT_EQ(links.drive(0).e_stop_station, "station-b");
  bool told = false;
  for (const auto& e : links.TakeEvents()) told |= e.text.find("still latched by station-b") != std::string::npos;
  EXPECT_TRUE(told) << "the withdrawal must say who still holds the latch";
  b.Reset();
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_FALSE(links.drive(1).e_stop);
}

TEST_F(CraneLinksTest, ResetMaskingPresserWithdrawsOnlyTheCranesItPressed) {
  // Not shared: a presses main, the instructor presses tail. a's reset must leave tail latched.
  a.Neutral();
  b.Neutral();
  a.EStop();
  links.EStop(1, kInstructor, 1000);
  a.Reset();
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_TRUE(links.drive(1).e_stop) << "an operator's reset cleared the instructor's press";
  b.Reset();
  EXPECT_TRUE(links.drive(1).e_stop) << "a station that pressed nothing reset a latch";
  EXPECT_TRUE(links.Reset(1, kInstructor));
  EXPECT_FALSE(links.drive(1).e_stop);
}

TEST_F(CraneLinksTest, TyingTheLoadExtendsALatchToTheOtherCrane) {
  a.Neutral();
  b.Neutral();
  b.EStop();
  ASSERT_FALSE(links.drive(0).e_stop);
  links.set_shared_load(true, 0);
  EXPECT_TRUE(links.drive(0).e_stop) << "main tied to a load held by a latched tail crane runs on";
  EXPECT_EQ(links.drive(0).e_stop_station, "station-b");
  b.Reset();
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_FALSE(links.drive(1).e_stop);
}

TEST_F(CraneLinksTest, PresserListIsBoundedForTheMessage) {
  for (int i = 0; i < 6; ++i) links.EStop(0, Station{"instructor-" + std::to_string(i), false, -1, true}, 1000);
  EXPECT_EQ(links.pressers(0).size(), 6u);
  EXPECT_EQ(links.drive(0).e_stop_station, "instructor-0, instructor-1, instructor-2 +3 more");
}

TEST_F(CraneLinksTest, WithoutASharedLoadAnEStopHoldsItsCraneOnly) {
  a.Neutral();
  b.Neutral();
  links.set_shared_load(false, 0);
  b.EStop();
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_TRUE(links.drive(1).e_stop);
  Sender b_on_main(&links, Operator("station-b", 1), /*crane=*/0);
  b_on_main.set_sequence(100);
  EXPECT_EQ(b_on_main.EStop(), LinkVerdict::kRejectedWrongCrane) << "b may not drive main ...";
  EXPECT_TRUE(links.drive(0).e_stop) << "... but its e-stop for main counts";
}

TEST_F(CraneLinksTest, InstructorStopsEverythingAndResetsAnyLatch) {
  a.Neutral();
  b.Neutral();
  links.EStop(-1, kInstructor, 1000);
  EXPECT_TRUE(links.drive(0).e_stop);
  EXPECT_TRUE(links.drive(1).e_stop);
  EXPECT_EQ(links.drive(1).e_stop_station, "instructor");
  a.Reset();
  EXPECT_TRUE(links.drive(0).e_stop) << "an operator reset the instructor's e-stop";
  EXPECT_TRUE(links.Reset(-1, kInstructor));
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_FALSE(links.drive(1).e_stop);
  b.EStop();
  EXPECT_TRUE(links.Reset(1, kInstructor)) << "the instructor resets an operator's e-stop";
  EXPECT_FALSE(links.drive(1).e_stop);
}

TEST_F(CraneLinksTest, AClaimCarryingAResetDoesNotClearAnotherStationsEStop) {
  a.Neutral();
  a.EStop();
  links.Tick(10 * 1000 * kMs, 10.0);  // station-a's link lost; the latch stays
  Sender c(&links, Operator("station-c", 0));
  auto claim_and_reset = c.Base();
  claim_and_reset.e_stop_reset = true;
  c.Send(claim_and_reset);
  EXPECT_TRUE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).e_stop_station, "station-a");
}

TEST_F(CraneLinksTest, EStopSurvivesTheWatchdog) {
  a.Neutral();
  a.EStop();
  links.Tick(10 * 1000 * kMs, 10.0);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_TRUE(links.drive(0).e_stop);
  EXPECT_EQ(links.drive(0).state, ControlState::kEStop);
}

TEST_F(CraneLinksTest, DeadManReGripWithDeflectedStickMovesNothingUntilNeutral) {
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
  a.Slew(0.0f);
  EXPECT_EQ(links.drive(0).interlock_mask, 0);
  a.Slew(0.8f);
  EXPECT_FLOAT_EQ(links.drive(0).sticks.slew_left, 0.8f);
}

TEST_F(CraneLinksTest, StickParkedAtNeutralWithoutDeadManStaysInterlocked) {
  a.Neutral();
  a.Slew(0.8f);
  a.Slew(0.8f, false);
  a.Slew(0.0f, false);  // neutral, but the dead-man is not held: does not count
  a.Slew(0.8f, false);
  a.Slew(0.8f, true);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0) << "motion restarted on the dead-man grip";
}

TEST_F(CraneLinksTest, InterlockAppliesPerAxis) {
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

TEST_F(CraneLinksTest, WatchdogHoldsTheCraneInWallTime) {
  a.Neutral();
  a.Slew(1.0f);
  ASSERT_FALSE(links.drive(0).held);
  const int64_t last = a.now_us();
  links.Tick(last + 490 * kMs, last * 1e-6 + 0.49);
  EXPECT_FALSE(links.drive(0).held);
  links.Tick(last + 501 * kMs, last * 1e-6 + 0.501);
  EXPECT_TRUE(links.drive(0).held);
  EXPECT_EQ(links.drive(0).state, ControlState::kLinkLost);
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
  EXPECT_EQ(links.owner(0), "");
  EXPECT_EQ(links.link_losses(), 1);
  EXPECT_NEAR(links.last_loss_detect_s(), 0.501, 1e-9);
  // The console comes back and must re-arm at neutral.
  a.Slew(1.0f);
  EXPECT_EQ(links.owner(0), "station-a");
  EXPECT_TRUE(links.drive(0).held);
  a.Neutral();
  EXPECT_FALSE(links.drive(0).held);
}

TEST_F(CraneLinksTest, WatchdogHoldsTheCraneInSimulatedTime) {
  a.Neutral();
  a.Slew(1.0f);
  const int64_t last = a.now_us();
  // 125 ms of wall time at a time scale of 8 is 1.0 s of simulated time.
  links.Tick(last + 120 * kMs, last * 1e-6 + 0.96);
  EXPECT_FALSE(links.drive(0).held);
  links.Tick(last + 126 * kMs, last * 1e-6 + 1.008);
  EXPECT_TRUE(links.drive(0).held) << "a dead console's crane kept moving in simulated time";
}

TEST_F(CraneLinksTest, RiggingRequestsNeedAnArmedOwnerHoldingTheDeadMan) {
  a.Neutral();
  auto t = a.Base();
  t.rigging_tie = true;
  a.Send(t);
  EXPECT_TRUE(links.drive(0).tie_requested);
  links.TakeRequests(0);
  a.Send(t);  // still held down: no new edge
  EXPECT_FALSE(links.drive(0).tie_requested);
  auto r = a.Base();
  r.rigging_release = true;
  r.dead_man = false;  // hands off: refused
  a.Send(r);
  EXPECT_FALSE(links.drive(0).release_requested);
  a.Neutral();
  r.dead_man = true;
  a.Send(r);
  EXPECT_TRUE(links.drive(0).release_requested);
}

}  // namespace
}  // namespace rig::physics_proc
