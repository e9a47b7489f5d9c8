// SafeSubscriber over LCM's in-process memq:// provider (no network): delivery, per-channel
// counting of every hostile packet, rate-limited logging, handler exceptions, wiring errors.
#include "transport/subscriber.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/envelope.h"
#include "transport/keys.h"
#include "transport/roster.h"
#include "transport/testing/hostile_packets.h"
#include "transport/testing/sample_messages.h"

namespace rig::transport {
namespace {

using namespace crane_msgs;

class SafeSubscriberTest : public ::testing::Test {
 protected:
  SafeSubscriberTest() : lcm_("memq://") {
    options_.log = [this](const std::string& line) { lines_.push_back(line); };
    options_.now_us = [this] { return now_us_; };
  }

  template <class T>
  void Publish(const std::string& channel, const T& message) {
    const std::vector<uint8_t> bytes = testing::Encode(message);
    Publish(channel, bytes);
  }
  void Publish(const std::string& channel, const std::vector<uint8_t>& bytes) {
    ASSERT_EQ(lcm_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size())), 0);
  }

  lcm::LCM lcm_;
  SafeSubscriberOptions options_;
  std::vector<std::string> lines_;
  int64_t now_us_ = 1000000;
};

TEST_F(SafeSubscriberTest, DeliversValidMessages) {
  SafeSubscriber subscriber(&lcm_, options_);
  std::vector<int64_t> sequences;
  subscriber.Subscribe<lcmt_operator_command>(
      kOperatorCommandChannel,
      [&](const lcmt_operator_command& command, const lcm::ReceiveBuffer& buffer) {
        sequences.push_back(command.sequence);
        EXPECT_GT(buffer.data_size, 8u);
      });
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    lcmt_operator_command command = testing::SampleMessage<lcmt_operator_command>(seed);
    command.sequence = seed;
    Publish(kOperatorCommandChannel, command);
  }
  EXPECT_EQ(subscriber.HandleFor(0), 3);
  EXPECT_EQ(sequences, (std::vector<int64_t>{1, 2, 3}));
  EXPECT_EQ(subscriber.accepted(kOperatorCommandChannel), 3);
  EXPECT_EQ(subscriber.rejected(kOperatorCommandChannel), 0);
  EXPECT_TRUE(lines_.empty());
}

// A listener of rig-replay: a signature counter that goes back is the player's seek (the counters
// are forgotten and the packet opened again); by default, as on a live rig, it is refused.
TEST_F(SafeSubscriberTest, AReplayListenerTakesACounterThatGoesBackForASeek) {
  const MemberKey physics = GenerateKey("physics");
  Roster roster;
  roster.session_id = RandomSessionId();
  roster.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  roster.members = {{"physics", Role::kPhysics, "", physics.public_key()}};
  Signer signer(roster, physics, /*first_counter=*/1000);
  std::vector<std::vector<uint8_t>> sealed;  // counters 1000, 1001, 1002
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const std::vector<uint8_t>* out = nullptr;
    ASSERT_TRUE(signer.Seal(kWorldStateChannel, testing::SampleMessage<lcmt_world_state>(seed), 0, &out));
    sealed.push_back(*out);
  }
  for (const bool replay : {false, true}) {
    SafeSubscriberOptions options = options_;
    // A recorded log's reader checks no age either, but keeps the counters: only a replay
    // listener's verifier takes a counter that goes back as a seek.
    options.verifier = std::make_shared<Verifier>(roster, replay ? ReplayListenerSettings() : RecordedLogSettings());
    options.replay_listener = replay;
    SafeSubscriber subscriber(&lcm_, options);
    int delivered = 0;
    subscriber.Subscribe<lcmt_world_state>(kWorldStateChannel,
                                           [&](const lcmt_world_state&, const lcm::ReceiveBuffer&) { ++delivered; });
    // Played from the first state to the third, then sought back to the first.
    for (const int i : {0, 1, 2, 0, 1}) Publish(kWorldStateChannel, sealed[i]);
    EXPECT_EQ(subscriber.HandleFor(0), 5);
    if (replay) {
      EXPECT_EQ(delivered, 5);
      EXPECT_EQ(subscriber.rejected_total(), 0);
      EXPECT_EQ(subscriber.counter_resets(), 1);  // once: after it, 1001 follows 1000 again
    } else {
      EXPECT_EQ(delivered, 3);
      EXPECT_EQ(subscriber.rejected(kWorldStateChannel, DecodeError::kReplayed), 2);
      EXPECT_EQ(subscriber.counter_resets(), 0);
    }
  }
  // Without the roster a replay listener reads the envelopes' payloads, unverified; a plain
  // message still passes as before. A subscriber that is no replay listener cannot read them.
  for (const bool replay : {false, true}) {
    SafeSubscriberOptions options = options_;
    options.replay_listener = replay;
    SafeSubscriber subscriber(&lcm_, options);
    std::vector<int64_t> utimes;
    subscriber.Subscribe<lcmt_world_state>(
        kWorldStateChannel, [&](const lcmt_world_state& m, const lcm::ReceiveBuffer&) { utimes.push_back(m.utime); });
    Publish(kWorldStateChannel, sealed[2]);
    Publish(kWorldStateChannel, testing::SampleMessage<lcmt_world_state>(4));
    EXPECT_EQ(subscriber.HandleFor(0), 2);
    if (replay) {
      EXPECT_EQ(utimes, (std::vector<int64_t>{testing::SampleMessage<lcmt_world_state>(3).utime,
                                              testing::SampleMessage<lcmt_world_state>(4).utime}));
    } else {
      EXPECT_EQ(utimes, (std::vector<int64_t>{testing::SampleMessage<lcmt_world_state>(4).utime}));
      EXPECT_EQ(subscriber.rejected(kWorldStateChannel), 1);
    }
  }
}

