// The LMI that holds: thresholds with hysteresis, the moving-average hook-load window against a
// 1 s snatch and a sustained overload, and "not rated" outside the chart's radius range.
// Each test drives the stateful EvaluateLmi the way Simulation does: one PushHookLoad and one
// evaluation per 1 ms step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "crane/kinematics.h"
#include "crane/lmi.h"

namespace rig::crane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt_s = 1e-3;
constexpr double kRope_m = 20.0;

CraneParams TestParams() {
  CraneParams params;
  params.geometry.x0_m = 10.0;
  params.geometry.y0_m = -4.0;
  params.geometry.theta1_rad = 0.3;
  params.geometry.d1_m = 3.0;
  params.geometry.a2_m = 1.5;
  params.geometry.d4_m = 60.0;
  params.load_chart = {{5.0, 100000.0}, {20.0, 50000.0}, {35.0, 20000.0}, {50.0, 8000.0}};
  return params;  // LMI fractions and window: the CraneParams defaults (90/87, 100/97, 2 s)
}

// One crane at a fixed pose (luff 0.5 rad: radius 27.27 m, inside the chart) fed with hook loads
// given as % of its chart there.
class LmiRig {
 public:
  explicit LmiRig(CraneParams params = TestParams(), double luff_rad = 0.5)
      : params_(params), chart_(params_.load_chart), joints_{2.0, 1.0, luff_rad, kRope_m} {
    pose_ = ComputeBoomPose(params_.geometry, joints_);
    rated_n_ = chart_.CapacityKg(pose_.working_radius_m) * kStandardGravity_m_s2;
    hook_ = pose_.tip_world_m - Eigen::Vector3d(0, 0, kRope_m);
    memory_ = MakeLmiMemory(params_, kDt_s);
  }

  // One step with the raw load at `pct` % of the chart (or `load_n` N).
  LmiReading StepPct(double pct, bool enforce_tandem = false) {
    return StepLoad(pct / 100.0 * rated_n_, enforce_tandem);
  }
  LmiReading StepLoad(double load_n, bool enforce_tandem = false) {
    PushHookLoad(load_n, &memory_.window);
    return EvaluateLmi(params_, chart_, joints_, load_n, hook_, kStandardGravity_m_s2, enforce_tandem, &memory_);
  }
  // `seconds` of steps at `pct` %; returns the last reading, *max_filtered_pct the highest
  // filtered reading, *first_block_s the time into this call of the first blocking step (-1).
  LmiReading HoldPct(double pct, double seconds, double* max_filtered_pct = nullptr, double* first_block_s = nullptr) {
    LmiReading r;
    const int steps = static_cast<int>(std::lround(seconds / kDt_s));
    for (int i = 0; i < steps; ++i) {
      r = StepPct(pct);
      if (max_filtered_pct) *max_filtered_pct = std::max(*max_filtered_pct, r.filtered_capacity_pct);
      if (first_block_s && *first_block_s < 0 && r.state == LmiState::kBlocking) *first_block_s = (i + 1) * kDt_s;
    }
    return r;
  }

  const LmiMemory& memory() const { return memory_; }
  double rated_n() const { return rated_n_; }

 private:
  CraneParams params_;
  LoadChart chart_;
  std::array<double, kAxisCount> joints_;
  BoomPose pose_;
  double rated_n_ = 0.0;
  Eigen::Vector3d hook_;
  LmiMemory memory_;
};

CraneParams Unfiltered() {
  CraneParams p = TestParams();
  p.lmi_filter_window_s = 0.0;  // one sample: the thresholds alone
  return p;
}

bool Blocked(const LmiReading& reading, int axis, int direction) {
  return (reading.blocked_mask & BlockBit(axis, direction)) != 0;
}

TEST(LmiHoldsTest, WindowOf2sAt1msHolds2000SamplesAnd0sHoldsOne) {
  EXPECT_EQ(MakeLmiMemory(TestParams(), 1e-3).window.samples_n.size(), 2000u);
  EXPECT_EQ(MakeLmiMemory(Unfiltered(), 1e-3).window.samples_n.size(), 1u);
  CraneParams p = TestParams();
  p.lmi_filter_window_s = 0.5;
  EXPECT_EQ(MakeLmiMemory(p, 2e-3).window.samples_n.size(), 250u);
}

