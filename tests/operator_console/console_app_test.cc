// ConsoleApp end to end over LCM's in-process memq:// provider (no network): the test plays
// physics from the loop hook and records what the console publishes. Real time, a few seconds
// per test; every loop is bounded by --duration-s.
#include "console/console_app.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "../physics_proc/summary_digits.h"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "test_world.h"
#include "transport/channels.h"
#include "transport/safe_decode.h"

namespace rig::console {
namespace {

constexpr int64_t kS = 1000000;

struct Recorded {
  int64_t at_us;  // since the first loop
  crane_msgs::lcmt_operator_command command;
};

// Fake physics and a recorder on the app's own LCM instance.
class ConsoleAppTest : public ::testing::Test {
 protected:
  ConsoleAppTest() : lcm_("memq://") {
    lcm_.subscribeFunction(transport::kOperatorCommandChannel, &ConsoleAppTest::OnCommand, this);
    lcm_.subscribeFunction(transport::kHeartbeatChannel, &ConsoleAppTest::OnHeartbeat, this);
  }

  static void OnCommand(const lcm::ReceiveBuffer* buffer, const std::string&, ConsoleAppTest* self) {
    crane_msgs::lcmt_operator_command m;
    std::string detail;
    // The console's own messages must pass the same checks physics applies.
    ASSERT_EQ(transport::SafeDecode(buffer->data, buffer->data_size, &m, &detail), transport::DecodeError::kOk)
        << detail;
    self->commands_.push_back({self->now_ - self->start_, m});
  }
  static void OnHeartbeat(const lcm::ReceiveBuffer* buffer, const std::string&, ConsoleAppTest* self) {
    crane_msgs::lcmt_heartbeat m;
    if (transport::SafeDecode(buffer->data, buffer->data_size, &m, nullptr) == transport::DecodeError::kOk &&
        m.process == "operator-console") {
      self->heartbeats_.push_back(m);
    }
  }

  // Publishes a world state every 1/60 s of loop time while `physics_until_s` is not passed;
  // sim time = loop time.
  void Attach(ConsoleApp* app, double physics_until_s) {
    app->on_loop = [this, physics_until_s](int64_t now_us) {
      if (start_ == 0) start_ = now_us;
      now_ = now_us;
      const double t = static_cast<double>(now_us - start_) * 1e-6;
      if (next_world_us_ == 0) next_world_us_ = now_us;
      // Every state that is due (the hook runs once per loop wake-up, not at 60 Hz).
      while (t < physics_until_s && now_us >= next_world_us_) {
        world_.utime = static_cast<int64_t>(t * 1e6);
        if (on_world) on_world(t, &world_);
        lcm_.publish(transport::kWorldStateChannel, &world_);
        next_world_us_ += kS / 60;
      }
    };
  }

  ConsoleOptions Options(int crane, double duration_s) {
    ConsoleOptions o;
    o.crane_index = crane;
    o.crane_name = crane == 0 ? "main" : "tail";
    o.station_id = crane == 0 ? "station-a" : "station-b";
    o.headless = true;
    o.duration_s = duration_s;
    return o;
  }

  // The main crane's console for 1 s with the hoist stick from `hoist` (of the poll count) and
  // the dead-man held; its summary, and how often it polled in *polls.
  nlohmann::json RunSticks(std::function<double(int)> hoist, int* polls);

