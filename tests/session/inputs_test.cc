// The session's one input path: the queue's order and bounds, the snapshot ring's numbering,
// and the backtrack contract on the shipped lift with real ODE: restore a snapshot, re-apply
// the same stamped inputs, reach the same state hash; change one input and the hash differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "config/rig_config.h"
#include "physics/simulation.h"
#include "session/input_applier.h"
#include "session/inputs.h"
#include "session/snapshots.h"

namespace rig::session {
namespace {

Input DriveAt(int64_t step, int crane, double hoist, double slew, double luff = 0.0) {
  Input in;
  in.step = step;
  in.kind = InputKind::kDrive;
  in.crane = crane;
  in.held = false;
  in.sticks.hoist_up = hoist;
  in.sticks.slew_left = slew;
  in.sticks.boom_up = luff;
  return in;
}

TEST(InputQueueTest, LaterStampedInputWaitsWithoutHoldingBackThoseBehindIt) {
  InputQueue q(8);
  ASSERT_TRUE(q.Push(DriveAt(30, 0, 1, 0)));  // 300 ms of latency at 10 ms steps
  ASSERT_TRUE(q.Push(DriveAt(0, 1, 0.5, 0)));
  ASSERT_TRUE(q.Push(DriveAt(0, 1, 0.25, 0)));
  Input out;
  ASSERT_TRUE(q.PopDue(0, &out));
  EXPECT_EQ(out.crane, 1);
  EXPECT_DOUBLE_EQ(out.sticks.hoist_up, 0.5);  // push order kept among those due
  ASSERT_TRUE(q.PopDue(0, &out));
  EXPECT_DOUBLE_EQ(out.sticks.hoist_up, 0.25);
  EXPECT_FALSE(q.PopDue(29, &out));
  ASSERT_TRUE(q.PopDue(30, &out));
  EXPECT_EQ(out.crane, 0);
  EXPECT_EQ(q.size(), 0u);
}

TEST(InputQueueTest, FullQueueRefusesAndCountsAndReusesFreedSlots) {
  InputQueue q(3);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(q.Push(DriveAt(i, 0, 0, 0)));
  EXPECT_FALSE(q.Push(DriveAt(9, 0, 0, 0)));
  EXPECT_EQ(q.dropped(), 1);
  Input out;
  ASSERT_TRUE(q.PopDue(0, &out));
  EXPECT_TRUE(q.Push(DriveAt(5, 0, 0, 0)));  // the slot freed at the front is used again
  for (int64_t expected : {1, 2, 5}) {
    ASSERT_TRUE(q.PopDue(100, &out));
    EXPECT_EQ(out.step, expected);
  }
  q.Push(DriveAt(0, 0, 0, 0));
  q.Clear();
  EXPECT_FALSE(q.PopDue(100, &out));
}

TEST(InputTest, OriginIsTruncatedToTheRosterIdLength) {
  Input in;
  in.set_origin(std::string(40, 'x'));
  EXPECT_EQ(in.origin_id().size(), kOriginChars);
  in.set_origin("station-a");
  EXPECT_EQ(in.origin_id(), "station-a");
}

physics::Scenario Shipped() { return config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml"); }

TEST(SnapshotRingTest, BoundedNumberedNeverReusedAndAutomaticEveryPeriod) {
  const physics::Scenario scenario = Shipped();
  physics::Simulation sim(scenario);
  SnapshotRing ring({/*manual_slots=*/2, /*automatic_slots=*/2, /*auto_every_s=*/0.1});
  EXPECT_EQ(ring.Take(sim, false, "a"), 1);
  EXPECT_EQ(ring.Take(sim, false, "b"), 2);
  EXPECT_EQ(ring.Take(sim, false, "c"), 3);  // the oldest manual one goes
  EXPECT_EQ(ring.Find(1), nullptr);
  ASSERT_NE(ring.Find(3), nullptr);
  EXPECT_EQ(ring.Find(3)->label, "c");
  EXPECT_EQ(ring.Take(sim, false, "old", 2), 0);  // a number already used is refused
  EXPECT_EQ(ring.Find(-1)->number, 3);
  EXPECT_FALSE(ring.AutomaticDue(sim.time_s()));
  int taken = 0;
  while (sim.time_s() < 1.0 - 1e-9) {
    ASSERT_TRUE(sim.Step());
    if (ring.AutomaticDue(sim.time_s())) taken += ring.Take(sim, true, "auto") > 0;
  }
  EXPECT_EQ(taken, 10);  // 0.1 s apart over 1 s
  EXPECT_EQ(ring.List().size(), 4u);  // 2 manual + 2 automatic kept
  EXPECT_NEAR(ring.Find(-1)->time_s, 1.0, 1e-9);
  // After a backtrack to 3 the later ones belong to the abandoned timeline: "the latest" is 3,
  // and the next number is still new.
  ring.DropAfter(3);
  EXPECT_EQ(ring.Find(-1)->number, 3);
  EXPECT_EQ(ring.List().size(), 2u);
  EXPECT_EQ(ring.Take(sim, false, "d"), 14);
  EXPECT_THROW(SnapshotRing({0, 2, 10}), std::invalid_argument);
  EXPECT_THROW(SnapshotRing({2, 2, -1}), std::invalid_argument);
  EXPECT_THROW(SnapshotRing({2, 2, 0.001}), std::invalid_argument);  // a snapshot every step
  EXPECT_EQ(ring.Take(sim, false, "e", kMaxSnapshotNumber + 1), 0);
}

// The inputs of a short scripted stretch of the shipped lift (2 s at the scenario's step):
// both cranes move, a wind fault comes and goes, the tail crane's rigging is asked to go while
// it is loaded (refused).
std::vector<Input> Script(int64_t main_stops_at) {
  std::vector<Input> in = {DriveAt(0, 0, 0.6, 0.0), DriveAt(0, 1, 0.4, 0.0), DriveAt(150, 0, 0.6, 0.2), DriveAt(600, 0, 0.6, 0.5),
                           DriveAt(400, 1, 0.0, -0.2, 0.3), DriveAt(main_stops_at, 0, 0.0, 0.0), DriveAt(1200, 1, 0.0, 0.0)};
  Input wind;
  wind.step = 300;
  wind.kind = InputKind::kFaultOn;
  wind.fault.kind = physics::FaultKind::kWind;
  wind.fault.start_s = 0.0;  // set below: absolute time of the step
  wind.fault.values = {12.0, 1.0, 6.0, 0.8};
  wind.fault.period_s = 2.0;
  in.insert(in.begin() + 3, wind);
  Input off;
  off.step = 1100;
  off.kind = InputKind::kFaultOff;
  off.argument = static_cast<int>(physics::FaultKind::kWind);
  in.insert(in.begin() + 5, off);
  Input release;
  release.step = 1300;
  release.kind = InputKind::kRelease;
  release.crane = 1;
  in.push_back(release);
  std::stable_sort(in.begin(), in.end(), [](const Input& a, const Input& b) { return a.step < b.step; });
  return in;
}

struct ScriptRun {
  std::vector<std::string> log;  // what was applied, in order, with the outcome
  uint64_t hash = 0;
};

// Steps `sim` to `end_step`, pushing each scripted input when its step comes and applying
// what is due before every step.
void StepWith(physics::Simulation* sim, InputQueue* q, InputApplier* applier, const std::vector<Input>& script,
              int64_t end_step, ScriptRun* run) {
  size_t next = 0;
  while (next < script.size() && script[next].step < sim->step_count()) ++next;  // inputs of the past
  while (sim->step_count() < end_step) {
    for (; next < script.size() && script[next].step == sim->step_count(); ++next) {
      Input in = script[next];
      if (in.kind == InputKind::kFaultOn) in.fault.start_s = sim->time_s();
      ASSERT_TRUE(q->Push(in));
    }
    applier->ApplyDue([&](const Input& in, const Outcome& o) {
      run->log.push_back(std::to_string(in.step) + " " + InputKindName(in.kind) + (o.applied ? " ok" : " refused"));
    });
    ASSERT_TRUE(sim->Step()) << sim->stop_reason();
  }
  run->hash = sim->StateHash();
}

TEST(BacktrackTest, SameInputsFromASnapshotGiveTheSameStateHashAndAChangedOneDoesNot) {
  const physics::Scenario scenario = Shipped();
  ASSERT_NEAR(scenario.sim.dt_s, 0.001, 1e-12) << "the script's steps assume 1 ms";
  physics::Simulation sim(scenario);
  InputQueue q;
  InputApplier applier(&sim, &q, {4, 0, 0.0});
  const std::vector<Input> script = Script(900);
  ScriptRun first;
  StepWith(&sim, &q, &applier, script, 250, &first);  // before the wind and the later drives
  Input mark;
  mark.step = sim.step_count();
  mark.kind = InputKind::kSnapshot;
  ASSERT_TRUE(q.Push(mark));
  int number = 0;
  applier.ApplyDue([&](const Input&, const Outcome& o) { number = o.value; });
  ASSERT_EQ(number, 1);
  const uint64_t at_mark = sim.StateHash();
  StepWith(&sim, &q, &applier, script, 2000, &first);
  EXPECT_NE(first.hash, at_mark);
  EXPECT_EQ(first.log.back().rfind("1300 release", 0), 0u);

  Input back;
  back.step = sim.step_count();
  back.kind = InputKind::kBacktrack;
  back.argument = 1;
  ASSERT_TRUE(q.Push(back));
  Outcome outcome;
  applier.ApplyDue([&](const Input&, const Outcome& o) { outcome = o; });
  ASSERT_TRUE(outcome.applied) << outcome.reason;
  EXPECT_EQ(sim.step_count(), 250);
  EXPECT_EQ(sim.StateHash(), at_mark);  // bit-exact restore: faults, LMI, stats, ropes included
  EXPECT_TRUE(sim.faults().empty());    // the wind was added after the mark
  ScriptRun second;
  StepWith(&sim, &q, &applier, script, 2000, &second);
  EXPECT_EQ(physics::Simulation::HashHex(second.hash), physics::Simulation::HashHex(first.hash));
  EXPECT_EQ(std::vector<std::string>(first.log.end() - static_cast<long>(second.log.size()), first.log.end()),
            second.log);

  // The check can fail: the same backtrack with the main crane's sticks let go 1 ms earlier.
  ASSERT_TRUE(q.Push(back));
  back.step = sim.step_count();
  applier.ApplyDue([](const Input&, const Outcome&) {});
  ScriptRun changed;
  StepWith(&sim, &q, &applier, Script(899), 2000, &changed);
  EXPECT_NE(changed.hash, first.hash);
  EXPECT_EQ(applier.backtracks(), 2);
}

TEST(BacktrackTest, UnknownSnapshotIsRefusedAndChangesNothing) {
  const physics::Scenario scenario = Shipped();
  physics::Simulation sim(scenario);
  InputQueue q;
  InputApplier applier(&sim, &q, {4, 0, 0.0});
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(sim.Step());
  const uint64_t before = sim.StateHash();
  Input back;
  back.step = sim.step_count();
  back.kind = InputKind::kBacktrack;
  back.argument = -1;
  const Outcome none = applier.Apply(back);
  EXPECT_FALSE(none.applied);
  EXPECT_EQ(none.reason, "no snapshot kept yet");
  back.argument = 7;
  EXPECT_EQ(applier.Apply(back).reason, "snapshot 7 is not kept");
  EXPECT_EQ(sim.StateHash(), before);
}

TEST(BacktrackTest, RestartReturnsToTheFirstStepAndReplaysToTheSameHash) {
  const physics::Scenario scenario = Shipped();
  physics::Simulation sim(scenario);
  InputQueue q;
  InputApplier applier(&sim, &q, {4, 0, 0.0});
  const uint64_t at_start = sim.StateHash();
  const std::vector<Input> script = Script(400);
  ScriptRun first;
  StepWith(&sim, &q, &applier, script, 400, &first);
  ASSERT_NE(sim.StateHash(), at_start);
  Input restart;
  restart.step = sim.step_count();
  restart.kind = InputKind::kBacktrack;
  restart.argument = 0;
  const Outcome o = applier.Apply(restart);
  ASSERT_TRUE(o.applied) << o.reason;
  EXPECT_EQ(o.value, 0);
  EXPECT_EQ(sim.step_count(), 0);
  EXPECT_EQ(sim.StateHash(), at_start);
  ScriptRun again;
  StepWith(&sim, &q, &applier, script, 400, &again);  // the same inputs from the start
  EXPECT_EQ(again.hash, first.hash);
  EXPECT_NE(applier.snapshots().Find(0), nullptr);  // the start is never dropped
}

}  // namespace
}  // namespace rig::session

namespace rig::session {
namespace {

TEST(TimeScaleInputTest, PacingOnlyRefusedOutsideItsRangeAndTheStateUntouched) {
  const physics::Scenario scenario = Shipped();  // the simulation keeps a reference to it
  physics::Simulation sim(scenario);
  InputQueue q;
  InputApplier applier(&sim, &q, {4, 0, 0.0});
  ASSERT_TRUE(sim.Step());
  const uint64_t before = sim.StateHash();
  ASSERT_EQ(sim.StateHash(), before);
  std::vector<Outcome> outcomes;
  for (double scale : {4.0, 0.0, 250.0, 0.01}) {
    Input in;
    in.step = sim.step_count();
    in.kind = InputKind::kTimeScale;
    in.value = scale;
    ASSERT_TRUE(q.Push(in));
  }
  applier.ApplyDue([&](const Input&, const Outcome& o) { outcomes.push_back(o); });
  ASSERT_EQ(outcomes.size(), 4u);
  EXPECT_TRUE(outcomes[0].applied);
  EXPECT_FALSE(outcomes[1].applied);
  EXPECT_FALSE(outcomes[2].applied);
  EXPECT_NE(outcomes[2].reason.find("[0.01, 100]"), std::string::npos);
  EXPECT_TRUE(outcomes[3].applied);
  EXPECT_EQ(sim.StateHash(), before);
  EXPECT_STREQ(InputKindName(InputKind::kTimeScale), "time scale");
  EXPECT_TRUE(IsInputKind(10));
  EXPECT_FALSE(IsInputKind(11));
}

}  // namespace
}  // namespace rig::session
