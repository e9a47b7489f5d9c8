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
  EXPECT_EQ(links.OnCommand(free, 10 * kMs), LinkVerdict::kRejectedNoClaim);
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

TEST_F(CraneLinksTest, EStopLatchesUntilReArmedAtNeutral) {
  links.OnCommand(Cmd("a", 1), 0);
  auto e = Cmd("a", 2);
  e.e_stop = true;
  links.OnCommand(e, 1);
  EXPECT_TRUE(links.drive(0).e_stop);
  auto moving = Cmd("a", 3);
  moving.slew_left = 0.5f;
  links.OnCommand(moving, 2);
  EXPECT_TRUE(links.drive(0).e_stop) << "e-stop stays latched while sticks are deflected";
  EXPECT_EQ(links.drive(0).sticks.slew_left, 0.0);
  links.OnCommand(Cmd("a", 4), 3);
  EXPECT_FALSE(links.drive(0).e_stop);
  EXPECT_TRUE(links.armed(0));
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
