// The operator command as physics receives it: identity fields, sequence, claim, stick
// sanitising, the 0.5 s rigging pulses, and neutral sticks while the physics link is down.
#include "console/command_builder.h"

#include <gtest/gtest.h>

#include <limits>

namespace rig::console {
namespace {

constexpr int64_t kMs = 1000;

CommandBuilderSettings Settings(bool require_neutral = true, bool claim_at_start = true) {
  CommandBuilderSettings s;
  s.claim_at_start = claim_at_start;
  s.station_id = "station-b";
  s.crane_index = 1;
  s.first_sequence = 1700000000000000;
  s.require_neutral_after_loss = require_neutral;
  return s;
}

StickInput Sticks(double travel, double slew, double boom, double hoist) {
  StickInput in;
  in.sticks = {travel, slew, boom, hoist};
  in.dead_man = true;
  return in;
}

TEST(CommandBuilderTest, IdentitySequenceAndClaim) {
  CommandBuilder b(Settings());
  int64_t previous = -1;
  for (int i = 0; i < 5; ++i) {
    const auto m = b.Next(StickInput(), true, 1000 + i, i * 20 * kMs);
    EXPECT_EQ(m.station_id, "station-b");
    EXPECT_EQ(m.crane_index, 1);
    EXPECT_EQ(m.claim, 1);
    EXPECT_EQ(m.release_claim, 0);
    EXPECT_EQ(m.utime, 1000 + i);
    EXPECT_GT(m.sequence, previous);
    previous = m.sequence;
  }
  EXPECT_EQ(previous, 1700000000000000 + 4);
  EXPECT_EQ(b.Closing(2000, false).sequence, previous + 1);  // the shutdown message continues it
  EXPECT_EQ(b.sent(), 6);
}

TEST(CommandBuilderTest, SticksGoToTheirOwnFieldsSanitised) {
  CommandBuilder b(Settings());
  StickInput in = Sticks(0.1, -0.2, 0.3, -0.4);
  in.e_stop = true;
  auto m = b.Next(in, true, 0, 0);
  EXPECT_FLOAT_EQ(m.travel_forward, 0.1f);
  EXPECT_FLOAT_EQ(m.slew_left, -0.2f);
  EXPECT_FLOAT_EQ(m.boom_up, 0.3f);
  EXPECT_FLOAT_EQ(m.hoist_up, -0.4f);
  EXPECT_EQ(m.dead_man, 1);
  EXPECT_EQ(m.e_stop, 1);
  m = b.Next(Sticks(std::numeric_limits<double>::quiet_NaN(), 3.0, -7.0, 1.0), true, 0, 0);
  EXPECT_EQ(m.travel_forward, 0.0f);
  EXPECT_EQ(m.slew_left, 1.0f);
  EXPECT_EQ(m.boom_up, -1.0f);
  EXPECT_EQ(m.hoist_up, 1.0f);
}

TEST(CommandBuilderTest, TieAndReleaseArePulsesOfHalfASecond) {
  CommandBuilder b(Settings());
  StickInput tie;
  tie.tie = true;
  EXPECT_EQ(b.Next(tie, true, 0, 100 * kMs).rigging_tie, 1);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 599 * kMs).rigging_tie, 1);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 600 * kMs).rigging_tie, 0);
  StickInput release;
  release.release = true;
  const auto m = b.Next(release, true, 0, 700 * kMs);
  EXPECT_EQ(m.rigging_release, 1);
  EXPECT_EQ(m.rigging_tie, 0);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 1201 * kMs).rigging_release, 0);
}

TEST(CommandBuilderTest, LinkLostSendsNeutralAndDropsRiggingRequests) {
  CommandBuilder b(Settings());
  const StickInput moving = Sticks(1.0, 1.0, 1.0, 1.0);
  EXPECT_EQ(b.Next(moving, true, 0, 0).hoist_up, 1.0f);
  StickInput blind = moving;
  blind.release = true;
  const auto m = b.Next(blind, false, 0, 20 * kMs);
  EXPECT_EQ(m.travel_forward, 0.0f);
  EXPECT_EQ(m.slew_left, 0.0f);
  EXPECT_EQ(m.boom_up, 0.0f);
  EXPECT_EQ(m.hoist_up, 0.0f);
  EXPECT_EQ(m.rigging_release, 0);
  EXPECT_EQ(m.dead_man, 1);  // the operator's hand, reported as it is
  EXPECT_EQ(m.claim, 1);
}