// The running sum stays the mean of the last N samples over many wraps of the ring (it is
// recomputed at each wrap), to 1e-12 relative.
TEST(LmiHoldsTest, WindowIsTheMeanOfTheLastSamplesTo1e12) {
  CraneParams p = TestParams();
  p.lmi_filter_window_s = 0.1;  // 100 samples
  LmiMemory m = MakeLmiMemory(p, kDt_s);
  EXPECT_EQ(FilteredHookLoad(m.window), 0.0) << "before the first sample";
  PushHookLoad(7.0e5, &m.window);
  EXPECT_DOUBLE_EQ(FilteredHookLoad(m.window), 7.0e5) << "the first sample fills the window";
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> load(1e5, 2e6);
  std::vector<double> history;
  for (int i = 0; i < 100000; ++i) {
    history.push_back(load(rng));
    PushHookLoad(history.back(), &m.window);
    if (i % 997 == 0 && history.size() >= 100) {
      double sum = 0.0;
      for (size_t k = history.size() - 100; k < history.size(); ++k) sum += history[k];
      ASSERT_NEAR(FilteredHookLoad(m.window) / (sum / 100.0), 1.0, 1e-12) << "sample " << i;
    }
  }
  const double before = FilteredHookLoad(m.window);
  PushHookLoad(std::numeric_limits<double>::quiet_NaN(), &m.window);
  PushHookLoad(std::numeric_limits<double>::infinity(), &m.window);
  EXPECT_EQ(FilteredHookLoad(m.window), before) << "non-finite samples are not added";
}

// 100 % blocks, 98 % stays blocked (above the 97 % release), 96.9 % releases; then 99.9 % is a
// warning, not a block: the block needs 100 % again.
TEST(LmiHoldsTest, Blocks100Holds98Releases96_9) {
  LmiRig rig(Unfiltered());
  EXPECT_EQ(rig.StepPct(99.9).state, LmiState::kWarning);
  const LmiReading at100 = rig.StepPct(100.0);
  EXPECT_EQ(at100.state, LmiState::kBlocking);
  EXPECT_TRUE(Blocked(at100, kHoist, -1));
  EXPECT_TRUE(Blocked(at100, kLuff, +1));
  for (double pct : {99.0, 98.0, 97.0}) {
    const LmiReading held = rig.StepPct(pct);
    EXPECT_EQ(held.state, LmiState::kBlocking) << pct << " %";
    EXPECT_TRUE(Blocked(held, kHoist, -1)) << pct << " %";
  }
  const LmiReading released = rig.StepPct(96.9);
  EXPECT_EQ(released.state, LmiState::kWarning);
  EXPECT_EQ(released.blocked_mask, 0u);
  EXPECT_EQ(rig.StepPct(99.9).state, LmiState::kWarning);
  EXPECT_EQ(rig.StepPct(100.0).state, LmiState::kBlocking);
}

// The review's chatter: braking the hoist unloads the rope by about a / g (1 % at 0.1 m/s^2).
// A reading that dips by 1 % under the threshold and comes back must not switch the block.
TEST(LmiHoldsTest, BrakingDipOf1PctDoesNotClearTheBlock) {
  LmiRig rig(Unfiltered());
  int switches = 0;
  LmiState last = rig.StepPct(100.2).state;
  for (int i = 0; i < 5000; ++i) {
    const double pct = 100.2 - 1.02 * std::abs(std::sin(2 * kPi * i * kDt_s));  // 99.18 .. 100.2
    const LmiState state = rig.StepPct(pct).state;
    switches += (state == LmiState::kBlocking) != (last == LmiState::kBlocking);
    last = state;
  }
  EXPECT_EQ(last, LmiState::kBlocking);
  EXPECT_EQ(switches, 0);
}

// Warning at 90 %, held at 88 %, cleared below 87 %.
TEST(LmiHoldsTest, WarnsAt90Holds88Clears86_9) {
  LmiRig rig(Unfiltered());
  EXPECT_EQ(rig.StepPct(89.9).state, LmiState::kOk);
  EXPECT_EQ(rig.StepPct(90.0).state, LmiState::kWarning);
  EXPECT_EQ(rig.StepPct(88.0).state, LmiState::kWarning);
  EXPECT_EQ(rig.StepPct(87.0).state, LmiState::kWarning);
  EXPECT_EQ(rig.StepPct(86.9).state, LmiState::kOk);
  EXPECT_EQ(rig.StepPct(89.9).state, LmiState::kOk);
}

