// Channel names and the LCM URL rule (ttl 0 or 1 only).
#include "transport/channels.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::transport {
namespace {

TEST(Channels, NamesAndTypes) {
  EXPECT_STREQ(kWorldStateChannel, "world_state");
  EXPECT_STREQ(kSceneDescriptionChannel, "scene_description");
  EXPECT_STREQ(kOperatorCommandChannel, "operator_command");
  EXPECT_STREQ(kEventsChannel, "events");
  EXPECT_STREQ(kHeartbeatChannel, "heartbeat");
  EXPECT_STREQ(kInstructorCommandChannel, "instructor_command");
  EXPECT_STREQ(ChannelTypeName(kWorldStateChannel), crane_msgs::lcmt_world_state::getTypeName());
  EXPECT_STREQ(ChannelTypeName(kSceneDescriptionChannel),
               crane_msgs::lcmt_scene_description::getTypeName());
  EXPECT_STREQ(ChannelTypeName(kOperatorCommandChannel),
               crane_msgs::lcmt_operator_command::getTypeName());
  EXPECT_STREQ(ChannelTypeName(kEventsChannel), crane_msgs::lcmt_alarm::getTypeName());
  EXPECT_STREQ(ChannelTypeName(kHeartbeatChannel), crane_msgs::lcmt_heartbeat::getTypeName());
  EXPECT_STREQ(ChannelTypeName(kInstructorCommandChannel), "lcmt_instructor_command");
  EXPECT_STREQ(ChannelTypeName(kSessionNoticeChannel), "lcmt_session_notice");
  EXPECT_STREQ(ChannelTypeName(kInputJournalChannel), "lcmt_input");
  EXPECT_STREQ(ChannelTypeName(kInstructorEventsChannel), crane_msgs::lcmt_alarm::getTypeName());
  EXPECT_EQ(ChannelTypeName("WORLD_STATE"), nullptr);
  EXPECT_EQ(std::size(kAllChannels), 9u);
}

TEST(LcmUrl, DefaultIsHostPrivate) {
  EXPECT_EQ(DefaultLcmUrl(), "udpm://239.255.76.67:7667?ttl=0");
  EXPECT_EQ(LcmUrlTtl(DefaultLcmUrl()), 0);
  EXPECT_EQ(LcmUrlTtl(kLanLcmUrl), 1);
}

TEST(LcmUrl, ParsesTtl) {
  EXPECT_EQ(LcmUrlTtl("udpm://239.255.76.67:7667"), 0);
  EXPECT_EQ(LcmUrlTtl("udpm://239.255.76.67:7667?recv_buf_size=2097152&ttl=1"), 1);
  EXPECT_EQ(LcmUrlTtl("udpm://239.255.76.67:7667?ttl=1&ttl=7"), 7);
  EXPECT_EQ(LcmUrlTtl("mpudpm://239.255.76.67:7667?ttl=32"), 32);
  EXPECT_EQ(LcmUrlTtl("udpm://239.255.76.67:7667?ttl=-1"), -1);
  EXPECT_EQ(LcmUrlTtl("udpm://239.255.76.67:7667?ttl="), -1);
  EXPECT_EQ(LcmUrlTtl("udpm://239.255.76.67:7667?ttl=1x"), -1);
  EXPECT_EQ(LcmUrlTtl("memq://"), 0);
  EXPECT_EQ(LcmUrlTtl("file:///tmp/log?mode=r"), 0);
}

TEST(LcmUrl, RefusesTtlAboveOne) {
  std::string why;
  EXPECT_TRUE(CheckLcmUrl("udpm://239.255.76.67:7667?ttl=0", &why));
  EXPECT_TRUE(CheckLcmUrl("udpm://239.255.76.67:7667?ttl=1", &why));
  EXPECT_FALSE(CheckLcmUrl("udpm://239.255.76.67:7667?ttl=2", &why));
  EXPECT_EQ(why,
            "LCM URL 'udpm://239.255.76.67:7667?ttl=2': ttl=2 would route packets off the "
            "segment; allowed: ttl=0 (this host) or ttl=1 (private LAN segment)");
  EXPECT_FALSE(CheckLcmUrl("udpm://239.255.76.67:7667?ttl=abc", &why));
  EXPECT_NE(why.find("not a number"), std::string::npos);
  EXPECT_FALSE(CheckLcmUrl("udpm://239.255.76.67:7667?ttl=255", nullptr));
}

TEST(LcmUrl, ResolvePrefersFlagThenEnvironment) {
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(ResolveLcmUrl(""), kDefaultLcmUrl);
  EXPECT_EQ(ResolveLcmUrl("memq://"), "memq://");
  ::setenv("LCM_DEFAULT_URL", "udpm://239.255.76.68:7668?ttl=1", 1);
  EXPECT_EQ(ResolveLcmUrl(""), "udpm://239.255.76.68:7668?ttl=1");
  ::setenv("LCM_DEFAULT_URL", "udpm://239.255.76.68:7668?ttl=3", 1);
  EXPECT_THROW(ResolveLcmUrl(""), std::invalid_argument);
  ::unsetenv("LCM_DEFAULT_URL");
}

}  // namespace
}  // namespace rig::transport
