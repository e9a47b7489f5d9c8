// Step time of the full tailing rig: both cranes, hoist ropes, hook blocks, spreader, the
// 120 t vessel, saddle and ground contacts and steel collision, at the scenario's dt (1 ms),
// for the steel frames of configs/scenes/frame_{840,1937,2682,26820}.yaml with the default
// broad phase (our quadtree), for frame_2682 with every BroadPhase, for the rig with no
// steel at all (RigStep/0/quadtree, the reference for what steel collision adds), and for the
// lift beside the frame (BesideFrame/...: configs/tailing_lift_beside_frame.yaml, the vessel
// brushing a row of columns, steel contacts active; with the clearances at 100 Hz and every
// step). Results:
// bench/RESULTS.md ("Full rig step time"); bench/run_benchmarks.sh runs it.
//
//   rig_step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Method, per benchmark run (so per repetition): build the Simulation, drive
// configs/plans/tailing_lift.yaml with a PlanRunner for the first kWarmUp_s of simulation time
// (tie, lift off the saddles, settle, start of the main hoist), untimed; then time
// kTimedSteps steps of PlanRunner::Update + Simulation::Step, the lifting phase. Each run is
// one benchmark iteration (->Iterations(1)): the block of steps is the unit, and its per-step
// figures are counters. The warm-up is repeated in every repetition rather than restored from
// a snapshot so that each repetition starts from a freshly built world (ODE's allocation
// state included), as a session would.
//
// Counters (per step; "cpu" = this thread's CPU time, "wall" = the steady clock):
//   us_per_step             CPU µs per step
//   real_time_factor        dt / CPU time per step (1 ms / us_per_step): how many times faster
//                           than real time one core runs the rig when it has the core to itself
//   wall_us_per_step, wall_real_time_factor   the same from the wall clock (inflated when the
//                           machine is shared)
//   elements, t_start_s, tilt_start_deg, tilt_end_deg, contact_points_per_step,
//   steel_events        what the block covered: steel members, sim time at its start, load
//                       tilt before / after, mean ODE contact points per step, new collision
//                       events with steel during the block (clash or not)
// The config paths are compiled in (RIG_SOURCE_DIR); --rig_source_dir=PATH overrides them.
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "config/rig_config.h"
#include "physics/plan.h"
#include "physics/scenario.h"
#include "physics/simulation.h"
#include "physics/steel_collision.h"
#include "physics/steel_scene.h"

