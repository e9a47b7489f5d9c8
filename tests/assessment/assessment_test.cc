// The assessment as an examiner reads it. Grading: each weight against figures stated here. The
// weights file: the shipped one is the defaults, a bad one names file:line. Lifts (real ODE,
// headless plans): the shipped tailing lift scores well and sets down; lifting off one end first
// shows as the lift-off mismatch; a lift whose hook runs into the steel shows its clashes; an
// overloaded vessel shows the LMI's peak and blocks; each scores below the good lift.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "assessment/assessment.h"
#include "assessment/weights.h"
#include "config/rig_config.h"
#include "config/yaml_reader.h"
#include "physics-proc/headless.h"

namespace rig::assessment {
namespace {

Figures Clean() {
  Figures f;
  f.cranes = {CraneFigures{}, CraneFigures{}};
  f.cranes[0].name = "main";
  f.cranes[1].name = "tail";
  f.cranes[0].peak_capacity_pct = 80.0;
  f.cranes[1].peak_capacity_pct = 60.0;
  f.cranes[0].max_cable_angle_deg = 1.0;
  f.cranes[0].max_side_load_pct = 1.5;
  f.time_s = 500.0;
  f.set_down = true;
  f.set_down_error_m = 0.03;
  f.off_vertical_deg = 0.5;
  return f;
}

double Penalty(const Score& s, const std::string& figure, const std::string& who) {
  for (const Item& i : s.items) {
    if (i.figure == figure && i.who == who) return i.penalty;
  }
  ADD_FAILURE() << "no item " << figure << " for " << who;
  return -1.0;
}

TEST(GradeTest, ACleanLiftWithinEveryAllowanceScores100) {
  const Score s = Grade(Clean(), Weights{});
  EXPECT_DOUBLE_EQ(s.total, 100.0);
  for (const Item& i : s.items) EXPECT_EQ(i.penalty, 0.0) << i.figure << " " << i.who;
}

TEST(GradeTest, EachWeightTakesItsPointsAboveItsAllowance) {
  Figures f = Clean();
  f.cranes[1].peak_capacity_pct = 104.0;   // 14 points above 90 at 1 per %
  f.cranes[1].at_or_above_90_pct_s = 20.0;  // 0.2 per s
  f.cranes[1].lmi_blocks = 2;              // 5 each
  f.cranes[0].max_side_load_pct = 3.5;     // 1.5 % above the 2 % allowance at 5 per %
  f.clashes = 7;
  f.clash_incidents = 3;                   // 10 each
  f.deepest_clash_m = 0.04;                // 4 cm at 1 per cm
  f.liftoff_mismatch_peak_m_s = 0.06;      // 5 cm/s above the 1 cm/s allowance at 2 per cm/s
  f.cranes[0].off_chart_loaded_s = 2.0;     // 1 per s
  f.time_s = 780.0;                        // 3 min over the 10 min target
  f.set_down_error_m = 0.25;               // 20 cm above the 5 cm allowance at 0.5 per cm
  f.off_vertical_deg = -3.0;               // 2 deg above the 1 deg allowance at 5 per deg
  const Score s = Grade(f, Weights{});
  EXPECT_NEAR(Penalty(s, "peak_capacity_pct", "tail"), 14.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "at_or_above_90_pct_s", "tail"), 4.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "lmi_blocks", "tail"), 10.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "max_side_load_pct", "main"), 7.5, 1e-9);
  EXPECT_NEAR(Penalty(s, "clash_incidents", "pair"), 30.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "deepest_clash_m", "pair"), 4.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "liftoff_mismatch_peak_m_s", "pair"), 10.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "off_chart_loaded_s", "main"), 2.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "time_s", "pair"), 3.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "set_down_error_m", "pair"), 10.0, 1e-9);
  EXPECT_NEAR(Penalty(s, "off_vertical_deg", "pair"), 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.total, 0.0);  // 104.5 points off: never below 0
  // A lift that never set down is failed; the score so far (while it runs) does not charge it.
  f = Clean();
  f.set_down = false;
  EXPECT_DOUBLE_EQ(Grade(f, Weights{}).total, 0.0);
  EXPECT_DOUBLE_EQ(Grade(f, Weights{}, /*final=*/false).total, 100.0);
}

