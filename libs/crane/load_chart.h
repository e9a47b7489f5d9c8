// Rated capacity as a function of working radius, for the configured boom.
#pragma once

#include <vector>

#include "crane/crane_params.h"

namespace rig::crane {

class LoadChart {
 public:
  // Throws std::invalid_argument (text names the offending point index and value) unless there
  // are >= 2 points with strictly increasing radius_m >= 0 and capacity_kg > 0.
  explicit LoadChart(std::vector<LoadChartPoint> points);

  // Linear interpolation between chart points. Radius below the first point: the first point's
  // capacity. Beyond the last point: 0 (not rated).
  double CapacityKg(double radius_m) const;

  double min_radius_m() const { return points_.front().radius_m; }
  double max_radius_m() const { return points_.back().radius_m; }
  const std::vector<LoadChartPoint>& points() const { return points_; }

 private:
  std::vector<LoadChartPoint> points_;
};

}  // namespace rig::crane