namespace rig::physics {
namespace {

constexpr double kWarmUp_s = 25.0;  // simulation time driven by the plan before timing
constexpr int kTimedSteps = 20000;  // 20 s of simulation at dt = 1 ms
constexpr int kSceneSizes[] = {840, 1937, 2682, 26820};
constexpr int kBroadPhaseScene = 2682;  // the scene every broad phase is compared on
constexpr int kNoSteel = 0;             // reference: the rig with an empty steel set
constexpr BroadPhase kBroadPhases[] = {BroadPhase::kOwnQuadTree, BroadPhase::kOdeQuadTree,
                                       BroadPhase::kOdeHash, BroadPhase::kOdeSimple};

std::string& SourceDir() {
  static std::string dir = RIG_SOURCE_DIR;
  return dir;
}

// The tailing-lift scenario with the steel of frame_<elements>.yaml, or with no steel at all for
// elements = 0 (the reference case: the rig alone), with the elastic rope (the default) or the
// earlier rigid one (sim.rope_model: rigid). Built once per case and never moved (std::map nodes
// are stable): a Simulation keeps a reference to its Scenario.
const Scenario& ScenarioFor(int elements, bool elastic = true) {
  static std::map<std::pair<int, bool>, Scenario> scenarios;
  auto it = scenarios.find({elements, elastic});
  if (it == scenarios.end()) {
    Scenario s = config::LoadScenario(SourceDir() + "/configs/tailing_lift.yaml");
    s.sim.elastic_rope = elastic;
    std::string scene = "(no steel)";
    if (elements > 0) {
      scene = SourceDir() + "/configs/scenes/frame_" + std::to_string(elements) + ".yaml";
      s.steel = GenerateSteelFrame(config::LoadSteelFrame(scene));
    } else {
      s.steel.clear();
    }
    s.scene_file = scene;
    if (static_cast<int>(s.steel.size()) != elements) {
      throw std::runtime_error(scene + ": generated " + std::to_string(s.steel.size()) +
                               " elements, expected " + std::to_string(elements));
    }
    it = scenarios.emplace(std::make_pair(elements, elastic), std::move(s)).first;
  }
  return it->second;
}

// How often the clearances are measured in a case: the scenario's default (100 Hz), every step,
// or once a second (about none: the reference for what they cost).
enum class ClearanceRate { kDefault, kEveryStep, kOncePerSecond };

// The lift beside the frame (configs/tailing_lift_beside_frame.yaml: the vessel's shell brushes
// a row of columns, steel contacts every step), or the shipped lift with frame_2682, at a
// clearance rate.
const Scenario& RateScenario(bool beside_frame, bool elastic, ClearanceRate rate) {
  static std::map<std::tuple<bool, bool, ClearanceRate>, Scenario> scenarios;
  auto it = scenarios.find({beside_frame, elastic, rate});
  if (it == scenarios.end()) {
    Scenario s = beside_frame ? config::LoadScenario(SourceDir() + "/configs/tailing_lift_beside_frame.yaml")
                              : ScenarioFor(kBroadPhaseScene, elastic);
    s.sim.elastic_rope = elastic;
    if (rate == ClearanceRate::kEveryStep) s.clearance.period_s = 0.0;
    if (rate == ClearanceRate::kOncePerSecond) s.clearance.period_s = 1.0;
    it = scenarios.emplace(std::make_tuple(beside_frame, elastic, rate), std::move(s)).first;
  }
  return it->second;
}

const Plan& TailingPlan() {
  static const Plan plan =
      config::LoadPlan(SourceDir() + "/configs/plans/tailing_lift.yaml", ScenarioFor(kBroadPhaseScene));
  return plan;
}

double ThreadCpu_s() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int SteelEvents(const Simulation& sim, size_t from) {
  int n = 0;
  const std::vector<CollisionEvent>& events = sim.events();
  for (size_t i = from; i < events.size(); ++i) {
    if (events[i].a.kind == GeomKind::kSteel || events[i].b.kind == GeomKind::kSteel) ++n;
  }
  return n;
}

void RunRigStep(benchmark::State& state, const Scenario& scenario, BroadPhase kind);

void BM_RigStep(benchmark::State& state, int elements, BroadPhase kind, bool elastic) {
  RunRigStep(state, ScenarioFor(elements, elastic), kind);
}

void BM_AtClearanceRate(benchmark::State& state, bool beside_frame, bool elastic, ClearanceRate rate) {
  RunRigStep(state, RateScenario(beside_frame, elastic, rate), BroadPhase::kOwnQuadTree);
}

void RunRigStep(benchmark::State& state, const Scenario& scenario, BroadPhase kind) {
  const Plan& plan = TailingPlan();
  Simulation sim(scenario, kind);
  PlanRunner runner(plan, sim);
  // Warm-up: untimed (outside the benchmark loop).
  while (sim.time_s() < kWarmUp_s - 0.5 * sim.dt_s()) {
    if (!runner.Update(&sim) || !sim.Step()) {
      state.SkipWithError(("warm-up stopped at t = " + std::to_string(sim.time_s()) + " s: " +
                           runner.failure() + sim.stop_reason()).c_str());
      return;
    }
  }
  const double t_start_s = sim.time_s();
  const double tilt_start_deg = sim.load_tilt_rad() * 180.0 / M_PI;
  const size_t events_before = sim.events().size();
  double cpu_s = 0.0, wall_s = 0.0;
  int64_t contact_points = 0;
  for (auto _ : state) {
    const double cpu0 = ThreadCpu_s();
    const auto wall0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kTimedSteps; ++i) {
      if (!runner.Update(&sim) || !sim.Step()) {
        state.SkipWithError(("plan or simulation stopped at t = " + std::to_string(sim.time_s()) +
                             " s: " + runner.failure() + sim.stop_reason()).c_str());
        break;
      }
      contact_points += sim.suspension().contacts().contact_points_last_step();
    }
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    cpu_s = ThreadCpu_s() - cpu0;
  }
  const double dt_us = sim.dt_s() * 1e6;
  const double cpu_us = cpu_s * 1e6 / kTimedSteps;
  const double wall_us = wall_s * 1e6 / kTimedSteps;
  state.counters["us_per_step"] = cpu_us;
  state.counters["real_time_factor"] = dt_us / cpu_us;
  state.counters["wall_us_per_step"] = wall_us;
  state.counters["wall_real_time_factor"] = dt_us / wall_us;
  state.counters["elements"] = static_cast<double>(scenario.steel.size());
  state.counters["t_start_s"] = t_start_s;
  state.counters["tilt_start_deg"] = tilt_start_deg;
  state.counters["tilt_end_deg"] = sim.load_tilt_rad() * 180.0 / M_PI;
  state.counters["contact_points_per_step"] = static_cast<double>(contact_points) / kTimedSteps;
  state.counters["steel_events"] = SteelEvents(sim, events_before);
}

void RegisterAll() {
  auto add = [](int elements, BroadPhase kind, bool elastic) {
    const std::string name = "RigStep/" + std::to_string(elements) + "/" + BroadPhaseName(kind) +
                             (elastic ? "/elastic" : "/rigid");
    benchmark::RegisterBenchmark(name.c_str(), BM_RigStep, elements, kind, elastic)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  };
  for (bool elastic : {true, false}) {
    for (int elements : kSceneSizes) add(elements, BroadPhase::kOwnQuadTree, elastic);
    add(kNoSteel, BroadPhase::kOwnQuadTree, elastic);
  }
  for (BroadPhase kind : kBroadPhases) {
    if (kind != BroadPhase::kOwnQuadTree) add(kBroadPhaseScene, kind, true);
  }
  auto add_rate = [](bool beside_frame, bool elastic, ClearanceRate rate) {
    static const char* const kRateNames[] = {"", "/clearance_every_step", "/clearance_1hz"};
    const std::string name = std::string(beside_frame ? "BesideFrame" : "RigStep") + "/2682/quadtree" +
                             (elastic ? "/elastic" : "/rigid") + kRateNames[static_cast<int>(rate)];
    benchmark::RegisterBenchmark(name.c_str(), BM_AtClearanceRate, beside_frame, elastic, rate)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  };
  for (bool elastic : {true, false}) add_rate(true, elastic, ClearanceRate::kDefault);
  add_rate(true, true, ClearanceRate::kEveryStep);
  add_rate(true, true, ClearanceRate::kOncePerSecond);
  add_rate(false, true, ClearanceRate::kEveryStep);
  add_rate(false, true, ClearanceRate::kOncePerSecond);
}

}  // namespace
}  // namespace rig::physics

int main(int argc, char** argv) {
  // Our own flag, removed before Google Benchmark sees the arguments.
  const char kFlag[] = "--rig_source_dir=";
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], kFlag, sizeof(kFlag) - 1) == 0) {
      rig::physics::SourceDir() = argv[i] + sizeof(kFlag) - 1;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    rig::physics::RegisterAll();
    for (int elements : rig::physics::kSceneSizes) rig::physics::ScenarioFor(elements);
    rig::physics::ScenarioFor(rig::physics::kNoSteel);
    rig::physics::TailingPlan();
    rig::physics::RateScenario(true, true, rig::physics::ClearanceRate::kDefault);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rig_step_bench: %s\n", e.what());
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