// The enforced tandem rule (1.2 x load within the chart) with the same relative margin: set
// when 1.2 x load passes 100 % (load 83.4 %), cleared below 97 % (load 80.8 %).
TEST(LmiHoldsTest, TandemBlockSetAbove83_4HeldAt82ClearedBelow80_8) {
  LmiRig rig(Unfiltered());
  EXPECT_EQ(rig.StepPct(83.0, true).state, LmiState::kOk);  // 99.6 %
  const LmiReading set = rig.StepPct(83.4, true);           // 100.08 %
  EXPECT_EQ(set.state, LmiState::kBlocking);
  EXPECT_TRUE(set.tandem_blocking);
  EXPECT_FALSE(set.tandem_ok);
  const LmiReading held = rig.StepPct(82.0, true);  // 98.4 %
  EXPECT_EQ(held.state, LmiState::kBlocking);
  EXPECT_TRUE(held.tandem_ok) << "tandem_ok is the present reading, the latch holds the block";
  EXPECT_EQ(rig.StepPct(80.7, true).state, LmiState::kOk);  // 96.84 %
  // Not enforced (one crane let go): the latch clears at once.
  rig.StepPct(90.0, true);
  EXPECT_EQ(rig.StepPct(90.0, false).state, LmiState::kWarning);
}

// A snatch: the load hangs at 80 % and the rope tension jumps to 115 % for 1 s. The 2 s window
// reads 80 + 35 / 2 = 97.5 % at most: no block. (A first-order low-pass of the same lag behind
// a ramp, tau = 1 s, would read 80 + 35 (1 - e^-1) = 102 % and block; tau = 0.5 s, 110 %.)
TEST(LmiHoldsTest, SnatchTo115PctFor1sFrom80PctPeaksAt97_5PctWithoutBlocking) {
  LmiRig rig;
  double max_filtered = 0.0, first_block = -1.0;
  rig.HoldPct(80.0, 5.0, &max_filtered, &first_block);
  rig.HoldPct(115.0, 1.0, &max_filtered, &first_block);
  const LmiReading after = rig.HoldPct(80.0, 5.0, &max_filtered, &first_block);
  EXPECT_NEAR(max_filtered, 97.5, 0.01);
  EXPECT_EQ(first_block, -1.0) << "the snatch blocked";
  EXPECT_NEAR(after.filtered_capacity_pct, 80.0, 1e-9);
}

// A bounce: the load hangs at 95 % and oscillates +-20 % for one 1 s period (peak 115 %). The
// window sees the half-wave above 95 % with half its area cancelled by the half below: it peaks
// at 95 + 20 / (pi 2) = 98.2 %, no block.
TEST(LmiHoldsTest, BounceTo115PctAround95PctPeaksAt98_2PctWithoutBlocking) {
  LmiRig rig;
  double max_filtered = 0.0;
  rig.HoldPct(95.0, 3.0, &max_filtered);
  LmiState worst = LmiState::kOk;
  for (int i = 1; i <= 1000; ++i) {
    const LmiReading r = rig.StepPct(95.0 + 20.0 * std::sin(2 * kPi * i * kDt_s));
    max_filtered = std::max(max_filtered, r.filtered_capacity_pct);
    worst = std::max(worst, r.state);
  }
  rig.HoldPct(95.0, 3.0, &max_filtered);
  EXPECT_NEAR(max_filtered, 95.0 + 20.0 / (2 * kPi), 0.02);
  EXPECT_EQ(worst, LmiState::kWarning);
}

// A genuine overload, held: 101 % blocks once the window's mean reaches 100 %: after
// 2 s x (100 - 80) / (101 - 80) = 1.905 s from 80 %, and within the 2 s window from any start
// (1.98 s from 0 %).
TEST(LmiHoldsTest, Sustained101PctBlocksWithin1_905sFrom80PctAnd2sFromZero) {
  {
    LmiRig rig;
    rig.HoldPct(80.0, 5.0);
    double first_block = -1.0;
    const LmiReading r = rig.HoldPct(101.0, 3.0, nullptr, &first_block);
    EXPECT_NEAR(first_block, 2.0 * 20.0 / 21.0, 2 * kDt_s);
    EXPECT_EQ(r.state, LmiState::kBlocking);
  }
  {
    LmiRig rig;
    rig.HoldPct(0.0, 5.0);
    double first_block = -1.0;
    rig.HoldPct(101.0, 3.0, nullptr, &first_block);
    EXPECT_NEAR(first_block, 2.0 * 100.0 / 101.0, 2 * kDt_s);
    EXPECT_LE(first_block, 2.0);
  }
}

// Re-evaluating the same memory with the same input changes nothing (Simulation::Restore
// re-reads a restored state this way).
TEST(LmiHoldsTest, EvaluationIsIdempotentAt97To100Pct) {
  for (double pct : {96.0, 97.0, 98.5, 100.0, 101.0}) {
    for (bool blocked_before : {false, true}) {
      LmiRig rig(Unfiltered());
      rig.StepPct(blocked_before ? 101.0 : 50.0);
      const LmiReading first = rig.StepPct(pct);
      const LmiMemory memory = rig.memory();
      CraneParams params = Unfiltered();
      LmiMemory again = memory;
      const LoadChart chart(params.load_chart);
      const std::array<double, kAxisCount> joints{2.0, 1.0, 0.5, kRope_m};
      const BoomPose pose = ComputeBoomPose(params.geometry, joints);
      const LmiReading second =
          EvaluateLmi(params, chart, joints, first.hook_load_n, pose.tip_world_m - Eigen::Vector3d(0, 0, kRope_m),
                      kStandardGravity_m_s2, false, &again);
      EXPECT_EQ(second.state, first.state) << pct << " %";
      EXPECT_EQ(second.blocked_mask, first.blocked_mask) << pct << " %";
      EXPECT_EQ(again.overload_latched, memory.overload_latched) << pct << " %";
      EXPECT_EQ(again.warning_latched, memory.warning_latched) << pct << " %";
    }
  }
}

