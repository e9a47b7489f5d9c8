#include "assessment/weights.h"

#include "config/yaml_reader.h"

namespace rig::assessment {

Weights LoadWeights(const std::string& path) {
  const YAML::Node root = config::LoadYamlFile(path);
  config::MapReader top(root, path, "");
  config::MapReader r = top.Map("assessment");
  Weights w;
  constexpr double kMax = 1e4;
  r.Number("per_clash", &w.per_clash, 0.0, kMax);
  r.Number("per_clash_depth_cm", &w.per_clash_depth_cm, 0.0, kMax);
  r.Number("per_pct_above_90", &w.per_pct_above_90, 0.0, kMax);
  r.Number("per_s_at_or_above_90", &w.per_s_at_or_above_90, 0.0, kMax);
  r.Number("per_lmi_block", &w.per_lmi_block, 0.0, kMax);
  r.Number("per_s_tandem_exceeded", &w.per_s_tandem_exceeded, 0.0, kMax);
  r.Number("per_s_off_chart", &w.per_s_off_chart, 0.0, kMax);
  r.Number("side_load_allowance_pct", &w.side_load_allowance_pct, 0.0, 100.0);
  r.Number("per_pct_side_load", &w.per_pct_side_load, 0.0, kMax);
  r.Number("liftoff_mismatch_allowance_m_s", &w.liftoff_mismatch_allowance_m_s, 0.0, 10.0);
  r.Number("per_cm_s_liftoff_mismatch", &w.per_cm_s_liftoff_mismatch, 0.0, kMax);
  r.Number("slew_mismatch_allowance_deg_s", &w.slew_mismatch_allowance_deg_s, 0.0, 100.0);
  r.Number("per_deg_s_slew_mismatch", &w.per_deg_s_slew_mismatch, 0.0, kMax);
  r.Number("set_down_allowance_m", &w.set_down_allowance_m, 0.0, 10.0);
  r.Number("per_cm_set_down_error", &w.per_cm_set_down_error, 0.0, kMax);
  r.Number("verticality_allowance_deg", &w.verticality_allowance_deg, 0.0, 90.0);
  r.Number("per_deg_off_vertical", &w.per_deg_off_vertical, 0.0, kMax);
  r.Number("tilt_deviation_allowance_deg", &w.tilt_deviation_allowance_deg, 0.0, 90.0);
  r.Number("per_deg_tilt_deviation", &w.per_deg_tilt_deviation, 0.0, kMax);
  r.Number("target_time_s", &w.target_time_s, 1.0, 86400.0);
  r.Number("per_min_over_target", &w.per_min_over_target, 0.0, kMax);
  r.Number("per_unsafe_fault", &w.per_unsafe_fault, 0.0, kMax);
  r.Number("fault_reaction_allowance_s", &w.fault_reaction_allowance_s, 0.0, 3600.0);
  r.Number("per_s_fault_reaction", &w.per_s_fault_reaction, 0.0, kMax);
  r.Number("not_set_down", &w.not_set_down, 0.0, 100.0);
  r.Finish();
  top.Finish();
  return w;
}

}  // namespace rig::assessment
