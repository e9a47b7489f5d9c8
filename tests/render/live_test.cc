// Live input end to end: the test makes a session (roster, physics and renderer keys), publishes
// a make-test-log replay on LCM (udpm, ttl 0, its own port) at its recorded pace, each message
// sealed with physics' key, while render-proc --headless listens (verifying), takes a screenshot
// at sim time 2 s and publishes signed heartbeats. An unsigned packet in between must be
// rejected and counted. Skipped where UDP multicast does not loop back.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <thread>

#include "crane_msgs/lcmt_heartbeat.hpp"
#include "transport/envelope.h"
#include "transport/keys.h"
#include "transport/roster.h"
#include "transport/subscriber.h"

namespace {

const std::string kOut = RENDER_TEST_OUT_DIR;
const std::string kTag = std::to_string(getpid());
// A port of its own so that a rig running on the same host is not disturbed.
const std::string kUrl = "udpm://239.255.76.67:" + std::to_string(17000 + getpid() % 1000) + "?ttl=0";

struct HeartbeatCounter {
  int count = 0;
  int64_t rejected = -1;
  void Handle(const crane_msgs::lcmt_heartbeat& hb) {
    if (hb.process == "render-proc") {
      ++count;
      rejected = hb.rejected_packets;
    }
  }
};

// A fresh session in a temporary folder: roster with physics and render-station-a, the
// renderer's key file. Returns the physics key.
rig::transport::MemberKey MakeSession(const std::string& dir, rig::transport::Roster* roster) {
  using namespace rig::transport;
  const MemberKey physics = GenerateKey("physics");
  const MemberKey render = GenerateKey("render-station-a");
  roster->session_id = RandomSessionId();
  roster->lcm_url = kUrl;
  roster->members = {{"physics", Role::kPhysics, "", physics.public_key()},
                     {"render-station-a", Role::kObserver, "", render.public_key()}};
  std::remove((dir + "/roster.yaml").c_str());
  WriteRoster(*roster, dir + "/roster.yaml");
  std::remove((dir + "/render.key").c_str());
  WriteSecretKey(dir + "/render.key", render);
  return physics;
}

bool MulticastLoopsBack(lcm::LCM* lcm) {
  int received = 0;
  auto* sub = lcm->subscribeFunction<int*>(
      "probe", [](const lcm::ReceiveBuffer*, const std::string&, int* n) { ++*n; }, &received);
  const uint8_t byte = 0;
  for (int i = 0; i < 5 && received == 0; ++i) {
    lcm->publish("probe", &byte, 1);
    lcm->handleTimeout(200);
  }
  lcm->unsubscribe(sub);
  return received > 0;
}

TEST(LiveTest, ScreenshotFromLiveStatesAndHeartbeats) {
  lcm::LCM lcm(kUrl);
  if (!lcm.good() || !MulticastLoopsBack(&lcm)) GTEST_SKIP() << "no multicast loopback for " << kUrl;
  const std::string log = kOut + "/live_" + kTag + ".lcm";
  const std::string png = kOut + "/live.png";
  std::remove(png.c_str());
  ASSERT_EQ(std::system((std::string(MAKE_TEST_LOG_BIN) + " --out " + log + " 2>/dev/null").c_str()), 0);
  rig::transport::Roster roster;
  const rig::transport::MemberKey physics_key = MakeSession(kOut, &roster);
  rig::transport::Signer physics(roster, physics_key);
  HeartbeatCounter heartbeats;
  rig::transport::SafeSubscriberOptions options = rig::transport::DefaultSafeSubscriberOptions();
  options.verifier = std::make_shared<rig::transport::Verifier>(roster);
  rig::transport::SafeSubscriber subscriber(&lcm, options);
  subscriber.Subscribe<crane_msgs::lcmt_heartbeat>(
      "heartbeat", [&](const crane_msgs::lcmt_heartbeat& hb, const lcm::ReceiveBuffer&) { heartbeats.Handle(hb); });
  const std::string roster_file = kOut + "/roster.yaml", key_file = kOut + "/render.key";

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(RENDER_PROC_BIN, RENDER_PROC_BIN, "--headless", "--roster", roster_file.c_str(), "--key", key_file.c_str(),
          "--screenshot", png.c_str(), "--at", "2.0", "--timeout-s", "20", "--width", "320", "--height", "180",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Publish only once render-proc is up (its first heartbeat): start-up (EGL, LLVM) can take
  // seconds on a loaded machine, and a state it never saw would make 2.0 s "already passed".
  const auto ready_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (heartbeats.count == 0 && std::chrono::steady_clock::now() < ready_deadline) {
    subscriber.HandleFor(100);
  }
  ASSERT_GT(heartbeats.count, 0) << "render-proc sent no heartbeat within 15 s";
  // A malformed packet first: it must be counted and survived.
  const std::string junk(64, '\x5a');
  lcm.publish("world_state", junk.data(), static_cast<unsigned>(junk.size()));
  lcm::LogFile replay(log, "r");
  ASSERT_TRUE(replay.good());
  const auto start = std::chrono::steady_clock::now();
  int64_t first_timestamp = -1;
  int status = 0;
  bool exited = false;
  while (const lcm::LogEvent* event = replay.readNextEvent()) {
    if (first_timestamp < 0) first_timestamp = event->timestamp;
    std::this_thread::sleep_until(start + std::chrono::microseconds(event->timestamp - first_timestamp));
    const std::vector<uint8_t>* sealed = nullptr;
    ASSERT_TRUE(physics.SealBytes(event->channel, static_cast<const uint8_t*>(event->data), event->datalen, 0, &sealed));
    lcm.publish(event->channel, sealed->data(), static_cast<unsigned>(sealed->size()));
    subscriber.HandleFor(0);
    if (waitpid(child, &status, WNOHANG) == child) {
      exited = true;
      break;
    }
  }
  if (!exited) waitpid(child, &status, 0);
  subscriber.HandleFor(100);
  std::remove(log.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  FILE* f = std::fopen(png.c_str(), "rb");
  ASSERT_NE(f, nullptr) << "no screenshot written";
  std::fclose(f);
  EXPECT_GE(heartbeats.count, 3);  // 2 Hz for the > 2 s it ran
  EXPECT_GE(heartbeats.rejected, 1);
}

}  // namespace
