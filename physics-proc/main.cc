// physics-proc: the one authority of the rig.
//   physics-proc --headless --scenario FILE --plan FILE [--summary OUT.json] ...
//       runs a plan as fast as it can and summarises the lift;
//   physics-proc --scenario FILE --roster ROSTER --key KEY [--lcm-url URL] [--watchdog-ms 500] ...
//       serves the real-time rig over LCM: consoles drive, renderers and loggers listen; every
//       message in and out is signed (the session's roster and physics' own key; rig-keys);
//   physics-proc --resimulate SESSION.lcmlog --scenario FILE --roster ROSTER
//       re-runs a recorded session from its input journal and reports the first divergence.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "assessment/weights.h"
#include "config/rig_config.h"
#include "physics-proc/headless.h"
#include "physics-proc/realtime.h"
#include "physics-proc/resimulate.h"
#include "physics/steel_collision.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

void Usage() {
  std::fprintf(stderr,
               "usage: physics-proc --headless --scenario FILE --plan FILE [--summary OUT.json]\n"
               "                    [--broad-phase quadtree|ode-quadtree|hash|simple] [--no-progress]\n"
               "                    [--trace OUT.csv] [--trace-period SECONDS] [--write-tailing-curve OUT.yaml]\n"
               "       physics-proc --scenario FILE --roster ROSTER.yaml --key PHYSICS.key [--lcm-url URL]\n"
               "                    [--watchdog-ms MS] [--watchdog-sim-ms MS] [--duration-s S]\n"
               "                    [--end-after-set-down-s S] [--time-scale X] [--summary OUT.json]\n"
               "                    [--snapshot-every-s S] (automatic snapshots, sim time; 0 = none; default 10)\n"
               "       either mode: [--assessment-weights FILE.yaml] (configs/assessment.yaml; default: its values)\n"
               "                    [--tailing-curve FILE.yaml] (the planned curve the tilt is assessed against)\n"
               "       physics-proc --resimulate SESSION_FOLDER|SESSION.lcmlog [--scenario FILE] [--roster ROSTER.yaml]\n"
               "                    [--summary OUT.json] (scenario and roster from the folder's session.json)\n"
               "                    [--from S --plan FILE] (a what-if: re-run to sim S, then FILE's plan, headless;\n"
               "                    its steps' at_s are session times; the usual summary, exit as --headless)\n"
               "                    re-runs the recorded input journal, compares every recorded world state;\n"
               "                    exit 0 identical, 6 diverged (the first divergence is printed)\n");
}

bool ParsePositive(const std::string& flag, const std::string& text, double* out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v >= 0.0) || v > 1e7) {
    std::fprintf(stderr, "physics-proc: %s must be a number >= 0, got '%s'\n", flag.c_str(), text.c_str());
    return false;
  }
  *out = v;
  return true;
}

bool WriteSummary(const std::string& path, const std::string& text) {
  // Checked to the end: a full disk must not leave a silent 0-byte summary.
  std::ofstream out(path);
  out << text << "\n";
  out.close();
  if (!out) {
    std::fprintf(stderr, "physics-proc: cannot write the summary %s (disk full or not writable)\n", path.c_str());
    return false;
  }
  return true;
}

struct ResimulateArgs {
  std::string scenario, log, roster, summary, broad_phase, plan;
  bool progress = false;
  double from_s = -1.0;  // with plan: continue from here with it (a what-if)
  rig::physics_proc::HeadlessOptions what_if;  // weights and curve of the continuation's assessment
};

// After a re-run identical up to from_s: the plan from there, headless; the usual summary with
// the re-run's report in it.
int ContinueWithPlan(const ResimulateArgs& a, const rig::physics::Scenario& scenario, rig::physics::Simulation* sim,
                     const nlohmann::json& rerun) {
  const rig::physics::Plan plan = rig::config::LoadPlan(a.plan, scenario);
  std::printf("physics-proc: the session re-ran identically to sim %.3f s; from there: plan %s (%s)\n", sim->time_s(),
              plan.name.c_str(), a.plan.c_str());
  nlohmann::json j = rig::physics_proc::RunHeadless(sim, plan, a.what_if);
  j["what_if"] = {{"continued_from_s", rerun["stopped_at_s"]}, {"plan_file", a.plan}, {"resimulation", rerun}};
  if (!a.summary.empty() && !WriteSummary(a.summary, rig::physics_proc::SummaryText(j))) return 1;
  std::printf("physics-proc: what-if ended at sim %.3f s: %s; set-down error %.3f m; assessment of the continuation "
              "%.1f/100; state hash %s\n",
              j["sim_time_s"].get<double>(), j["plan"]["completed"].get<bool>() ? "plan completed" : "plan did not complete",
              j["load"]["set_down_error_m"].get<double>(), j["assessment"]["score"].get<double>(),
              j["state_hash"].get<std::string>().c_str());
  return j["plan"]["completed"].get<bool>() ? 0 : 4;
}