TEST(CommandBuilderTest, AfterALossSticksStayNeutralUntilReturnedToNeutral) {
  CommandBuilder b(Settings(true));
  const StickInput moving = Sticks(0.0, 0.0, 0.0, 0.8);
  b.Next(moving, true, 0, 0);
  b.Next(moving, false, 0, 20 * kMs);
  EXPECT_TRUE(b.awaiting_neutral());
  EXPECT_EQ(b.Next(moving, true, 0, 40 * kMs).hoist_up, 0.0f);  // link back, stick still over
  EXPECT_TRUE(b.awaiting_neutral());
  // Back within the neutral band: passed on as they are, and the latch is off.
  EXPECT_FLOAT_EQ(b.Next(Sticks(0.0, 0.02, 0.0, 0.03), true, 0, 60 * kMs).hoist_up, 0.03f);
  EXPECT_FALSE(b.awaiting_neutral());
  EXPECT_FLOAT_EQ(b.Next(moving, true, 0, 80 * kMs).hoist_up, 0.8f);
}

TEST(CommandBuilderTest, ScriptedSticksResumeWhenTheLinkReturns) {
  CommandBuilder b(Settings(false));
  const StickInput moving = Sticks(0.0, 0.5, 0.0, 0.0);
  b.Next(moving, true, 0, 0);
  EXPECT_EQ(b.Next(moving, false, 0, 20 * kMs).slew_left, 0.0f);
  EXPECT_FALSE(b.awaiting_neutral());
  EXPECT_FLOAT_EQ(b.Next(moving, true, 0, 40 * kMs).slew_left, 0.5f);
}

TEST(CommandBuilderTest, NoLatchBeforeTheFirstLink) {
  CommandBuilder b(Settings(true));
  b.Next(Sticks(0.0, 0.0, 0.0, 0.5), false, 0, 0);  // waiting for physics: never linked yet
  EXPECT_FALSE(b.awaiting_neutral());
  EXPECT_FLOAT_EQ(b.Next(Sticks(0.0, 0.0, 0.0, 0.5), true, 0, 20 * kMs).hoist_up, 0.5f);
}

TEST(CommandBuilderTest, ClosingMessageReleasesEverythingButAnEStop) {
  CommandBuilder b(Settings());
  StickInput in = Sticks(1.0, 1.0, 1.0, 1.0);
  in.tie = true;
  b.Next(in, true, 0, 0);
  auto m = b.Closing(5, false);
  EXPECT_EQ(m.hoist_up, 0.0f);
  EXPECT_EQ(m.dead_man, 0);
  EXPECT_EQ(m.rigging_tie, 0);
  EXPECT_EQ(m.claim, 0);
  EXPECT_EQ(m.release_claim, 1) << "closing a console must release its claim";
  EXPECT_EQ(m.e_stop, 0);
  EXPECT_EQ(m.utime, 5);
  CommandBuilder latched(Settings());
  m = latched.Closing(6, true);
  EXPECT_EQ(m.e_stop, 1) << "closing a console must not clear its e-stop";
}

TEST(CommandBuilderTest, ClaimOnlyAfterTheClaimActionAndReleaseIsAPulse) {
  CommandBuilder b(Settings(true, /*claim_at_start=*/false));
  EXPECT_EQ(b.Next(StickInput(), true, 0, 0).claim, 0);
  StickInput claim;
  claim.claim = true;
  EXPECT_EQ(b.Next(claim, true, 0, 20 * kMs).claim, 1);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 40 * kMs).claim, 1) << "the claim holds until released";
  StickInput release;
  release.release_claim = true;
  auto m = b.Next(release, true, 0, 60 * kMs);
  EXPECT_EQ(m.claim, 0);
  EXPECT_EQ(m.release_claim, 1);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 500 * kMs).release_claim, 1);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 570 * kMs).release_claim, 0);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 590 * kMs).claim, 0);
}

TEST(CommandBuilderTest, EStopResetIsAPulseNeverSentWithTheEStop) {
  CommandBuilder b(Settings());
  StickInput reset;
  reset.e_stop_reset = true;
  EXPECT_EQ(b.Next(reset, true, 0, 0).e_stop_reset, 1);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 400 * kMs).e_stop_reset, 1);
  StickInput pressed;
  pressed.e_stop = true;
  auto m = b.Next(pressed, true, 0, 420 * kMs);
  EXPECT_EQ(m.e_stop, 1);
  EXPECT_EQ(m.e_stop_reset, 0);
  EXPECT_EQ(b.Next(StickInput(), true, 0, 600 * kMs).e_stop_reset, 0);
}

}  // namespace
}  // namespace rig::console