  lcm::LCM lcm_;
  crane_msgs::lcmt_world_state world_ = testing::WorldState(0.0);
  std::function<void(double t, crane_msgs::lcmt_world_state*)> on_world;
  std::vector<Recorded> commands_;
  std::vector<crane_msgs::lcmt_heartbeat> heartbeats_;
  int64_t start_ = 0, now_ = 0, next_world_us_ = 0;
};

// Holds hoist up at 0.7 with the dead-man; counts frames.
class HoldingFrontEnd : public FrontEnd {
 public:
  bool Poll(RawControls* input) override {
    input->sticks.hoist_up = 0.7;
    input->dead_man = true;
    return true;
  }
  void Draw(const FrameView& view) override {
    ++frames;
    last_banners = view.banners;
  }
  int frames = 0;
  std::vector<Banner> last_banners;
};

TEST_F(ConsoleAppTest, FiftyHertzCommandsAndNeutralSticksOnceThePhysicsLinkIsLost) {
  HoldingFrontEnd front_end;
  ConsoleApp app(Options(1, 2.5), &lcm_, &front_end, nullptr, nullptr);
  Attach(&app, 1.0);  // physics goes quiet after 1 s: the link is lost at about 2 s
  const RunResult result = app.Run(nullptr);
  while (lcm_.handleTimeout(0) > 0) {  // the shutdown message, published after the loop
  }
  EXPECT_EQ(result.exit_code, kExitOk);
  EXPECT_EQ(result.reason, "duration elapsed");

  ASSERT_GT(commands_.size(), 110u);  // 50 Hz for 2.5 s = 125, plus the final neutral one
  ASSERT_LT(commands_.size(), 135u);
  int64_t previous = -1;
  int moving_before_loss = 0, neutral_after_loss = 0, after_loss = 0;
  for (const Recorded& r : commands_) {
    EXPECT_GT(r.command.sequence, previous);
    previous = r.command.sequence;
    EXPECT_EQ(r.command.station_id, "station-b");
    EXPECT_EQ(r.command.crane_index, 1);
    EXPECT_EQ(r.command.claim, &r == &commands_.back() ? 0 : 1) << "claimed throughout, released at the end";
    if (r.at_us > 100000 && r.at_us < 900000 && r.command.hoist_up == 0.7f) ++moving_before_loss;
    if (r.at_us > 2100000) {
      ++after_loss;
      if (r.command.hoist_up == 0.0f) ++neutral_after_loss;
    }
  }
  EXPECT_GT(moving_before_loss, 35);
  EXPECT_GT(after_loss, 10);
  EXPECT_EQ(neutral_after_loss, after_loss);
  EXPECT_EQ(commands_.back().command.dead_man, 0);  // the shutdown message
  EXPECT_EQ(commands_.back().command.release_claim, 1);

  EXPECT_GE(heartbeats_.size(), 5u);
  ASSERT_FALSE(heartbeats_.empty());
  EXPECT_EQ(heartbeats_.back().station_id, "station-b");
  EXPECT_EQ(heartbeats_.back().crane_index, 1);
  EXPECT_NEAR(heartbeats_.back().rate_hz, 50.0, 5.0);

  EXPECT_GT(front_end.frames, 30);  // 15 Hz for 2.5 s
  ASSERT_FALSE(front_end.last_banners.empty());
  EXPECT_EQ(front_end.last_banners.front().text.rfind("PHYSICS LINK LOST", 0), 0u);

  const nlohmann::json& s = result.summary;
  EXPECT_EQ(s["physics_link_losses"], 1);
  EXPECT_EQ(s["physics_link_at_exit"], "lost");
  EXPECT_NEAR(s["world_states_received"].get<double>(), 60.0, 3.0);
  EXPECT_EQ(s["commands_sent"].get<size_t>(), commands_.size());
  EXPECT_EQ(s["final_crane_state"]["name"], "tail");
  EXPECT_EQ(s["rejected_packets"], 0);
}

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Holds the hoist like HoldingFrontEnd, then freezes the loop for 0.6 s once.
class FreezingFrontEnd : public HoldingFrontEnd {
 public:
  bool Poll(RawControls* input) override {
    if (++polls == 60) {
      freeze_start_us = WallUs();
      std::this_thread::sleep_for(std::chrono::milliseconds(1000));
      freeze_end_us = WallUs();
    }
    return HoldingFrontEnd::Poll(input);
  }
  int polls = 0;
  int64_t freeze_start_us = 0, freeze_end_us = 0;
};

TEST_F(ConsoleAppTest, AFrozenLoopMakesTheCommandThreadSendNeutral) {
  FreezingFrontEnd front_end;
  ConsoleApp app(Options(0, 2.5), &lcm_, &front_end, nullptr, nullptr);
  Attach(&app, 2.5);
  const RunResult result = app.Run(nullptr);
  ASSERT_GT(front_end.freeze_end_us, 0);
  EXPECT_EQ(result.summary["window_loop_stalls"], 1);  // counted (and printed) once
  int held_early = 0, neutral_late = 0, late = 0;
  for (const Recorded& r : commands_) {
    const int64_t t = r.command.utime - front_end.freeze_start_us;
    if (t > 20000 && t < 400000 && r.command.hoist_up == 0.7f && r.command.dead_man) ++held_early;
    if (t > 550000 && r.command.utime < front_end.freeze_end_us - 10000) {
      ++late;
      if (r.command.hoist_up == 0.0f && !r.command.dead_man) ++neutral_late;
    }
  }
  EXPECT_GT(held_early, 5);  // the thread kept its 50 Hz through the freeze...
  EXPECT_GT(late, 10);
  EXPECT_EQ(neutral_late, late);  // ...and went neutral once the input was 0.5 s old
}

// Toggles the dead-man every 2nd poll: each change goes out at once, between the 50 Hz ticks.
class TogglingFrontEnd : public FrontEnd {
 public:
  bool Poll(RawControls* input) override {
    if (++polls % 2 == 0 && toggles < 10) {
      dead_man = !dead_man;
      ++toggles;
    }
    input->dead_man = dead_man;
    return true;
  }
  bool dead_man = false;
  void Draw(const FrameView&) override {}
  int polls = 0, toggles = 0;
};

TEST_F(ConsoleAppTest, ButtonChangesAreSentAtOnce) {
  TogglingFrontEnd front_end;
  ConsoleApp app(Options(0, 1.0), &lcm_, &front_end, nullptr, nullptr);
  Attach(&app, 1.0);
  const RunResult result = app.Run(nullptr);
  ASSERT_EQ(front_end.toggles, 10);
  // 50 ticks in 1 s, plus one message per change (fewer only if a change fell on a tick).
  EXPECT_GE(result.summary["commands_sent"].get<int>(), 50 + 7);
}

// Sets the hoist stick from a function of the poll count, the dead-man held.
class StickFrontEnd : public FrontEnd {
 public:
  explicit StickFrontEnd(std::function<double(int)> hoist) : hoist_(std::move(hoist)) {}
  bool Poll(RawControls* input) override {
    input->sticks.hoist_up = hoist_(polls++);
    input->dead_man = true;
    return true;
  }
  void Draw(const FrameView&) override {}
  int polls = 0;