int Resimulate(const ResimulateArgs& a) {
  try {
    std::string log_path, scenario_file = a.scenario, roster_file = a.roster;
    rig::physics_proc::ResolveSession(a.log, &log_path, &scenario_file, &roster_file);
    const rig::physics::Scenario scenario = rig::config::LoadScenario(scenario_file);
    rig::physics::Simulation sim(scenario, rig::physics::ParseBroadPhase(a.broad_phase));  // as the live run's
    rig::physics_proc::ResimulateOptions options;
    options.log_path = log_path;
    options.roster_path = roster_file;
    options.progress = a.progress && isatty(2);
    options.from_s = a.from_s;
    const nlohmann::json j = rig::physics_proc::Resimulate(&sim, options);
    if (j["identical"].get<bool>() && !a.plan.empty()) return ContinueWithPlan(a, scenario, &sim, j);
    if (!a.summary.empty() && !WriteSummary(a.summary, rig::physics_proc::SummaryText(j))) return 1;
    if (j["identical"].get<bool>()) {
      std::printf("physics-proc: identical: %lld world states compared, %lld inputs applied, sim %.3f s, final state "
                  "hash %s\n",
                  j["compared_world_states"].get<long long>(), j["inputs_applied"].get<long long>(),
                  j["sim_time_s"].get<double>(), j["state_hash"].get<std::string>().c_str());
      return 0;
    }
    const nlohmann::json& d = j["first_divergence"];
    std::printf("physics-proc: diverged at sim %.3f s (step %lld, epoch %d): %s (body %d, by %.3g m)\n",
                d["sim_time_s"].get<double>(), d["step"].get<long long>(), d["epoch"].get<int>(),
                d["what"].get<std::string>().c_str(), d["body_id"].get<int>(), d["by_m"].get<double>());
    return 6;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "physics-proc: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, plan_path, summary_path, trace_path, broad_phase = "quadtree", lcm_url, roster_path,
      key_path, resimulate_path, weights_path, curve_path, write_curve_path;
  bool headless = false, progress = true;
  double trace_period_s = 0.5, watchdog_ms = 500, watchdog_sim_ms = 1000, duration_s = 0, end_after_s = -1,
         time_scale = 1, snapshot_every_s = 10, from_s = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "physics-proc: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      *out = argv[++i];
    };
    auto number = [&](double* out) {
      std::string v;
      value(&v);
      if (!ParsePositive(a, v, out)) std::exit(2);
    };
    if (a == "--headless") headless = true;
    else if (a == "--scenario") value(&scenario_path);
    else if (a == "--plan") value(&plan_path);
    else if (a == "--summary") value(&summary_path);
    else if (a == "--broad-phase") value(&broad_phase);
    else if (a == "--trace") value(&trace_path);
    else if (a == "--trace-period") number(&trace_period_s);
    else if (a == "--no-progress") progress = false;
    else if (a == "--lcm-url") value(&lcm_url);
    else if (a == "--roster") value(&roster_path);
    else if (a == "--key") value(&key_path);
    else if (a == "--watchdog-ms") number(&watchdog_ms);
    else if (a == "--watchdog-sim-ms") number(&watchdog_sim_ms);
    else if (a == "--duration-s") number(&duration_s);
    else if (a == "--time-scale") number(&time_scale);
    else if (a == "--end-after-set-down-s") number(&end_after_s);
    else if (a == "--snapshot-every-s") number(&snapshot_every_s);
    else if (a == "--resimulate") value(&resimulate_path);
    else if (a == "--from") number(&from_s);
    else if (a == "--assessment-weights") value(&weights_path);
    else if (a == "--tailing-curve") value(&curve_path);
    else if (a == "--write-tailing-curve") value(&write_curve_path);
    else if (a == "--help" || a == "-h") {
      Usage();
      return 0;
    } else {
      std::fprintf(stderr, "physics-proc: unknown argument '%s'\n", a.c_str());
      Usage();
      return 2;
    }
  }
  if (!resimulate_path.empty()) {
    if ((from_s >= 0.0) != !plan_path.empty()) {
      std::fprintf(stderr, "physics-proc: --from S and --plan FILE go together (a what-if from sim time S)\n");
      return 2;
    }
    ResimulateArgs r{scenario_path, resimulate_path, roster_path, summary_path, broad_phase, plan_path, progress, from_s,
                     {}};
    try {
      if (!weights_path.empty()) r.what_if.weights = rig::assessment::LoadWeights(weights_path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "physics-proc: %s\n", e.what());
      return 2;
    }
    r.what_if.progress_bar = progress;
    return Resimulate(r);
  }
  if (scenario_path.empty() || (headless && plan_path.empty())) {
    Usage();
    return 2;
  }
  if (!headless && (roster_path.empty() || key_path.empty())) {
    std::fprintf(stderr,
                 "physics-proc: the real-time service needs --roster and --key (make a session with rig-keys "
                 "new-session; the launcher does it for you)\n");
    return 2;
  }
  if (headless && trace_period_s <= 0.0) {
    std::fprintf(stderr, "physics-proc: --trace-period must be > 0 s\n");
    return 2;
  }
  try {
    const rig::physics::Scenario scenario = rig::config::LoadScenario(scenario_path);
    const rig::assessment::Weights weights =
        weights_path.empty() ? rig::assessment::Weights{} : rig::assessment::LoadWeights(weights_path);
    const rig::assessment::TailingCurve curve =
        curve_path.empty() ? rig::assessment::TailingCurve{} : rig::assessment::LoadTailingCurve(curve_path);
    rig::physics::Simulation sim(scenario, rig::physics::ParseBroadPhase(broad_phase));
    nlohmann::json summary;
    if (headless) {
      const rig::physics::Plan plan = rig::config::LoadPlan(plan_path, scenario);
      rig::physics_proc::HeadlessOptions options;
      options.progress_bar = progress;
      options.trace_csv = trace_path;
      options.trace_period_s = trace_period_s;
      options.weights = weights;
      options.tailing_curve = curve.empty() ? nullptr : &curve;
      options.write_tailing_curve = write_curve_path;
      summary = rig::physics_proc::RunHeadless(&sim, plan, options);
      if (summary.contains("tailing_curve_error")) {
        std::fprintf(stderr, "physics-proc: --write-tailing-curve %s: %s\n", write_curve_path.c_str(),
                     summary["tailing_curve_error"].get<std::string>().c_str());
        return 1;
      }
    } else {
      std::signal(SIGINT, OnSignal);
      std::signal(SIGTERM, OnSignal);
      rig::physics_proc::RealtimeOptions options;
      options.lcm_url = lcm_url;
      options.identity = rig::transport::LoadSessionIdentity(roster_path, key_path);
      options.links.watchdog_s = watchdog_ms / 1000.0;
      options.links.watchdog_sim_s = watchdog_sim_ms / 1000.0;
      options.duration_s = duration_s;
      if (time_scale < 0.01 || time_scale > 100) {
        std::fprintf(stderr, "physics-proc: --time-scale must be in [0.01, 100]\n");
        return 2;
      }
      options.time_scale = time_scale;
      options.end_after_set_down_s = end_after_s;
      options.snapshots.auto_every_s = snapshot_every_s;
      options.weights = weights;
      options.tailing_curve = curve.empty() ? nullptr : &curve;
      summary = rig::physics_proc::RunRealtime(&sim, options, &g_stop);
    }
    const std::string text = rig::physics_proc::SummaryText(summary);  // rounded for people
    if (!summary_path.empty()) {
      if (!WriteSummary(summary_path, text)) return 1;
    } else if (headless) {
      std::cout << text << "\n";
    }
    if (summary["exploded"].get<bool>()) {
      std::fprintf(stderr, "physics-proc: %s\n", summary["stop_reason"].get<std::string>().c_str());
      return 3;
    }
    if (!headless && summary["end_reason"].get<std::string>().rfind("stopped: recording failed", 0) == 0) {
      std::fprintf(stderr, "physics-proc: the session was stopped: its recording failed\n");
      return 5;
    }
    if (headless && !summary["plan"]["completed"].get<bool>()) {
      std::fprintf(stderr, "physics-proc: plan did not complete: %s\n",
                   summary["plan"]["failure"].get<std::string>().c_str());
      return 4;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "physics-proc: %s\n", e.what());
    return 1;
  }
}
