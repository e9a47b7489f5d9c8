// physics-proc: the one authority of the rig. Headless mode runs a plan as fast as it can:
//   physics-proc --headless --scenario FILE --plan FILE --summary OUT.json
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "config/rig_config.h"
#include "physics-proc/headless.h"
#include "physics/steel_collision.h"

namespace {

void Usage() {
  std::fprintf(stderr,
               "usage: physics-proc --headless --scenario FILE --plan FILE [--summary OUT.json]\n"
               "                    [--broad-phase quadtree|ode-quadtree|hash|simple] [--no-progress]\n"
               "                    [--trace OUT.csv] [--trace-period SECONDS]\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, plan_path, summary_path, trace_path, broad_phase = "quadtree";
  bool headless = false, progress = true;
  double trace_period_s = 0.5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "physics-proc: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      *out = argv[++i];
    };
    if (a == "--headless") headless = true;
    else if (a == "--scenario") value(&scenario_path);
    else if (a == "--plan") value(&plan_path);
    else if (a == "--summary") value(&summary_path);
    else if (a == "--broad-phase") value(&broad_phase);
    else if (a == "--trace") value(&trace_path);
    else if (a == "--trace-period") {
      std::string v;
      value(&v);
      trace_period_s = std::atof(v.c_str());
      if (!(trace_period_s > 0.0)) {
        std::fprintf(stderr, "physics-proc: --trace-period must be > 0 s\n");
        return 2;
      }
    }
    else if (a == "--no-progress") progress = false;
    else if (a == "--help" || a == "-h") {
      Usage();
      return 0;
    } else {
      std::fprintf(stderr, "physics-proc: unknown argument '%s'\n", a.c_str());
      Usage();
      return 2;
    }
  }
  if (!headless || scenario_path.empty() || plan_path.empty()) {
    Usage();
    return 2;
  }
  try {
    const rig::physics::Scenario scenario = rig::config::LoadScenario(scenario_path);
    const rig::physics::Plan plan = rig::config::LoadPlan(plan_path, scenario);
    rig::physics::Simulation sim(scenario, rig::physics::ParseBroadPhase(broad_phase));
    rig::physics_proc::HeadlessOptions options;
    options.progress_bar = progress;
    options.trace_csv = trace_path;
    options.trace_period_s = trace_period_s;
    const nlohmann::json summary = rig::physics_proc::RunHeadless(&sim, plan, options);
    const std::string text = summary.dump(2);
    if (!summary_path.empty()) {
      std::ofstream out(summary_path);
      if (!out) {
        std::fprintf(stderr, "physics-proc: cannot write %s\n", summary_path.c_str());
        return 1;
      }
      out << text << "\n";
    } else {
      std::cout << text << "\n";
    }
    if (summary["exploded"].get<bool>()) {
      std::fprintf(stderr, "physics-proc: %s\n", summary["stop_reason"].get<std::string>().c_str());
      return 3;
    }
    if (!summary["plan"]["completed"].get<bool>()) {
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
