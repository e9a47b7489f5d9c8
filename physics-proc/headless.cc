#include "physics-proc/headless.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "assessment/summary_precision.h"
#include "physics/contact.h"

namespace rig::physics_proc {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

void DrawProgress(double sim_s, double end_s, double wall_s, double tilt_deg) {
  const int width = 40;
  const double f = std::clamp(sim_s / std::max(end_s, 1e-9), 0.0, 1.0);
  const int filled = static_cast<int>(f * width);
  std::fprintf(stderr, "\r[%.*s%*s] sim %7.1f s  wall %6.1f s  x%5.1f  tilt %5.1f deg", filled,
               "########################################", width - filled, "", sim_s, wall_s,
               wall_s > 0 ? sim_s / wall_s : 0.0, tilt_deg);
  std::fflush(stderr);
}

// 2 -> "2", 0.5 -> "0.5".
std::string FormatSeconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

}  // namespace

void Track(const physics::Simulation& sim, LiftTracker* track) {
  ++track->steps;
  track->assessor.AfterStep(sim);
  track->max_tilt_deg = std::max(track->max_tilt_deg, sim.load_tilt_rad() * kRadToDeg);
  double total = 0.0;
  for (int i = 0; i < sim.crane_count(); ++i) total += sim.readings(i).hook_load_n;
  if (sim.readings(0).tied_slings > 0 && total > 0.9 * sim.load_weight_n()) {
    track->min_clearance_lifted_m = std::min(track->min_clearance_lifted_m, sim.load_clearance_m());
  }
  // The main crane's share of the load itself: its slings' vertical pull on the load over all
  // cranes' (the hook blocks, spreader and rope are not the load), while the cranes share it:
  // every crane's slings hold at least 2 % of its weight (a slack or released tail shares nothing).
  if (sim.crane_count() < 2) return;
  double up_main_n = 0.0, up_all_n = 0.0;
  for (int i = 0; i < sim.crane_count(); ++i) {
    double up_n = 0.0;
    for (int s = 0; s < sim.readings(i).tied_slings; ++s) up_n += sim.suspension().SlingForceOnLoad_n(i, s).z();
    if (up_n < 0.02 * sim.load_weight_n()) return;
    up_all_n += up_n;
    if (i == 0) up_main_n = up_n;
  }
  if (up_all_n > 0.9 * sim.load_weight_n()) {
    track->peak_share_main = std::max(track->peak_share_main, up_main_n / up_all_n);
  }
}

// Each part's least clearance over the run: how close, to what, where and when.
nlohmann::json ClearanceSummary(const physics::Simulation& sim) {
  const physics::ClearanceMonitor& monitor = sim.clearance();
  nlohmann::json out;
  out["watch_m"] = monitor.params().watch_m;
  out["warning_m"] = monitor.params().warning_m;
  out["alarm_m"] = monitor.params().alarm_m;
  nlohmann::json parts = nlohmann::json::array();
  for (size_t p = 0; p < monitor.parts().size(); ++p) {
    const physics::ClearanceRecord& r = sim.clearance_least()[p];
    nlohmann::json c;
    c["part"] = monitor.parts()[p].name;
    if (r.least.obstacle == physics::ObstacleKind::kNone) {
      c["least_m"] = nullptr;
      c["nearest"] = "nothing within watch_m";
    } else {
      c["least_m"] = r.least.distance_m;
      c["nearest"] = monitor.ObstacleName(r.least);
      c["time_s"] = r.time_s;
      c["point_part_m"] = {r.least.on_part_m.x(), r.least.on_part_m.y(), r.least.on_part_m.z()};
      c["point_nearest_m"] = {r.least.on_obstacle_m.x(), r.least.on_obstacle_m.y(), r.least.on_obstacle_m.z()};
    }
    parts.push_back(c);
  }
  out["parts"] = parts;
  return out;
}