TEST(WeightsTest, TheShippedFileIsTheDefaultsAndABadOneNamesFileLineAndRule) {
  const Weights shipped = LoadWeights(std::string(RIG_SOURCE_DIR) + "/configs/assessment.yaml");
  const Weights defaults;
  EXPECT_EQ(shipped.per_clash, defaults.per_clash);
  EXPECT_EQ(shipped.per_pct_above_90, defaults.per_pct_above_90);
  EXPECT_EQ(shipped.liftoff_mismatch_allowance_m_s, defaults.liftoff_mismatch_allowance_m_s);
  EXPECT_EQ(shipped.target_time_s, defaults.target_time_s);
  EXPECT_EQ(shipped.not_set_down, defaults.not_set_down);
  const std::string path = ::testing::TempDir() + "weights.yaml";
  std::ofstream(path) << "assessment:\n  per_clash: 10\n  per_clash_depth_cm: -1\n";
  try {
    LoadWeights(path);
    ADD_FAILURE() << "a negative weight was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3: key 'assessment.per_clash_depth_cm'"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "assessment:\n  per_clash: 10\n  per_klash: 3\n";
  EXPECT_THROW(LoadWeights(path), config::ConfigError);
}

// --- Scripted lifts, real ODE ----------------------------------------------------------------

struct Lift {
  nlohmann::json a;  // the summary's assessment
  double Penalty(const std::string& figure, const std::string& who) const {
    for (const auto& i : a["breakdown"]) {
      if (i["figure"] == figure && i["who"] == who) return i["penalty"].get<double>();
    }
    ADD_FAILURE() << "no item " << figure << " for " << who;
    return -1.0;
  }
  const nlohmann::json& Crane(const std::string& name) const {
    for (const auto& c : a["cranes"]) {
      if (c["name"] == name) return c;
    }
    throw std::runtime_error("no crane " + name);
  }
  double score() const { return a["score"].get<double>(); }
  double so_far() const { return a["score_before_set_down"].get<double>(); }
};

Lift RunLift(physics::Scenario scenario, const std::string& plan_file, double end_time_s = 0.0,
             const TailingCurve* curve = nullptr) {
  physics::Simulation sim(scenario);
  physics::Plan plan = config::LoadPlan(plan_file, scenario);
  if (end_time_s > 0.0) plan.end_time_s = end_time_s;
  physics_proc::HeadlessOptions options;
  options.tailing_curve = curve;
  const nlohmann::json summary = physics_proc::RunHeadless(&sim, plan, options);
  std::printf("%s: score %.1f\n", plan_file.c_str(), summary["assessment"]["score"].get<double>());
  return {summary["assessment"]};
}

const std::string kSrc = RIG_SOURCE_DIR;

physics::Scenario Shipped() { return config::LoadScenario(kSrc + "/configs/tailing_lift.yaml"); }

// ctest runs each test in a process of its own: the bad lifts are held to a fixed bar rather than
// to the good lift's score, which the first test holds at 90 or more. The bad lifts are cut short
// (the final score of a lift not set down is 0 whatever else happened), so they are judged on
// the score so far, which charges only what went wrong.
constexpr double kGoodScore = 90.0, kBadScore = 90.0;

const std::string kShippedCurve = kSrc + "/configs/plans/tailing_lift_curve.yaml";

TEST(ExaminerTest, TheShippedTailingLiftScoresWellAndEachFigureIsInItsAllowance) {
  // With the plan's own tailing curve (recorded from this plan with --write-tailing-curve): the
  // lift follows it to within the curve's point spacing; a changed plan or rigging that moves the
  // curve shows here first (re-record the file then).
  const TailingCurve curve = LoadTailingCurve(kShippedCurve);
  const Lift g = RunLift(Shipped(), kSrc + "/configs/plans/tailing_lift.yaml", 0.0, &curve);
  EXPECT_TRUE(g.a["pair"]["planned_curve"].get<bool>());
  std::printf("shipped lift: %.3f deg off its planned curve at most (at %.2f m of rise)\n",
              g.a["pair"]["tilt_deviation_max_deg"].get<double>(), g.a["pair"]["tilt_deviation_at_rise_m"].get<double>());
  EXPECT_LT(g.a["pair"]["tilt_deviation_max_deg"].get<double>(), 1.0);
  EXPECT_EQ(g.Penalty("tilt_vs_planned_curve_deg", "pair"), 0.0);
  EXPECT_GE(g.score(), kGoodScore);
  EXPECT_TRUE(g.a["pair"]["set_down"].get<bool>());
  EXPECT_EQ(g.a["pair"]["clash_incidents"], 0);
  EXPECT_LT(g.a["pair"]["liftoff_mismatch_peak_m_s"].get<double>(), 0.01);  // both ends lifted together
  EXPECT_LT(g.a["pair"]["slew_mismatch_tandem_peak_deg_s"].get<double>(), 0.1);  // nobody slews in tandem
  EXPECT_LT(g.a["pair"]["set_down_error_m"].get<double>(), 0.2);
  for (const char* crane : {"main", "tail"}) {
    EXPECT_LT(g.Crane(crane)["peak_capacity_pct"].get<double>(), 90.0) << crane;
    EXPECT_EQ(g.Crane(crane)["lmi_blocks"], 0) << crane;
    EXPECT_EQ(g.Crane(crane)["tandem_exceeded_s"].get<double>(), 0.0) << crane;
  }
}

TEST(ExaminerTest, ATraineeWhoNeverLiftsFails) {
  const Lift idle = RunLift(Shipped(), kSrc + "/tests/assessment/data/stand_still.yaml");
  EXPECT_EQ(idle.score(), 0.0);
  EXPECT_FALSE(idle.a["pair"]["set_down"].get<bool>());
  EXPECT_EQ(idle.Penalty("not_set_down", "pair"), 100.0);
}

TEST(ExaminerTest, LiftingOneEndFirstShowsAsTheLiftOffMismatch) {
  const TailingCurve curve = LoadTailingCurve(kShippedCurve);
  const Lift bad = RunLift(Shipped(), kSrc + "/tests/assessment/data/one_end_first.yaml", 0.0, &curve);
  std::printf("one end first: tilt off the planned curve by %.2f deg at %.2f m of rise\n",
              bad.a["pair"]["tilt_deviation_max_deg"].get<double>(), bad.a["pair"]["tilt_deviation_at_rise_m"].get<double>());
  EXPECT_GT(bad.a["pair"]["liftoff_mismatch_peak_m_s"].get<double>(), 0.05);
  EXPECT_GT(bad.Penalty("liftoff_mismatch_peak_m_s", "pair"), 5.0);
  EXPECT_EQ(bad.score(), 0.0);  // not set down: failed
  EXPECT_LT(bad.so_far(), kBadScore);
}

TEST(ExaminerTest, SlewingOneCraneWhileBothHoldTheLoadShowsAsSlewLead) {
  const Lift bad = RunLift(Shipped(), kSrc + "/tests/assessment/data/slew_in_tandem.yaml");
  // The main crane's slew at 80 % of 1 deg/s against a tail that holds still.
  EXPECT_NEAR(bad.a["pair"]["slew_mismatch_tandem_peak_deg_s"].get<double>(), 0.8, 0.1);
  EXPECT_NEAR(bad.Penalty("slew_mismatch_tandem_peak_deg_s", "pair"), 10.0 * (0.8 - 0.1), 1.0);
  EXPECT_LE(bad.so_far(), 100.0 - 5.0);  // the slew alone costs it
}

TEST(ExaminerTest, AVesselRubbingTheSteelShowsItsClashesAndWhatItHit) {
  // The shipped plan beside a row of columns (configs/tailing_lift_beside_frame.yaml), up to the
  // first contacts of the shell with the steel (from 110 s).
  const Lift bad = RunLift(config::LoadScenario(kSrc + "/configs/tailing_lift_beside_frame.yaml"),
                       kSrc + "/configs/plans/tailing_lift.yaml", 130.0);
  EXPECT_GE(bad.a["pair"]["clash_incidents"].get<int>(), 1);
  EXPECT_NE(bad.a["pair"]["deepest_clash"].get<std::string>().find("load vs steel/"), std::string::npos)
      << bad.a["pair"]["deepest_clash"];
  EXPECT_GE(bad.Penalty("clash_incidents", "pair"), 10.0);
  EXPECT_LT(bad.so_far(), kBadScore);
}

TEST(ExaminerTest, AnOverloadedVesselShowsTheLmiPeakItsBlockAndTheTandemRule) {
  physics::Scenario heavy = Shipped();
  heavy.load.mass_kg = 230000.0;  // nearly twice the 120 t vessel
  const Lift bad = RunLift(heavy, kSrc + "/configs/plans/tailing_lift.yaml", 150.0);
  EXPECT_GT(bad.Crane("tail")["peak_capacity_pct"].get<double>(), 100.0);
  EXPECT_GE(bad.Crane("tail")["lmi_blocks"].get<int>(), 1);
  EXPECT_GT(bad.Crane("tail")["tandem_exceeded_s"].get<double>(), 10.0);
  EXPECT_GT(bad.Penalty("peak_capacity_pct", "tail"), 10.0);
  EXPECT_LT(bad.so_far(), kBadScore - 30.0);
}

// --- Responses to faults, real ODE ------------------------------------------------------------

// The shipped scenario with a hoist brake slip on the tail crane from 0.5 s; the trainee at the
// tail moves the hoist stick at react_at_s (never if < 0). Returns the figures at 3 s.
Figures SlipAnswered(double react_at_s) {
  const physics::Scenario scenario = Shipped();
  physics::Simulation sim(scenario);
  physics::Fault slip;
  slip.kind = physics::FaultKind::kHoistBrakeSlip;
  slip.crane = 1;
  slip.start_s = 0.5;
  slip.values[0] = 0.05;
  sim.AddFault(slip);
  Assessor a;
  while (sim.time_s() < 3.0) {
    if (react_at_s >= 0.0 && sim.time_s() >= react_at_s) sim.SetCommand(1, {0.0, 0.0, 0.0, 0.4});
    EXPECT_TRUE(sim.Step()) << sim.stop_reason();
    a.AfterStep(sim);
  }
  return a.Now(sim);
}

TEST(FaultResponseTest, ReactionTimeIsFromTheFaultToTheFirstStickChangeWithinOneStep) {
  const Figures answered = SlipAnswered(1.7);
  ASSERT_EQ(answered.fault_responses.size(), 1u);
  const FaultResponse& r = answered.fault_responses[0];
  EXPECT_EQ(r.kind, "hoist_brake_slip");
  EXPECT_EQ(r.crane, "tail");
  EXPECT_NEAR(r.start_s, 0.5, 0.0011);
  EXPECT_NEAR(r.reaction_s, 1.2, 0.0021);  // 1.7 s - 0.5 s, to a step either side
  EXPECT_TRUE(r.load_safe);
  EXPECT_NEAR(r.window_s, 2.5, 0.0011);
  const Figures ignored = SlipAnswered(-1.0);
  ASSERT_EQ(ignored.fault_responses.size(), 1u);
  EXPECT_LT(ignored.fault_responses[0].reaction_s, 0.0);
  // Graded only where the centre says so: the default weight shows the reaction time, costs nothing.
  Weights w;
  EXPECT_EQ(Grade(ignored, w, false).total, Grade(answered, w, false).total);
  w.per_s_fault_reaction = 1.0;  // then no reaction costs the watched 2.5 s less the 5 s allowance: 0
  EXPECT_EQ(Grade(ignored, w, false).total, Grade(answered, w, false).total);
  w.fault_reaction_allowance_s = 0.0;
  EXPECT_NEAR(Grade(answered, w, false).total - Grade(ignored, w, false).total, 2.5 - 1.2, 0.01);
  const nlohmann::json j = ToJson(ignored, Weights{});
  ASSERT_EQ(j["fault_responses"].size(), 1u);
  EXPECT_TRUE(j["fault_responses"][0]["reaction_s"].is_null());
}

TEST(FaultResponseTest, AFaultFollowedByAnLmiBlockIsNotSafeAndCostsItsWeight) {
  FaultResponse r;
  r.kind = "wind";
  r.crane = "site";
  r.reaction_s = 2.0;
  r.load_safe = false;
  Figures f;
  f.fault_responses = {r};
  Weights w;
  Figures safe = f;
  safe.fault_responses[0].load_safe = true;
  EXPECT_NEAR(Grade(safe, w, false).total - Grade(f, w, false).total, w.per_unsafe_fault, 1e-9);
}

// --- The planned tailing curve --------------------------------------------------------------

TEST(TailingCurveTest, InterpolatesClampsAndABadFileNamesFileLineAndRule) {
  const std::string path = ::testing::TempDir() + "/curve.yaml";
  std::ofstream(path) << "tailing_curve:\n  source: test\n  points:\n    - [0.0, 1.0]\n    - [2.0, 11.0]\n"
                         "    - [4.0, 21.0]\n";
  const TailingCurve c = LoadTailingCurve(path);
  EXPECT_DOUBLE_EQ(c.TiltAt(1.0), 6.0);
  EXPECT_DOUBLE_EQ(c.TiltAt(3.5), 18.5);
  EXPECT_DOUBLE_EQ(c.TiltAt(-1.0), 1.0);  // clamped at both ends
  EXPECT_DOUBLE_EQ(c.TiltAt(9.0), 21.0);
  std::ofstream(path) << "tailing_curve:\n  points:\n    - [0.0, 1.0]\n    - [2.0, 11.0]\n    - [1.5, 12.0]\n";
  try {
    LoadTailingCurve(path);
    ADD_FAILURE() << "a decreasing rise was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":5: key 'tailing_curve.points': rise must increase"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(path) << "tailing_curve:\n  points:\n    - [0.0, 1.0]\n";
  EXPECT_THROW(LoadTailingCurve(path), config::ConfigError);
  std::ofstream(path) << "tailing_curve:\n  pointz: []\n";
  EXPECT_THROW(LoadTailingCurve(path), config::ConfigError);
}

TEST(TailingCurveTest, ACurveOffsetByTenDegreesIsMissedByTenAndCostsItsWeight) {
  // The shipped lift against its own curve moved 10 deg ahead: the deviation is the offset (a
  // comparison that could not tell would give 0), and it is charged above the allowance.
  TailingCurve curve = LoadTailingCurve(kShippedCurve);
  for (double& t : curve.tilt_deg) t += 10.0;
  const Lift g = RunLift(Shipped(), kSrc + "/configs/plans/tailing_lift.yaml", 200.0, &curve);
  EXPECT_NEAR(g.a["pair"]["tilt_deviation_max_deg"].get<double>(), 10.0, 1.0);
  EXPECT_LT(g.a["pair"]["tilt_deviation_signed_deg"].get<double>(), 0.0);  // the lift is behind it
  EXPECT_NEAR(g.Penalty("tilt_vs_planned_curve_deg", "pair"), Weights{}.per_deg_tilt_deviation * 5.0, 1.0);
}

}  // namespace
}  // namespace rig::assessment
