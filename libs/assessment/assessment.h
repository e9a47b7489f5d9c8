// The assessment of a tandem (tailing) lift, as a crane examiner would read it.
//
// Figures, per trainee (crane): the peak of the LMI's filtered reading in % of the chart while
// loaded, the time at or above 90 % of the chart, how often the LMI blocked and for how long,
// the time the tandem rule (1.2 x hook load within the chart) was broken, the largest hoist-line
// angle from vertical while tied, the largest side load on the boom it makes (the line's pull
// across the vertical, T sin(angle), in % of the rated capacity at that radius: a slack line
// leaning costs little, a loaded one a lot), and the clashes one of its parts was in.
// For the pair: every clash event (count, the deepest, what hit what) and the clash incidents
// (clash events grouped while they follow each other within 2 s: a vessel rubbing along a row of
// columns is one incident of many contact events), the hoist speed mismatch at lift-off (the two
// hoist rope rates' difference while both are tied and the load is between 10 % and 90 % on its
// supports: lifting off one end first tips the vessel on its saddles; the peak is graded, the RMS
// reported, so that waiting in the window does not dilute it), the load's top speed and lowest
// clearance while lifted, the lift's time (to the first set-down, else the session's), and at
// the end the set-down error (bottom centre to the foundation, horizontal) and the verticality.
// A loaded crane outside its chart's radius range counts its time off the chart (its % of chart
// means nothing there); the tandem rule counts only while both cranes hold the load.
//
// Score: 100 minus the penalties of Weights (weights.h), each with its figure, value, unit and
// the points it cost; never below 0. The final score charges a lift that did not end set down
// (not_set_down, 100 by default: an examiner fails it); the score so far, shown while the lift
// runs, does not.
// Watching costs a few comparisons per step and allocates nothing after the first step. The
// Assessor is plain data: copy it to keep it with a snapshot.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "assessment/tailing_curve.h"
#include "assessment/weights.h"
#include "physics/simulation.h"

namespace rig::assessment {

struct CraneFigures {
  std::string name;
  double peak_capacity_pct = 0.0;      // LMI filtered reading, % of chart, while its slings are tied
  double at_or_above_90_pct_s = 0.0;   // time at or above 90 % of chart
  int lmi_blocks = 0;                  // times the LMI went into blocking
  double lmi_blocked_s = 0.0;
  double tandem_exceeded_s = 0.0;
  double max_cable_angle_deg = 0.0;    // hoist line from vertical while tied
  double max_side_load_pct = 0.0;      // T sin(cable angle) / rated capacity, while tied and rated
  double off_chart_loaded_s = 0.0;     // tied, carrying over 10 % of the load, radius outside the chart
  int clashes = 0;                     // clash events one of its parts was in
};

// How the trainees met one fault the instructor injected (Simulation::faults()).
struct FaultResponse {
  int fault = 0;             // its id (index in Simulation::faults())
  std::string kind;          // physics::FaultKindName
  std::string crane;         // the target crane's name, "site" for wind
  double start_s = 0.0;      // when it began acting
  // From its start to the first change of the target crane's sticks by more than 0.05, or an
  // e-stop (any crane's for a site fault); -1: none within the watch window.
  double reaction_s = -1.0;
  // Kept safe over the watch window (from the start to 30 s after it, or to its end if later):
  // no clash, no LMI block of a target crane, no tandem breach.
  bool load_safe = true;
  double peak_capacity_pct = 0.0;  // the target cranes' highest LMI reading in the window
  double window_s = 0.0;           // how much of the watch window has passed
};

struct Figures {
  std::vector<CraneFigures> cranes;
  std::vector<FaultResponse> fault_responses;  // one per fault that began acting
  int clashes = 0;                     // clash events
  int clash_incidents = 0;             // runs of clash events less than 2 s apart
  double deepest_clash_m = 0.0;
  std::string deepest_clash;           // "main/hook vs steel/1234 at 123.4 s"
  double liftoff_mismatch_rms_m_s = 0.0;
  double liftoff_mismatch_peak_m_s = 0.0;
  double liftoff_s = 0.0;              // time counted in the lift-off window
  // Slew lead / lag while both cranes hold the load off its supports: the largest difference of
  // the two slew rates (a crane slewing alone drags the load sideways between the hooks).
  double slew_mismatch_tandem_peak_deg_s = 0.0;
  double max_load_speed_lifted_m_s = 0.0;
  double min_clearance_lifted_m = -1.0;  // -1: never lifted
  double time_s = 0.0;                 // to the first set-down, else the session's time
  bool set_down = false;               // the load stands (tilt > 80 deg) on supports (> 90 %)
  double set_down_error_m = 0.0;       // horizontal, bottom centre to the foundation's centre
  double off_vertical_deg = 0.0;       // 90 deg - the load's tilt from horizontal
  // Against the planned tailing curve (tailing_curve.h), while both cranes hold the load in the
  // air; only with a curve (planned_curve).
  bool planned_curve = false;
  double tilt_deviation_max_deg = 0.0;  // largest |tilt - planned tilt at the same main hook rise|
  double tilt_deviation_signed_deg = 0.0;  // that deviation with its sign (+: ahead of the plan)
  double tilt_deviation_at_rise_m = 0.0;   // the main hook's rise where it was largest
  double tilt_deviation_rms_deg = 0.0;
};

struct Item {
  std::string figure;  // "peak_capacity_pct", ...
  std::string who;     // crane name, or "pair"
  double value = 0.0;
  std::string unit;    // "%", "s", "deg", "m", "m/s", "count"
  double penalty = 0.0;
};

struct Score {
  double total = 100.0;
  std::vector<Item> items;  // every figure with a weight, penalty 0 included
};

class Assessor {
 public:
  // After every step of `sim` (the first call sizes it for the simulation's cranes).
  void AfterStep(const physics::Simulation& sim);
  // The figures now (the set-down ones from the simulation's present state).
  Figures Now(const physics::Simulation& sim) const;
  // Compare the tilt with this planned curve (borrowed: it must outlive the assessor and its
  // copies); nullptr: no comparison.
  void set_planned_curve(const TailingCurve* curve) { curve_ = curve; }