// The whole corpus of every type on every typed channel: each packet counted once, the process
// alive, one log line per channel (the fake clock does not move), valid messages still decoded.
TEST_F(SafeSubscriberTest, SurvivesTheHostileCorpusAndCountsEachPacket) {
  SafeSubscriber subscriber(&lcm_, options_);
  int worlds = 0, scenes = 0, commands = 0, events = 0, heartbeats = 0;
  subscriber.Subscribe<lcmt_world_state>(
      kWorldStateChannel, [&](const lcmt_world_state&, const lcm::ReceiveBuffer&) { ++worlds; });
  subscriber.Subscribe<lcmt_scene_description>(
      kSceneDescriptionChannel,
      [&](const lcmt_scene_description&, const lcm::ReceiveBuffer&) { ++scenes; });
  subscriber.Subscribe<lcmt_operator_command>(
      kOperatorCommandChannel,
      [&](const lcmt_operator_command&, const lcm::ReceiveBuffer&) { ++commands; });
  subscriber.Subscribe<lcmt_alarm>(
      kEventsChannel, [&](const lcmt_alarm&, const lcm::ReceiveBuffer&) { ++events; });
  subscriber.Subscribe<lcmt_heartbeat>(
      kHeartbeatChannel, [&](const lcmt_heartbeat&, const lcm::ReceiveBuffer&) { ++heartbeats; });

  const testing::HostileOptions options{8, 7};
  std::vector<std::vector<testing::HostilePacket>> corpus = {
      testing::MakeHostilePackets<lcmt_alarm>(options),
      testing::MakeHostilePackets<lcmt_body_pose>(options),
      testing::MakeHostilePackets<lcmt_crane_geometry>(options),
      testing::MakeHostilePackets<lcmt_crane_state>(options),
      testing::MakeHostilePackets<lcmt_heartbeat>(options),
      testing::MakeHostilePackets<lcmt_operator_command>(options),
      testing::MakeHostilePackets<lcmt_scene_description>(options),
      testing::MakeHostilePackets<lcmt_steel_element>(options),
      testing::MakeHostilePackets<lcmt_world_state>(options)};
  int64_t per_channel = 0;
  for (const auto& packets : corpus) per_channel += static_cast<int64_t>(packets.size());
  const std::vector<std::string> typed = {kWorldStateChannel, kSceneDescriptionChannel,
                                          kOperatorCommandChannel, kEventsChannel,
                                          kHeartbeatChannel};
  for (const std::string& channel : typed) {
    for (const auto& packets : corpus) {
      for (const auto& packet : packets) {
        Publish(channel, packet.bytes);
        ASSERT_EQ(subscriber.HandleFor(0), 1);
      }
    }
  }
  for (const std::string& channel : typed) {
    EXPECT_EQ(subscriber.rejected(channel), per_channel) << channel;
    EXPECT_EQ(subscriber.accepted(channel), 0) << channel;
  }
  EXPECT_EQ(subscriber.rejected_total(), 5 * per_channel);
  EXPECT_GT(subscriber.rejected(kWorldStateChannel, DecodeError::kBadArrayLength), 0);
  EXPECT_GT(subscriber.rejected(kWorldStateChannel, DecodeError::kBadFingerprint), 0);
  EXPECT_GT(subscriber.rejected(kWorldStateChannel, DecodeError::kNonFinite), 0);
  EXPECT_EQ(lines_.size(), typed.size());  // one line per channel: the clock stood still

  Publish(kWorldStateChannel, testing::SampleMessage<lcmt_world_state>(1));
  Publish(kSceneDescriptionChannel, testing::SampleMessage<lcmt_scene_description>(1));
  Publish(kOperatorCommandChannel, testing::SampleMessage<lcmt_operator_command>(1));
  Publish(kEventsChannel, testing::SampleMessage<lcmt_alarm>(1));
  Publish(kHeartbeatChannel, testing::SampleMessage<lcmt_heartbeat>(1));
  EXPECT_EQ(subscriber.HandleFor(0), 5);
  EXPECT_EQ(worlds + scenes + commands + events + heartbeats, 5);
  EXPECT_EQ(subscriber.accepted(kEventsChannel), 1);
}