// Outside the chart's radius range (5 .. 50 m) the crane is not rated, whatever its load: the
// reading says so, the capacity is 0, and the motions that raise the load moment are blocked;
// below the first radius boom down (the way back into the chart) stays open while the load is
// within the first radius's 100 t, and is blocked above it (2e6 N = 204 t).
TEST(LmiHoldsTest, NotRatedBelow5mAndBeyond50mWhateverTheLoad) {
  struct Case {
    double luff_rad;
    ChartRange range;
  };
  // radius = 60 sin(luff) - 1.5: 1.5 m, 4.99 m (below 5 m); 50.01 m, 56.3 m (beyond 50 m).
  const Case cases[] = {{0.05, ChartRange::kBelowFirstRadius},
                        {std::asin(6.49 / 60.0), ChartRange::kBelowFirstRadius},
                        {std::asin(51.51 / 60.0), ChartRange::kBeyondLastRadius},
                        {1.3, ChartRange::kBeyondLastRadius}};
  for (const Case& c : cases) {
    for (double load_n : {0.0, 2.0e4, 5.0e5, 2.0e6}) {
      LmiRig rig(TestParams(), c.luff_rad);
      const LmiReading r = rig.StepLoad(load_n);
      SCOPED_TRACE(::testing::Message() << "radius " << r.working_radius_m << " m, load " << load_n << " N");
      EXPECT_EQ(r.chart_range, c.range);
      EXPECT_FALSE(r.rated);
      EXPECT_EQ(r.rated_capacity_n, 0.0) << "no made-up capacity";
      EXPECT_EQ(r.state, LmiState::kBlocking);
      EXPECT_TRUE(Blocked(r, kHoist, -1)) << "hoist up";
      const bool way_back = c.range == ChartRange::kBelowFirstRadius && load_n <= 100000.0 * kStandardGravity_m_s2;
      EXPECT_EQ(Blocked(r, kLuff, +1), !way_back) << "boom down";
      EXPECT_FALSE(Blocked(r, kHoist, +1)) << "lowering stays allowed";
      EXPECT_FALSE(Blocked(r, kLuff, -1)) << "boom up stays allowed";
      EXPECT_FALSE(r.tandem_ok);
      EXPECT_EQ(r.hook_load_n, load_n) << "the raw reading is still there";
    }
  }
  // Just inside both ends (5.001 m, 49.999 m) it is rated again.
  for (double luff : {std::asin(6.501 / 60.0), std::asin(51.499 / 60.0)}) {
    LmiRig rig(TestParams(), luff);
    const LmiReading r = rig.StepPct(10.0);
    EXPECT_TRUE(r.rated) << r.working_radius_m << " m";
    EXPECT_EQ(r.chart_range, ChartRange::kRated);
    EXPECT_EQ(r.state, LmiState::kOk);
  }
}

// Outside the chart, travel and slew that drag the load outward are blocked like at 100 %: a
// plumb rope with the boom along the track heading, travelling back (tip moves inward, rope
// pulls outward) raises the moment.
TEST(LmiHoldsTest, NotRatedBeyond50mBlocksTravelThatRaisesTheMoment) {
  CraneParams params = TestParams();
  const LoadChart chart(params.load_chart);
  const std::array<double, kAxisCount> joints{2.0, kPi, 1.3, kRope_m};  // boom along +heading, 56.3 m
  const BoomPose pose = ComputeBoomPose(params.geometry, joints);
  LmiMemory memory = MakeLmiMemory(params, kDt_s);
  PushHookLoad(1e4, &memory.window);
  const LmiReading r = EvaluateLmi(params, chart, joints, 1e4, pose.tip_world_m - Eigen::Vector3d(0, 0, kRope_m),
                                   kStandardGravity_m_s2, false, &memory);
  ASSERT_FALSE(r.rated);
  EXPECT_TRUE(Blocked(r, kTravel, -1));
  EXPECT_FALSE(Blocked(r, kTravel, +1));
}

}  // namespace
}  // namespace rig::crane