nlohmann::json SessionSummary(const physics::Simulation& sim, const LiftTracker& track, double wall_s,
                              const assessment::Weights& weights) {
  nlohmann::json j;
  j["scenario"] = sim.scenario().name;
  j["scenario_file"] = sim.scenario().source_file;
  j["scene_file"] = sim.scenario().scene_file;
  j["steel_elements"] = sim.scenario().steel.size();
  j["dt_s"] = sim.dt_s();
  j["sim_time_s"] = sim.time_s();
  j["steps"] = sim.step_count();
  j["wall_time_s"] = wall_s;
  j["real_time_factor"] = wall_s > 0 ? sim.time_s() / wall_s : 0.0;
  j["exploded"] = sim.stopped();
  j["stop_reason"] = sim.stop_reason().empty() ? nlohmann::json(nullptr) : nlohmann::json(sim.stop_reason());
  j["max_joint_error_m"] = sim.max_joint_error_m();
  j["state_hash"] = physics::Simulation::HashHex(sim.StateHash());
  j["collisions"] = sim.clash_count();

  nlohmann::json load;
  load["final_tilt_deg"] = sim.load_tilt_rad() * kRadToDeg;
  load["max_tilt_deg"] = track.max_tilt_deg;
  load["set_down_error_m"] = sim.set_down_error_m();
  load["final_clearance_m"] = sim.load_clearance_m();
  load["min_clearance_while_lifted_m"] = track.min_clearance_lifted_m < 1e8 ? track.min_clearance_lifted_m : -1.0;
  load["peak_main_share"] = track.peak_share_main;
  load["peak_main_share_basis"] =
      "main crane's slings' vertical pull on the load over both cranes', while each holds >= 2 % and together >= 90 % of "
      "its weight";
  const Eigen::Vector3d b = sim.load_bottom_center_world_m();
  load["final_bottom_center_m"] = {b.x(), b.y(), b.z()};
  j["load"] = load;

  j["clearances"] = ClearanceSummary(sim);

  nlohmann::json cranes = nlohmann::json::array();
  for (int i = 0; i < sim.crane_count(); ++i) {
    const physics::CraneStats& s = sim.stats(i);
    const physics::CraneReadings& r = sim.readings(i);
    nlohmann::json c;
    c["name"] = sim.scenario().cranes[i].crane.name;
    // Two peaks of the hook load: the dynamic one of the raw rope tension (snatches and braking
    // included) and the quasi-static one of the filtered reading that the LMI judged. The legacy
    // max_hook_load_kN / max_capacity_pct keep their meaning: the raw peak, the published
    // percentage (1e9 while not rated).
    const crane::CraneParams& params = sim.scenario().cranes[i].crane;
    const double to_t = 1.0 / (sim.scenario().sim.gravity_m_s2 * 1000.0);
    c["max_hook_load_kN"] = s.max_hook_load_n / 1000.0;
    c["max_hook_load_t"] = s.max_hook_load_n * to_t;
    c["max_hook_load_time_s"] = s.max_hook_load_time_s;
    c["max_capacity_pct"] = s.max_capacity_pct;
    c["lmi_reading"] = params.lmi_filter_window_s > 0.0 ? "filtered: mean rope tension at the tip over the last " +
                                                              FormatSeconds(params.lmi_filter_window_s) + " s"
                                                        : std::string("raw: rope tension at the tip of each step");
    c["dynamic_peak"] = {{"hook_load_kN", s.max_hook_load_n / 1000.0},
                         {"hook_load_t", s.max_hook_load_n * to_t},
                         {"time_s", s.max_hook_load_time_s},
                         {"capacity_pct", s.max_rated_capacity_pct}};
    c["quasi_static_peak"] = {{"hook_load_kN", s.max_filtered_hook_load_n / 1000.0},
                              {"hook_load_t", s.max_filtered_hook_load_n * to_t},
                              {"time_s", s.max_filtered_hook_load_time_s},
                              {"capacity_pct", s.max_filtered_capacity_pct}};
    c["lmi_blocked_s"] = s.lmi_blocked_s;
    c["lmi_block_switches"] = s.lmi_block_switches;
    c["lmi_first_block_s"] = s.lmi_first_block_s < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(s.lmi_first_block_s);
    c["lmi_not_rated_s"] = s.lmi_not_rated_s;
    c["lmi_warning_s"] = s.lmi_warning_s;
    c["tandem_exceeded_s"] = s.tandem_exceeded_s;
    c["max_cable_angle_deg"] = s.max_cable_angle_rad * kRadToDeg;
    c["working_radius_range_m"] = {s.min_working_radius_m, s.max_working_radius_m};
    c["travel_distance_m"] = s.travel_distance_m;
    c["released_at_s"] = s.released_at_s >= 0.0 ? nlohmann::json(s.released_at_s) : nlohmann::json(nullptr);  // null: never
    c["final_tied_slings"] = r.tied_slings;
    // Where the crane started and ended, operator units: what a session did with it.
    auto joints = [](const std::array<double, crane::kAxisCount>& q) {
      return nlohmann::json{{"travel_m", q[crane::kTravel]},
                            {"slew_deg", q[crane::kSlew] * kRadToDeg},
                            {"boom_angle_deg", 90.0 - q[crane::kLuff] * kRadToDeg},
                            {"rope_length_m", q[crane::kHoist]}};
    };
    c["initial_joints"] = joints(sim.scenario().cranes[i].initial_joints);
    // The axis limits the session ran with (m/s, m/s^2 for travel and hoist; deg/s, deg/s^2 for
    // slew and luff), so that a record can be judged without the scenario file.
    nlohmann::json axes;
    for (int a = 0; a < crane::kAxisCount; ++a) {
      const crane::AxisLimits& l = sim.scenario().cranes[i].crane.axes[a];
      const bool angle = a == crane::kSlew || a == crane::kLuff;
      const double k = angle ? kRadToDeg : 1.0;
      axes[crane::AxisName(a)] = angle ? nlohmann::json{{"max_speed_deg_s", l.max_speed * k},
                                                        {"max_accel_deg_s2", l.max_accel * k}}
                                       : nlohmann::json{{"max_speed_m_s", l.max_speed}, {"max_accel_m_s2", l.max_accel}};
    }
    c["axes"] = axes;
    c["final_joints"] = joints(sim.control(i).joints.position);
    c["final_hook_load_kN"] = r.hook_load_n / 1000.0;
    c["final_hook_load_t"] = r.hook_load_n * to_t;
    c["final_filtered_hook_load_kN"] = r.lmi.filtered_hook_load_n / 1000.0;
    c["final_filtered_hook_load_t"] = r.lmi.filtered_hook_load_n * to_t;
    c["rejected_commands"] = sim.control(i).command_stats.non_finite + sim.control(i).command_stats.clamped;
    cranes.push_back(c);
  }
  j["cranes"] = cranes;

  nlohmann::json events = nlohmann::json::array();
  const auto names = sim.crane_names();
  for (const physics::CollisionEvent& e : sim.events()) {
    if (!e.clash) continue;
    if (events.size() >= 100) break;
    events.push_back({{"time_s", e.time_s},
                      {"a", physics::DescribeGeom(e.a, names)},
                      {"b", physics::DescribeGeom(e.b, names)},
                      {"position_m", {e.position_m.x(), e.position_m.y(), e.position_m.z()}},
                      {"depth_m", e.depth_m}});
  }
  j["collision_events"] = events;
  const assessment::Figures figures = track.assessor.Now(sim);
  j["assessment"] = assessment::ToJson(figures, weights);
  return j;
}