TEST_F(SafeSubscriberTest, LogsAtMostOneLinePerChannelPerInterval) {
  SafeSubscriber subscriber(&lcm_, options_);
  subscriber.Subscribe<lcmt_heartbeat>(kHeartbeatChannel,
                                       [](const lcmt_heartbeat&, const lcm::ReceiveBuffer&) {});
  const std::vector<uint8_t> garbage = {1, 2, 3};
  for (int i = 0; i < 50; ++i) Publish(kHeartbeatChannel, garbage);
  EXPECT_EQ(subscriber.HandleFor(0), 50);
  ASSERT_EQ(lines_.size(), 1u);
  EXPECT_EQ(lines_[0],
            "rig_transport: rejected 3-byte packet on 'heartbeat' (lcmt_heartbeat): kTooSmall: "
            "lcmt_heartbeat: packet of 3 bytes is shorter than the 8-byte fingerprint "
            "[1 rejected on this channel]");

  now_us_ += 999999;  // still inside the interval
  Publish(kHeartbeatChannel, garbage);
  subscriber.HandleFor(0);
  EXPECT_EQ(lines_.size(), 1u);

  now_us_ += 1;  // one interval after the first line
  Publish(kHeartbeatChannel, garbage);
  subscriber.HandleFor(0);
  ASSERT_EQ(lines_.size(), 2u);
  EXPECT_NE(lines_[1].find("[52 rejected on this channel, 50 not logged since the last line]"),
            std::string::npos)
      << lines_[1];
  EXPECT_EQ(subscriber.rejected(kHeartbeatChannel), 52);
  EXPECT_EQ(subscriber.rejected(kHeartbeatChannel, DecodeError::kTooSmall), 52);

  lines_.clear();
  subscriber.LogSummary();
  ASSERT_EQ(lines_.size(), 1u);
  EXPECT_EQ(lines_[0],
            "rig_transport: summary: heartbeat lcmt_heartbeat: 0 accepted, 52 rejected "
            "(kTooSmall 52)");
}

TEST_F(SafeSubscriberTest, HandlerExceptionsAreCaughtAndCounted) {
  SafeSubscriber subscriber(&lcm_, options_);
  subscriber.Subscribe<lcmt_alarm>(kEventsChannel, [](const lcmt_alarm&, const lcm::ReceiveBuffer&) {
    throw std::runtime_error("consumer bug");
  });
  Publish(kEventsChannel, testing::SampleMessage<lcmt_alarm>(1));
  Publish(kEventsChannel, testing::SampleMessage<lcmt_alarm>(2));
  EXPECT_EQ(subscriber.HandleFor(0), 2);
  EXPECT_EQ(subscriber.accepted(kEventsChannel), 2);
  EXPECT_EQ(subscriber.handler_failures(kEventsChannel), 2);
  EXPECT_EQ(subscriber.rejected(kEventsChannel), 0);
  ASSERT_FALSE(lines_.empty());
  EXPECT_EQ(lines_[0], "rig_transport: handler for 'events' threw: consumer bug");
}

TEST_F(SafeSubscriberTest, OneTypePerChannel) {
  SafeSubscriber subscriber(&lcm_, options_);
  subscriber.Subscribe<lcmt_alarm>(kEventsChannel, [](const lcmt_alarm&, const lcm::ReceiveBuffer&) {});
  try {
    subscriber.Subscribe<lcmt_heartbeat>(kEventsChannel,
                                         [](const lcmt_heartbeat&, const lcm::ReceiveBuffer&) {});
    FAIL() << "second Subscribe on one channel did not throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "SafeSubscriber: channel 'events' already subscribed as lcmt_alarm, cannot add "
                 "lcmt_heartbeat");
  }
}

TEST_F(SafeSubscriberTest, HandleForIsBoundedInTimeAndCount) {
  SafeSubscriber subscriber(&lcm_, options_);
  subscriber.Subscribe<lcmt_heartbeat>(kHeartbeatChannel,
                                       [](const lcmt_heartbeat&, const lcm::ReceiveBuffer&) {});
  EXPECT_EQ(subscriber.HandleFor(30), 0);  // nothing arrives: returns after ~30 ms
  for (int i = 0; i < 10; ++i) Publish(kHeartbeatChannel, testing::SampleMessage<lcmt_heartbeat>(1));
  EXPECT_EQ(subscriber.HandleFor(1000, 4), 4);
  EXPECT_EQ(subscriber.HandleFor(0), 6);
  EXPECT_EQ(subscriber.accepted(kHeartbeatChannel), 10);
  EXPECT_EQ(subscriber.accepted("no_such_channel"), 0);
}

}  // namespace
}  // namespace rig::transport
