// The replay engine on logs written here with lcm::LogFile: world states every 100 ms of log
// time (sim time 1:1 unless a backtrack or a restart is written), a scene chunk every second, an
// alarm and a journal backtrack for the markers. The player runs on a fake wall clock, so every
// expectation is exact: which events a sink receives and when, against the log's timestamps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "replay/commands.h"
#include "replay/log_index.h"
#include "replay/playhead.h"
#include "replay/player.h"

namespace rig::replay {
namespace {

constexpr int64_t kT0 = 1700000000000000;  // the log's first timestamp, us
constexpr int64_t kStep = 100000;          // 100 ms between world states

template <typename T>
void Write(lcm::LogFile* log, const std::string& channel, int64_t ts, const T& m) {
  std::vector<uint8_t> bytes(static_cast<size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  lcm::LogEvent e;
  e.eventnum = 0;
  e.timestamp = ts;
  e.channel = channel;
  e.datalen = static_cast<int32_t>(bytes.size());
  e.data = bytes.data();
  ASSERT_EQ(log->writeEvent(&e), 0);
}

struct Received {
  std::string channel;
  int64_t ts;
};

class ReplayTest : public ::testing::Test {
 protected:
  // 0..n-1 world states; state i at kT0 + i * kStep, sim i * kStep; from `backtrack_at` on, epoch
  // 1 and sim going back by 2 s (a backtrack to a snapshot 2 s earlier).
  void WriteLog(int n, int backtrack_at = -1) {
    path_ = ::testing::TempDir() + "/replay_test_" + std::to_string(getpid()) + ".lcmlog";
    lcm::LogFile log(path_, "w");
    ASSERT_TRUE(log.good());
    for (int i = 0; i < n; ++i) {
      const int64_t ts = kT0 + i * kStep;
      if (i % 10 == 0) {
        crane_msgs::lcmt_alarm chunk{};  // any bytes do for a scene chunk: the player does not decode it
        chunk.text = "scene";
        Write(&log, "scene_description", ts, chunk);
      }
      crane_msgs::lcmt_world_state w{};
      const bool after = backtrack_at >= 0 && i >= backtrack_at;
      w.utime = i * kStep - (after ? 2000000 : 0);
      w.epoch = after ? 1 : 0;
      w.boot_id = 7;
      Write(&log, "world_state", ts, w);
      if (i == 15) {
        crane_msgs::lcmt_alarm a{};
        a.utime = w.utime;
        a.code = 4;
        a.text = "main/hook touches steel/12";
        Write(&log, "events", ts + 10, a);
      }
      if (i == backtrack_at) {
        crane_msgs::lcmt_input in{};
        in.kind = 7;
        in.applied = true;
        in.result = 3;
        in.utime = w.utime;
        Write(&log, "input_journal", ts + 20, in);
      }
      crane_msgs::lcmt_alarm hb{};
      Write(&log, "heartbeat", ts + 50000, hb);  // between the states
    }
  }
  void TearDown() override { std::remove(path_.c_str()); }

  Sink Recorder() {
    return [this](const lcm::LogEvent& e) { got_.push_back({e.channel, e.timestamp}); };
  }
  std::vector<int64_t> StateTimes() const {
    std::vector<int64_t> out;
    for (const Received& r : got_) {
      if (r.channel == "world_state") out.push_back(r.ts - kT0);
    }
    return out;
  }

  std::string path_;
  std::vector<Received> got_;
};

TEST_F(ReplayTest, IndexFindsStatesMarkersAndTheStateThatShowsASimTime) {
  WriteLog(40, 30);
  LogIndex index;
  std::string error;
  ASSERT_TRUE(BuildIndex(path_, &index, &error)) << error;
  EXPECT_EQ(index.states.size(), 40u);
  EXPECT_FALSE(index.damaged());
  ASSERT_EQ(index.markers.size(), 2u);
  EXPECT_EQ(index.markers[0].kind, "clash");
  EXPECT_TRUE(index.markers[0].critical);
  EXPECT_EQ(index.markers[1].kind, "backtrack");
  // Sim 1.25 s: the state at 1.2 s shows it; 1.2 s exactly: that one.
  EXPECT_EQ(index.StateForSim(1250000)->sim_us, 1200000);
  EXPECT_EQ(index.StateForSim(1200000)->sim_us, 1200000);
  // Sim 1.0 s is reached first before the backtrack (state 10), again after it (state 30): the first.
  EXPECT_EQ(index.StateForSim(1000000)->log_us, kT0 + 10 * kStep);
  // Sim 2.85 s is only reached before the backtrack (state 28 shows it, 2.8 s); 2.95 s by no state.
  ASSERT_NE(index.StateForSim(2850000), nullptr);
  EXPECT_EQ(index.StateForSim(2850000)->log_us, kT0 + 28 * kStep);
  EXPECT_EQ(index.StateForSim(2950000), nullptr);
  EXPECT_EQ(index.StateForSim(-5), &index.states[0]);
  EXPECT_EQ(index.StateForSim(100000000), nullptr);
}

TEST_F(ReplayTest, PlayheadArithmetic) {
  Playhead h;
  h.Reset(1000, 0);
  EXPECT_EQ(h.Position(500), 1000);  // paused
  h.Play(100);
  EXPECT_EQ(h.Position(600), 1500);
  ASSERT_TRUE(h.SetSpeed(2.0, 600));
  EXPECT_EQ(h.Position(700), 1700);
  h.Pause(800);
  EXPECT_EQ(h.Position(5000), 1900);
  EXPECT_FALSE(h.SetSpeed(0.05, 900));
  EXPECT_FALSE(h.SetSpeed(11.0, 900));
  EXPECT_DOUBLE_EQ(h.speed(), 2.0);
  EXPECT_FALSE(h.SetLoop(10, 10));
  ASSERT_TRUE(h.SetLoop(1000, 2000));
  EXPECT_FALSE(h.PastLoopEnd(5000));
  h.Play(5000);
  EXPECT_TRUE(h.PastLoopEnd(5050));
}

TEST_F(ReplayTest, PlaysAtTheAskedSpeedAgainstTheLogsTimestamps) {
  WriteLog(30);
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  const Sink sink = Recorder();
  p.SetSpeed(2.0, 0);
  p.Play(0);
  p.Update(500000, sink);  // 0.5 s of wall at 2x: log time up to 1.0 s
  EXPECT_EQ(StateTimes().back(), 10 * kStep);
  EXPECT_EQ(StateTimes().size(), 11u);
  for (const Received& r : got_) EXPECT_LE(r.ts - kT0, 1000000);
  p.SetSpeed(0.5, 500000);
  got_.clear();
  p.Update(900000, sink);  // 0.4 s more at 0.5x: log time up to 1.2 s
  EXPECT_EQ(StateTimes(), (std::vector<int64_t>{11 * kStep, 12 * kStep}));
}

TEST_F(ReplayTest, PauseHandsOutNothingAndLosesNothing) {
  WriteLog(30);
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  const Sink sink = Recorder();
  p.Play(0);
  p.Update(300000, sink);
  p.Pause(300000);
  const size_t before = got_.size();
  p.Update(5000000, sink);
  EXPECT_EQ(got_.size(), before);
  p.Play(5000000);
  p.Update(5400000, sink);  // 0.4 s more: log 0.7 s
  std::vector<int64_t> want;
  for (int i = 0; i <= 7; ++i) want.push_back(i * kStep);
  EXPECT_EQ(StateTimes(), want);
}

TEST_F(ReplayTest, SeekShowsTheStateAtOnceAfterTheSceneAndStepsGoOneByOne) {
  WriteLog(40);
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  const Sink sink = Recorder();
  ASSERT_TRUE(p.SeekSim(2.55, 0, sink, &error)) << error;  // paused
  // The scene chunks from the world state 1.5 s before on (the one at log 1.0 s is written before
  // that state: not included; the one at 2.0 s), then the state at 2.5 s; nothing else.
  ASSERT_EQ(got_.size(), 2u);
  EXPECT_EQ(got_[0].channel, "scene_description");
  EXPECT_EQ(got_[0].ts - kT0, 2000000);
  EXPECT_EQ(StateTimes(), (std::vector<int64_t>{25 * kStep}));
  got_.clear();
  ASSERT_TRUE(p.StepWorldState(0, sink));
  ASSERT_TRUE(p.StepWorldState(0, sink));
  EXPECT_EQ(StateTimes(), (std::vector<int64_t>{26 * kStep, 27 * kStep}));
  got_.clear();
  ASSERT_TRUE(p.StepMessage(0, sink));
  ASSERT_EQ(got_.size(), 1u);
  EXPECT_EQ(got_[0].channel, "heartbeat");
  EXPECT_NEAR(p.sim_s(0), 2.7, 1e-9);
  EXPECT_FALSE(p.SeekSim(99.0, 0, sink, &error));
  EXPECT_NE(error.find("never reached"), std::string::npos) << error;
}

TEST_F(ReplayTest, LoopsWholePassesAndFiltersChannels) {
  WriteLog(40);
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  const Sink sink = Recorder();
  p.set_channels({"world_state"});
  // 1.0 to 1.55 s: from the state at 1.0 s to the one that shows 1.55 s (1.5 s), both included.
  ASSERT_TRUE(p.SetLoopSim(1.0, 1.55, &error)) << error;
  p.SeekLog(p.playhead().loop_begin(), 0, sink);
  p.Play(0);
  for (int64_t wall = 10000; wall <= 1500000; wall += 10000) p.Update(wall, sink);  // 1.5 s: 2 passes and more
  for (const Received& r : got_) EXPECT_EQ(r.channel, "world_state");
  const std::vector<int64_t> t = StateTimes();
  const std::vector<int64_t> pass = {10 * kStep, 11 * kStep, 12 * kStep, 13 * kStep, 14 * kStep, 15 * kStep};
  ASSERT_GE(t.size(), 12u);
  EXPECT_EQ(std::vector<int64_t>(t.begin(), t.begin() + 6), pass);
  EXPECT_EQ(std::vector<int64_t>(t.begin() + 6, t.begin() + 12), pass);
  EXPECT_FALSE(p.SetLoopSim(1.5, 1.0, &error));
  // A seek out of the loop ends it; one inside keeps it.
  ASSERT_TRUE(p.SeekSim(1.2, 2000000, sink, &error));
  EXPECT_TRUE(p.playhead().looping());
  ASSERT_TRUE(p.SeekSim(3.0, 2000000, sink, &error));
  EXPECT_TRUE(p.left_loop());
  EXPECT_FALSE(p.playhead().looping());
}

TEST_F(ReplayTest, ASeekNearTheStartSendsTheSceneFromTheFirstEvent) {
  WriteLog(30);
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  const Sink sink = Recorder();
  ASSERT_TRUE(p.SeekSim(0.45, 0, sink, &error)) << error;
  ASSERT_FALSE(got_.empty());
  EXPECT_EQ(got_[0].channel, "scene_description");
  EXPECT_EQ(got_[0].ts, kT0);
  EXPECT_EQ(StateTimes(), (std::vector<int64_t>{4 * kStep}));
}

TEST_F(ReplayTest, AStepThatFindsNothingConsumesNothing) {
  WriteLog(30);
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  const Sink sink = Recorder();
  ASSERT_TRUE(p.SeekSim(2.0, 0, sink, &error)) << error;
  p.set_channels({"input_journal"});  // this log has none
  EXPECT_FALSE(p.StepMessage(0, sink));
  EXPECT_FALSE(p.StepWorldState(0, sink));  // world states are filtered out
  p.set_channels({});
  got_.clear();
  ASSERT_TRUE(p.StepWorldState(0, sink));
  EXPECT_EQ(StateTimes(), (std::vector<int64_t>{21 * kStep}));
}

TEST_F(ReplayTest, DamageInTheMiddleIsSteppedOverByTheIndexAndThePlayer) {
  WriteLog(30);
  std::fstream f(path_, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // Overwrite the magic word of the first event after the middle, and 40 bytes after it.
  const size_t magic = bytes.find(std::string("\xED\xA1\xDA\x01", 4), bytes.size() / 2);
  ASSERT_NE(magic, std::string::npos);
  f.seekp(static_cast<std::streamoff>(magic));
  f.write(std::string(44, '\0').data(), 44);
  f.close();
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  EXPECT_TRUE(p.index().damaged());
  ASSERT_EQ(p.index().damage.size(), 1u);
  // LCM 1.3.1's reader checks the magic word after an event's data and refuses that event when it
  // is not there: the span begins at or one event before the damaged bytes.
  EXPECT_LE(p.index().damage[0].begin, static_cast<int64_t>(magic));
  EXPECT_GT(p.index().damage[0].resume, static_cast<int64_t>(magic) + 44);
  EXPECT_GE(p.index().states.size(), 28u);  // at most the damaged event and the one before it are lost
  EXPECT_EQ(p.index().states.back().sim_us, 29 * kStep);
  const Sink sink = Recorder();
  p.Play(0);
  p.Update(10000000, sink);
  EXPECT_EQ(StateTimes().back(), 29 * kStep);  // played past the damage to the end
  EXPECT_TRUE(p.at_end());
}

TEST_F(ReplayTest, ACutLogIsIndexedAsFarAsItIsReadable) {
  WriteLog(30);
  std::ifstream in(path_, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::ofstream(path_, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2 + 13);
  LogIndex index;
  std::string error;
  ASSERT_TRUE(BuildIndex(path_, &index, &error)) << error;
  EXPECT_TRUE(index.damaged());
  EXPECT_GT(index.states.size(), 10u);
  EXPECT_LT(index.states.size(), 20u);
}

TEST_F(ReplayTest, CommandsRefuseNonsenseWithTheRule) {
  WriteLog(20);
  Player p;
  std::string error;
  ASSERT_TRUE(p.Open(path_, &error)) << error;
  const Sink sink = Recorder();
  EXPECT_FALSE(RunCommand("speed 20", &p, 0, sink).ok);
  EXPECT_FALSE(RunCommand("speed fast", &p, 0, sink).ok);
  EXPECT_FALSE(RunCommand("seek", &p, 0, sink).ok);
  EXPECT_FALSE(RunCommand("loop 3 1", &p, 0, sink).ok);
  EXPECT_FALSE(RunCommand("jump", &p, 0, sink).ok);
  EXPECT_TRUE(RunCommand("speed 0.5", &p, 0, sink).ok);
  EXPECT_DOUBLE_EQ(p.playhead().speed(), 0.5);
  EXPECT_TRUE(RunCommand("p", &p, 0, sink).ok);
  EXPECT_TRUE(p.playhead().playing());
  EXPECT_TRUE(RunCommand("quit", &p, 0, sink).quit);
}

}  // namespace
}  // namespace rig::replay