 private:
  struct PerCrane {
    double peak_pct = 0.0, above_90_s = 0.0, blocked_s = 0.0, tandem_s = 0.0, max_angle_rad = 0.0, max_side_pct = 0.0,
           off_chart_s = 0.0;
    int blocks = 0, clashes = 0;
    bool was_blocking = false;
  };
  // One fault's watch (fixed size: the step allocates nothing).
  struct FaultWatch {
    bool begun = false, reacted = false, unsafe = false;
    double start_s = 0.0, reaction_s = -1.0, end_s = 0.0, peak_pct = 0.0;
    int clashes_at_start = 0;
    std::array<crane::OperatorCommand, 2> sticks{};
    std::array<bool, 2> e_stop{};
  };
  static constexpr double kWatchS = 30.0;
  // all_tied: every crane's slings tied this step (AfterStep's).
  void WatchFaults(const physics::Simulation& sim, bool all_tied);
  std::vector<PerCrane> cranes_;
  std::vector<std::string> names_;
  std::array<FaultWatch, physics::Simulation::kMaxFaults> faults_{};
  size_t events_seen_ = 0;
  int clashes_ = 0, incidents_ = 0;
  double last_clash_s_ = -1e9;
  double deepest_m_ = 0.0, deepest_time_s_ = 0.0;
  std::string deepest_a_, deepest_b_;
  double slew_mismatch_peak_ = 0.0;
  double mismatch_sq_s_ = 0.0, mismatch_peak_ = 0.0, liftoff_s_ = 0.0, max_speed_ = 0.0, min_clearance_ = 1e9;
  double set_down_at_s_ = -1.0;
  const TailingCurve* curve_ = nullptr;
  TailingPhase phase_;
  double dev_max_ = 0.0, dev_signed_ = 0.0, dev_rise_ = 0.0, dev_sq_s_ = 0.0, dev_s_ = 0.0;
  bool lifted_ = false;
};

// `final`: the lift is over (its not_set_down charge applies); false for the score so far.
Score Grade(const Figures& figures, const Weights& weights, bool final = true);

// The figures, the final score with its breakdown, and the score before set-down.
nlohmann::json ToJson(const Figures& figures, const Weights& weights);

// "92/100: main 87 % of chart at peak, tail 64 %; 0 clash incidents; lift-off mismatch 0.3 cm/s; set
// down 0.11 m off, 0.8 deg off vertical" (at most 160 characters: it goes in an lcmt_alarm).
std::string OneLine(const Figures& figures, const Score& score);

}  // namespace rig::assessment