nlohmann::json RunHeadless(physics::Simulation* sim, const physics::Plan& plan, const HeadlessOptions& options) {
  physics::PlanRunner runner(plan, *sim);
  const bool bar = options.progress_bar && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  LiftTracker track;
  track.assessor.set_planned_curve(options.tailing_curve);
  assessment::TailingCurveRecorder recorder;
  FILE* trace = options.trace_csv.empty() ? nullptr : std::fopen(options.trace_csv.c_str(), "w");
  const int64_t trace_every = std::max<int64_t>(1, std::llround(options.trace_period_s / sim->dt_s()));
  if (trace) {
    std::fprintf(trace, "time_s,tilt_deg,clearance_m,cog_x_m,cog_y_m,cog_z_m");
    for (const auto& name : sim->crane_names()) {
      for (const char* col :
           {"hook_load_kN", "capacity_pct", "lmi_state", "cable_angle_deg", "travel_m", "slew_deg", "boom_angle_deg",
            "rope_m", "radius_m", "slings", "filtered_hook_load_kN", "filtered_capacity_pct"}) {
        std::fprintf(trace, ",%s_%s", name.c_str(), col);
      }
    }
    std::fprintf(trace, ",clashes,max_joint_error_m\n");
  }
  bool timed_out = false;
  while (runner.Update(sim)) {
    if (!sim->Step()) break;
    Track(*sim, &track);
    if (!options.write_tailing_curve.empty()) recorder.AfterStep(*sim);
    const double tilt = sim->load_tilt_rad() * kRadToDeg;
    if (trace && track.steps % trace_every == 0) {
      const Eigen::Vector3d cog = sim->load_cog_world_m();
      std::fprintf(trace, "%.3f,%.3f,%.4f,%.4f,%.4f,%.4f", sim->time_s(), tilt, sim->load_clearance_m(), cog.x(),
                   cog.y(), cog.z());
      for (int i = 0; i < sim->crane_count(); ++i) {
        const auto& r = sim->readings(i);
        const auto& q = sim->control(i).joints.position;
        std::fprintf(trace, ",%.3f,%.2f,%d,%.3f,%.4f,%.3f,%.3f,%.4f,%.3f,%d", r.hook_load_n / 1000, r.lmi.capacity_pct,
                     static_cast<int>(r.lmi.state), r.cable_angle_rad * kRadToDeg, q[0], q[1] * kRadToDeg,
                     r.boom.boom_angle_rad * kRadToDeg, q[3], r.boom.working_radius_m, r.tied_slings);
        std::fprintf(trace, ",%.3f,%.2f", r.lmi.filtered_hook_load_n / 1000, r.lmi.filtered_capacity_pct);
      }
      std::fprintf(trace, ",%lld,%.3e\n", static_cast<long long>(sim->clash_count()), sim->max_joint_error_m());
    }
    if ((track.steps & 4095) == 0) {
      const double w = wall();
      if (bar) DrawProgress(sim->time_s(), plan.end_time_s, w, tilt);
      if (w > options.max_wall_time_s) {
        timed_out = true;
        break;
      }
    }
  }
  const double wall_s = wall();
  if (trace) std::fclose(trace);
  if (bar) std::fprintf(stderr, "\n");

  nlohmann::json j = SessionSummary(*sim, track, wall_s, options.weights);
  j["wall_time_limit_hit"] = timed_out;
  if (!options.write_tailing_curve.empty()) {
    assessment::TailingCurve curve = recorder.curve();
    curve.source = plan.name;
    std::string error;
    j["tailing_curve_points"] = curve.rise_m.size();
    if (curve.empty()) {
      j["tailing_curve_error"] = "the load never hung from both cranes: no curve";
    } else if (!WriteTailingCurve(options.write_tailing_curve, curve, &error)) {
      j["tailing_curve_error"] = error;
    }
  }

  nlohmann::json p;
  p["name"] = plan.name;
  p["file"] = plan.source_file;
  p["steps_total"] = plan.steps.size();
  p["steps_done"] = runner.next_step();
  p["completed"] = !runner.failed() && runner.next_step() == plan.steps.size();
  p["failure"] = runner.failure();
  p["log"] = runner.log();
  j["plan"] = p;

  return j;
}

std::string SummaryText(const nlohmann::json& summary) {
  nlohmann::json rounded = summary;
  assessment::RoundForPeople(&rounded);
  return rounded.dump(2);
}

}  // namespace rig::physics_proc
