// Rated capacity vs working radius (load_chart.h).
#include "crane/load_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace rig::crane {
namespace {

[[noreturn]] void ThrowBadPoint(size_t index, const char* field, double value, const char* rule) {
  std::ostringstream text;
  text.precision(std::numeric_limits<double>::max_digits10 - 2);
  text << "load chart point " << index << ": " << field << " = " << value << " " << rule;
  throw std::invalid_argument(text.str());
}

}  // namespace

LoadChart::LoadChart(std::vector<LoadChartPoint> points) : points_(std::move(points)) {
  if (points_.size() < 2) {
    throw std::invalid_argument("load chart needs at least 2 points, got " +
                                std::to_string(points_.size()));
  }
  for (size_t i = 0; i < points_.size(); ++i) {
    const LoadChartPoint& point = points_[i];
    if (!std::isfinite(point.radius_m) || point.radius_m < 0.0) {
      ThrowBadPoint(i, "radius_m", point.radius_m, "must be finite and >= 0");
    }
    if (i > 0 && !(point.radius_m > points_[i - 1].radius_m)) {
      std::ostringstream rule;
      rule.precision(std::numeric_limits<double>::max_digits10 - 2);
      rule << "must be greater than point " << i - 1 << "'s radius_m = " << points_[i - 1].radius_m
           << " (strictly increasing)";
      ThrowBadPoint(i, "radius_m", point.radius_m, rule.str().c_str());
    }
    if (!std::isfinite(point.capacity_kg) || !(point.capacity_kg > 0.0)) {
      ThrowBadPoint(i, "capacity_kg", point.capacity_kg, "must be finite and > 0");
    }
  }
}

double LoadChart::CapacityKg(double radius_m) const {
  // NaN or beyond the chart: not rated, so a caller computing a percentage sees overload.
  if (!(radius_m <= points_.back().radius_m)) return 0.0;
  if (radius_m <= points_.front().radius_m) return points_.front().capacity_kg;
  const auto upper =
      std::upper_bound(points_.begin(), points_.end(), radius_m,
                       [](double r, const LoadChartPoint& p) { return r < p.radius_m; });
  if (upper == points_.end()) return points_.back().capacity_kg;  // radius == last radius
  const LoadChartPoint& hi = *upper;
  const LoadChartPoint& lo = *(upper - 1);
  const double s = (radius_m - lo.radius_m) / (hi.radius_m - lo.radius_m);
  return lo.capacity_kg + s * (hi.capacity_kg - lo.capacity_kg);
}

}  // namespace rig::crane