 private:
  std::function<double(int)> hoist_;
};

nlohmann::json ConsoleAppTest::RunSticks(std::function<double(int)> hoist, int* polls) {
  StickFrontEnd front_end(std::move(hoist));
  ConsoleApp app(Options(0, 1.0), &lcm_, &front_end, nullptr, nullptr);
  Attach(&app, 1.0);
  const RunResult result = app.Run(nullptr);
  *polls = front_end.polls;
  return result.summary;
}

// The messages a run of wall_s seconds sends without any early one: the 50 Hz ticks (the first
// at the start) and the closing message.
int TicksAndClosing(const nlohmann::json& summary) {
  return static_cast<int>(std::floor(summary["wall_time_s"].get<double>() * 50.0)) + 1 + 1;
}

TEST_F(ConsoleAppTest, StickEdgesAreSentAtOnceButAtMostOncePer8Ms) {
  // A key held and let go on every poll: each edge wants a message of its own.
  int polls = 0;
  const nlohmann::json s = RunSticks([](int poll) { return poll % 2 == 0 ? 1.0 : 0.0; }, &polls);
  // The window's input is looked at every 4 ms at least: some 250 polls in the second.
  ASSERT_GE(polls, 200);
  const int early = s["commands_sent"].get<int>() - TicksAndClosing(s);
  const double wall_s = s["wall_time_s"].get<double>();
  EXPECT_GE(early, 60);                                                 // many early messages ...
  EXPECT_LE(early, static_cast<int>(std::ceil(wall_s / 0.008)) + 1);  // ... but at most one per 8 ms
}

TEST_F(ConsoleAppTest, AnAnalogSticksJitterSendsNothingEarly) {
  // Deflected at once (one early message), then jitter of +-0.05: far below the 0.2 step.
  int polls = 0;
  const nlohmann::json s = RunSticks([](int poll) { return 0.5 + (poll % 2 == 0 ? 0.05 : -0.05); }, &polls);
  ASSERT_GE(polls, 200);
  EXPECT_LE(s["commands_sent"].get<int>() - TicksAndClosing(s), 1);
}

TEST_F(ConsoleAppTest, AStickRestingOnTheNeutralLineSendsNothingEarly) {
  // 0.04 / 0.06 on every poll: across the 0.05 neutral line each time, by 0.02 (under the 0.03
  // hysteresis). Without the hysteresis this would be an early message every 8 ms.
  int polls = 0;
  const nlohmann::json s = RunSticks([](int poll) { return poll % 2 == 0 ? 0.04 : 0.06; }, &polls);
  ASSERT_GE(polls, 200);
  EXPECT_LE(s["commands_sent"].get<int>() - TicksAndClosing(s), 1);
}

TEST_F(ConsoleAppTest, HostilePacketsAreCountedAndDoNotStopTheConsole) {
  ConsoleApp app(Options(0, 1.0), &lcm_, nullptr, nullptr, nullptr);
  Attach(&app, 1.0);
  const auto previous = app.on_loop;
  int sent = 0;
  app.on_loop = [&](int64_t now_us) {
    previous(now_us);
    if (sent < 20) {
      std::vector<uint8_t> garbage(300, 0xff);  // a negative count right after the fingerprint
      const int64_t hash = crane_msgs::lcmt_world_state::getHash();
      for (int i = 0; i < 8; ++i) garbage[i] = static_cast<uint8_t>(hash >> (56 - 8 * i));
      lcm_.publish(transport::kWorldStateChannel, garbage.data(), static_cast<unsigned>(garbage.size()));
      ++sent;
    }
  };
  const RunResult result = app.Run(nullptr);
  EXPECT_EQ(result.exit_code, kExitOk);
  EXPECT_EQ(result.summary["rejected_packets"], 20);
  EXPECT_EQ(result.summary["channels"]["world_state"]["rejected"], 20);
  EXPECT_GT(result.summary["world_states_received"].get<int>(), 40);
  EXPECT_EQ(result.summary["physics_link_losses"], 0);
}

TEST_F(ConsoleAppTest, HeadlessConsoleEndsWithTheSession) {
  ConsoleApp app(Options(0, 5.0), &lcm_, nullptr, nullptr, nullptr);
  on_world = [](double t, crane_msgs::lcmt_world_state* w) { w->run_state = t > 0.3 ? 2 : 0; };
  Attach(&app, 5.0);
  const auto start = std::chrono::steady_clock::now();
  const RunResult result = app.Run(nullptr);
  EXPECT_EQ(result.exit_code, kExitOk);
  EXPECT_EQ(result.reason, "session finished");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

// A plan for both cranes: the main console publishes only the main crane's part.
physics::Plan ScriptedPlan() {
  physics::Plan plan;
  plan.name = "short";
  plan.source_file = "short-plan";
  physics::PlanStep drive;
  drive.line = 1;
  drive.at_s = 0.2;
  drive.crane = "main";
  drive.action = physics::PlanAction::kDrive;
  drive.sticks.hoist_up = 0.5;
  physics::PlanStep drive_tail = drive;
  drive_tail.line = 2;
  drive_tail.crane = "tail";
  drive_tail.sticks.hoist_up = -0.9;
  physics::PlanStep tie;
  tie.line = 3;
  tie.at_s = 0.5;
  tie.crane = "main";
  tie.action = physics::PlanAction::kTie;
  physics::PlanStep end;
  end.line = 4;
  end.at_s = 1.0;
  end.action = physics::PlanAction::kEnd;
  plan.steps = {drive, drive_tail, tie, end};
  return plan;
}

TEST_F(ConsoleAppTest, ScriptRunsItsOwnCraneAndExitsAfterOneNeutralSecond) {
  const physics::Scenario scenario = testing::TwoCraneScenario();
  const physics::Plan plan = ScriptedPlan();
  ConsoleApp app(Options(0, 10.0), &lcm_, nullptr, &scenario, &plan);
  Attach(&app, 10.0);
  const RunResult result = app.Run(nullptr);
  EXPECT_EQ(result.exit_code, kExitOk) << result.reason;
  EXPECT_EQ(result.reason, "plan finished");
  int driving = 0, tie = 0, neutral_after_end = 0, after_end = 0;
  for (const Recorded& r : commands_) {
    EXPECT_EQ(r.command.crane_index, 0);
    EXPECT_NE(r.command.hoist_up, -0.9f);  // never the tail's stick
    if (r.command.hoist_up == 0.5f) ++driving;
    if (r.command.rigging_tie) ++tie;
    if (r.at_us > 1100000 && r.at_us < 1900000) {
      ++after_end;
      if (r.command.hoist_up == 0.0f && r.command.dead_man) ++neutral_after_end;
    }
  }
  EXPECT_NEAR(driving, 40, 6);  // 0.2 s .. 1.0 s at 50 Hz
  EXPECT_NEAR(tie, 25, 3);      // the 0.5 s pulse
  EXPECT_GT(after_end, 30);
  EXPECT_EQ(neutral_after_end, after_end);
  const double wall = result.summary["wall_time_s"].get<double>();
  EXPECT_GT(wall, 1.9);
  EXPECT_LT(wall, 2.5);
  EXPECT_EQ(result.summary["plan"]["finished"], true);
  EXPECT_EQ(result.summary["plan"]["log"].size(), 4u);
}

TEST_F(ConsoleAppTest, ScriptFailureExitsFourWithTheReason) {
  const physics::Scenario scenario = testing::TwoCraneScenario();
  physics::Plan plan;
  plan.name = "never";
  physics::PlanStep wait;
  wait.line = 7;
  wait.condition = physics::PlanCondition::kTiltAbove;
  wait.condition_value = 80.0;  // the world state's load stays at 40 deg
  wait.timeout_s = 0.3;
  plan.steps = {wait};
  ConsoleApp app(Options(1, 10.0), &lcm_, nullptr, &scenario, &plan);
  Attach(&app, 10.0);
  const RunResult result = app.Run(nullptr);
  EXPECT_EQ(result.exit_code, kExitPlanFailed);
  EXPECT_EQ(result.reason.rfind("plan failed: line 7: condition not met within", 0), 0u) << result.reason;
  EXPECT_EQ(result.summary["plan"]["failed"], true);
}

// The summary file is for people: each number to its unit's precision (summary_precision.h), the
// summary in memory exact.
TEST_F(ConsoleAppTest, TheWrittenSummaryShowsEachNumberToItsUnitsPrecision) {
  ConsoleApp app(Options(0, 0.6), &lcm_, nullptr, nullptr, nullptr);
  Attach(&app, 1.0);
  const RunResult result = app.Run(nullptr);
  const nlohmann::json& exact = result.summary;
  ASSERT_TRUE(exact["final_crane_state"].is_object()) << "a world state arrived";
  EXPECT_DOUBLE_EQ(exact["final_crane_state"]["boom_angle_deg"].get<double>(), 180.0 / M_PI);  // 1 rad

  const std::string path = ::testing::TempDir() + "console_summary_precision.json";
  std::string error;
  ASSERT_TRUE(WriteSummary(path, exact, &error)) << error;
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const summary_digits::Report report = summary_digits::Check(text);
  EXPECT_GE(report.floats, 10);
  EXPECT_TRUE(report.too_many.empty()) << report.too_many.front();
  EXPECT_TRUE(report.by_default.empty()) << report.by_default.front();
  EXPECT_TRUE(report.long_literals.empty()) << report.long_literals.front();
  const nlohmann::json written = nlohmann::json::parse(text);
  EXPECT_EQ(written["final_crane_state"]["boom_angle_deg"].get<double>(), 57.3);  // 57.2957... to 0.01
  EXPECT_EQ(written["final_crane_state"]["slew_deg"].get<double>(), 14.32);      // 0.25 rad = 14.3239...
  EXPECT_EQ(written["final_crane_state"]["hook_load_t"].get<double>(), 100.0);
  EXPECT_EQ(written["commands_sent"], exact["commands_sent"]);
  std::remove(path.c_str());
}

TEST(ConsoleOptionsTest, DumpFiguresTakesAFileAndNeedsAWindow) {
  ConsoleOptions o;
  std::string error;
  const char* windowed[] = {"operator-console", "--roster", "r.yaml", "--key", "k.key", "--screenshot", "shot.png",
                            "--dump-figures", "figures.txt"};
  ASSERT_TRUE(ParseOptions(9, windowed, &o, &error)) << error;
  EXPECT_EQ(o.figures_file, "figures.txt");
  EXPECT_EQ(o.screenshot_file, "shot.png");
  const char* headless[] = {"operator-console", "--roster", "r.yaml", "--key", "k.key", "--headless", "--dump-figures",
                            "figures.txt"};
  EXPECT_FALSE(ParseOptions(8, headless, &o, &error));
  EXPECT_EQ(error, "--dump-figures needs a window (drop --headless): it writes what a frame drew");
  const char* missing[] = {"operator-console", "--roster", "r.yaml", "--key", "k.key", "--dump-figures"};
  EXPECT_FALSE(ParseOptions(6, missing, &o, &error));
  EXPECT_EQ(error, "--dump-figures needs a value");
}

TEST(ConsoleOptionsTest, ReplayNeedsNoKeyAndRefusesOne) {
  ConsoleOptions o;
  std::string error;
  const char* replay[] = {"operator-console", "--replay", "--crane", "tail", "--headless"};
  ASSERT_TRUE(ParseOptions(5, replay, &o, &error)) << error;
  EXPECT_TRUE(o.replay);
  EXPECT_EQ(o.crane_index, 1);
  const char* with_roster[] = {"operator-console", "--replay",  "--roster",
                               "r.yaml",           "--lcm-url", "udpm://239.1.2.3:7668?ttl=0"};
  ASSERT_TRUE(ParseOptions(6, with_roster, &o, &error)) << error;
  EXPECT_EQ(o.roster_file, "r.yaml");
  const char* keyed[] = {"operator-console", "--replay", "--roster", "r.yaml", "--key", "k.key"};
  EXPECT_FALSE(ParseOptions(6, keyed, &o, &error));
  EXPECT_EQ(error,
            "--replay takes no --key: a replay console sends nothing (--roster alone checks the recorded signatures)");
  const char* scripted[] = {"operator-console", "--replay", "--scenario", "s.yaml", "--script", "p.yaml"};
  EXPECT_FALSE(ParseOptions(6, scripted, &o, &error));
  EXPECT_EQ(error, "--replay takes no --script: a recorded session cannot be driven (drop --script)");
}

// Replay mode: nothing at all is published (no command, no heartbeat, no closing command), and
// the sim time going back (the player's seek) is followed, not refused.
TEST_F(ConsoleAppTest, AReplayConsolePublishesNothingAndFollowsASeek) {
  ConsoleOptions o = Options(0, 1.0);
  o.replay = true;
  o.station_id.clear();
  ConsoleApp app(o, &lcm_, nullptr, nullptr, nullptr);
  int any_heartbeat = 0;
  lcm::Subscription* all = lcm_.subscribeFunction(
      transport::kHeartbeatChannel, +[](const lcm::ReceiveBuffer*, const std::string&, int* n) { ++*n; },
      &any_heartbeat);
  // From loop time 0.5 s on, the replayed sim time is 0.45 s behind: a seek back once.
  on_world = [](double t, crane_msgs::lcmt_world_state* w) {
    if (t >= 0.5) w->utime = static_cast<int64_t>((t - 0.45) * 1e6);
  };
  Attach(&app, 10.0);
  const RunResult result = app.Run(nullptr);
  lcm_.unsubscribe(all);
  EXPECT_EQ(result.reason, "duration elapsed");
  EXPECT_TRUE(commands_.empty()) << commands_.size() << " operator commands published";
  EXPECT_EQ(any_heartbeat, 0);
  const nlohmann::json& j = result.summary;
  EXPECT_EQ(j["replay"], true);
  EXPECT_EQ(j["commands_sent"], 0);
  EXPECT_EQ(j["heartbeats_sent"], 0);
  EXPECT_EQ(j["signed"], false);
  EXPECT_EQ(j["rejected_packets"], 0);
  EXPECT_EQ(j["refused_time_jumps"], 0);
  EXPECT_EQ(j["replay_seen"]["seeks"], 1);
  EXPECT_GT(j["world_states_received"].get<int>(), 40);
  EXPECT_NEAR(j["last_sim_time_s"].get<double>(), 0.55, 0.06);
  EXPECT_NEAR(j["replay_seen"]["highest_sim_time_s"].get<double>(), 0.55, 0.06);
  ASSERT_FALSE(app.model().events().empty());
  EXPECT_TRUE(app.model().events().back().replay_seek);  // the only event: where the replay moved
  EXPECT_EQ(app.model().events().back().alarm.text.rfind("replay moved to sim 0.", 0), 0u)
      << app.model().events().back().alarm.text;
}

TEST_F(ConsoleAppTest, ScriptCutShortByTheDurationIsUnfinished) {
  const physics::Scenario scenario = testing::TwoCraneScenario();
  const physics::Plan plan = ScriptedPlan();
  ConsoleApp app(Options(0, 0.4), &lcm_, nullptr, &scenario, &plan);
  Attach(&app, 10.0);
  const RunResult result = app.Run(nullptr);
  EXPECT_EQ(result.exit_code, kExitPlanUnfinished);
  EXPECT_EQ(result.reason, "duration elapsed");
}

}  // namespace
}  // namespace rig::console
