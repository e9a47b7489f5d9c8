#include "assessment/tailing_curve.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "config/yaml_reader.h"

namespace rig::assessment {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

double TailingCurve::TiltAt(double rise) const {
  if (rise <= rise_m.front()) return tilt_deg.front();
  if (rise >= rise_m.back()) return tilt_deg.back();
  const size_t i = static_cast<size_t>(std::upper_bound(rise_m.begin(), rise_m.end(), rise) - rise_m.begin());
  const double f = (rise - rise_m[i - 1]) / (rise_m[i] - rise_m[i - 1]);
  return tilt_deg[i - 1] + f * (tilt_deg[i] - tilt_deg[i - 1]);
}

TailingCurve LoadTailingCurve(const std::string& path) {
  const YAML::Node root = config::LoadYamlFile(path);
  config::MapReader top(root, path, "");
  config::MapReader r = top.Map("tailing_curve");
  TailingCurve c;
  r.String("source", &c.source);
  const YAML::Node points = r.Raw("points");
  if (!points.IsDefined()) throw config::ConfigError(path + ": key 'tailing_curve.points' is required");
  auto fail = [&](const YAML::Node& n, const std::string& rule) {
    throw config::ConfigError(path + ":" + std::to_string(n.Mark().line + 1) + ": key 'tailing_curve.points': " + rule);
  };
  if (!points.IsSequence() || points.size() < 2) fail(points, "expected a list of at least 2 [rise_m, tilt_deg]");
  for (const YAML::Node& p : points) {
    if (!p.IsSequence() || p.size() != 2) fail(p, "each point is [rise_m, tilt_deg]");
    double rise = 0.0, tilt = 0.0;
    try {
      rise = p[0].as<double>();
      tilt = p[1].as<double>();
    } catch (const YAML::Exception&) {
      fail(p, "each point is two numbers [rise_m, tilt_deg]");
    }
    if (!std::isfinite(rise) || !std::isfinite(tilt) || tilt < -10.0 || tilt > 100.0) {
      fail(p, "rise finite, tilt in [-10, 100] deg");
    }
    if (!c.rise_m.empty() && rise <= c.rise_m.back()) fail(p, "rise must increase from point to point");
    c.rise_m.push_back(rise);
    c.tilt_deg.push_back(tilt);
  }
  r.Finish();
  top.Finish();
  return c;
}

bool WriteTailingCurve(const std::string& path, const TailingCurve& c, std::string* error) {
  std::ofstream out(path);
  out << "# The planned tailing curve (libs/assessment/tailing_curve.h): the load's tilt from horizontal\n"
         "# against the main hook's rise above its height at lift-off, both cranes holding the load.\n"
         "tailing_curve:\n  source: \""
      << c.source << "\"\n  points:  # [rise_m, tilt_deg]\n";
  char line[64];
  for (size_t i = 0; i < c.rise_m.size(); ++i) {
    std::snprintf(line, sizeof line, "    - [%.3f, %.2f]\n", c.rise_m[i], c.tilt_deg[i]);
    out << line;
  }
  out.flush();
  if (!out) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool TailingPhase::Update(const physics::Simulation& sim) {
  bool tied = sim.crane_count() > 1;
  for (int c = 0; c < sim.crane_count(); ++c) tied = tied && sim.readings(c).tied_slings > 0;
  if (!tied || sim.load_supported_fraction() > 0.1) return false;
  const double z = sim.readings(0).hook_world_m.z();
  if (!started_) {
    started_ = true;
    z0_m_ = z;
  }
  rise_m_ = z - z0_m_;
  return true;
}

void TailingCurveRecorder::AfterStep(const physics::Simulation& sim) {
  if (!phase_.Update(sim)) return;
  const double rise = phase_.rise_m();
  if (!curve_.rise_m.empty() && rise < curve_.rise_m.back() + step_m_) return;
  curve_.rise_m.push_back(rise);
  curve_.tilt_deg.push_back(sim.load_tilt_rad() * kRadToDeg);
}

}  // namespace rig::assessment
