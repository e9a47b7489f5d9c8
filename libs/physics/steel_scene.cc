#include "physics/steel_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rig::physics {
namespace {

// Limits chosen so that SteelFrameCapacity always fits an int:
// (1001 * 1001 + 2 * 1000 * 1001) * 500 = 1.5e9 < 2^31.
constexpr int kMaxBays = 1000;
constexpr int kMaxStoreys = 500;

[[noreturn]] void ThrowField(const std::string& field, const std::string& value,
                             const std::string& allowed) {
  throw std::invalid_argument("SteelFrameParams." + field + " = " + value + ": " + allowed);
}

std::string ToString(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void CheckCount(const char* field, int value, int max_value) {
  if (value < 1 || value > max_value) {
    ThrowField(field, std::to_string(value),
               "must be an integer in [1, " + std::to_string(max_value) + "]");
  }
}

void CheckLength(const std::string& field, double value_m) {
  if (!std::isfinite(value_m) || value_m <= 0.0) {
    ThrowField(field, ToString(value_m), "must be a finite length > 0 m");
  }
}

// Validates everything except element_count against the capacity.
void CheckGrid(const SteelFrameParams& params) {
  CheckCount("bays_x", params.bays_x, kMaxBays);
  CheckCount("bays_y", params.bays_y, kMaxBays);
  CheckCount("storeys", params.storeys, kMaxStoreys);
  CheckLength("bay_x_m", params.bay_x_m);
  CheckLength("bay_y_m", params.bay_y_m);
  CheckLength("storey_height_m", params.storey_height_m);
  CheckLength("column.depth_m", params.column.depth_m);
  CheckLength("column.width_m", params.column.width_m);
  CheckLength("beam.depth_m", params.beam.depth_m);
  CheckLength("beam.width_m", params.beam.width_m);
  if (!params.origin_m.allFinite()) {
    ThrowField("origin_m",
               "[" + ToString(params.origin_m.x()) + ", " + ToString(params.origin_m.y()) + ", " +
                   ToString(params.origin_m.z()) + "]",
               "every coordinate must be finite (m)");
  }
}

int64_t MembersPerStorey(const SteelFrameParams& params) {
  const int64_t nx = params.bays_x;
  const int64_t ny = params.bays_y;
  const int64_t columns = (nx + 1) * (ny + 1);
  const int64_t beams_x = nx * (ny + 1);
  const int64_t beams_y = ny * (nx + 1);
  return columns + beams_x + beams_y;
}

}  // namespace

int SteelFrameCapacity(const SteelFrameParams& params) {
  CheckGrid(params);
  return static_cast<int>(MembersPerStorey(params) * params.storeys);
}

std::vector<SteelElement> GenerateSteelFrame(const SteelFrameParams& params) {
  const int capacity = SteelFrameCapacity(params);
  if (params.element_count < 0 || params.element_count > capacity) {
    ThrowField("element_count", std::to_string(params.element_count),
               "must be in [0, " + std::to_string(capacity) + "] for a " +
                   std::to_string(params.bays_x) + " x " + std::to_string(params.bays_y) +
                   " bay, " + std::to_string(params.storeys) +
                   " storey grid (0 = the whole frame)");
  }
  const int count = params.element_count == 0 ? capacity : params.element_count;

  std::vector<SteelElement> elements;
  elements.reserve(static_cast<size_t>(count));
  // Appends one member unless the frame is already erected up to element_count. Returns
  // false once it is, so that the loops below can stop early.
  auto add = [&](SteelKind kind, const Eigen::Vector3d& start_m, const Eigen::Vector3d& end_m,
                 const SteelSection& section) {
    if (static_cast<int>(elements.size()) >= count) return false;
    SteelElement element;
    element.id = static_cast<int>(elements.size());
    element.kind = kind;
    element.start_m = start_m;
    element.end_m = end_m;
    element.depth_m = section.depth_m;
    element.width_m = section.width_m;
    elements.push_back(element);
    return true;
  };
  auto node = [&](int i, int j, double z_m) {
    return Eigen::Vector3d(params.origin_m.x() + i * params.bay_x_m,
                           params.origin_m.y() + j * params.bay_y_m, params.origin_m.z() + z_m);
  };

  for (int storey = 0; storey < params.storeys; ++storey) {
    const double base_m = storey * params.storey_height_m;
    const double top_m = base_m + params.storey_height_m;
    // Beams hang from the storey top: top flange flush with the column tops, so the axis
    // sits half a section depth below. (Rejected: axis at the storey top, which would put
    // half of every beam into the storey above.)
    const double beam_axis_m = top_m - 0.5 * params.beam.depth_m;

    for (int j = 0; j <= params.bays_y; ++j) {
      for (int i = 0; i <= params.bays_x; ++i) {
        if (!add(SteelKind::kColumn, node(i, j, base_m), node(i, j, top_m), params.column)) {
          return elements;
        }
      }
    }
    for (int j = 0; j <= params.bays_y; ++j) {
      for (int i = 0; i < params.bays_x; ++i) {
        if (!add(SteelKind::kBeam, node(i, j, beam_axis_m), node(i + 1, j, beam_axis_m),
                 params.beam)) {
          return elements;
        }
      }
    }
    for (int i = 0; i <= params.bays_x; ++i) {
      for (int j = 0; j < params.bays_y; ++j) {
        if (!add(SteelKind::kBeam, node(i, j, beam_axis_m), node(i, j + 1, beam_axis_m),
                 params.beam)) {
          return elements;
        }
      }
    }
  }
  return elements;
}

Eigen::Matrix3d MemberAxes(const SteelElement& element) {
  const Eigen::Vector3d u = (element.end_m - element.start_m).normalized();
  const Eigen::Vector3d reference =
      std::abs(u.z()) > 1.0 - 1e-9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d d = (reference - reference.dot(u) * u).normalized();
  Eigen::Matrix3d axes;
  axes.col(0) = u;
  axes.col(1) = d.cross(u);  // so that u x w = d: (u, w, d) is right-handed
  axes.col(2) = d;
  return axes;
}

Aabb ElementAabb(const SteelElement& element) {
  // The section is a depth x width rectangle perpendicular to the axis; its roll about the
  // axis is a convention of whoever builds the geometry (steel_collision.cc picks one). So
  // bound it for every roll: the rectangle fits in a disc of radius half its diagonal, and a
  // disc perpendicular to unit axis u reaches r * sqrt(1 - u_i^2) along world axis i.
  // (Rejected: the exact box for one roll convention, which would tie this function to the
  // collision code's choice and silently go wrong if either changed.)
  const Eigen::Vector3d axis = element.end_m - element.start_m;
  const double length_m = axis.norm();
  const double radius_m = 0.5 * std::hypot(element.depth_m, element.width_m);
  Eigen::Vector3d reach_m = Eigen::Vector3d::Constant(radius_m);
  if (length_m > 0.0) {
    const Eigen::Vector3d u = axis / length_m;
    for (int i = 0; i < 3; ++i) {
      reach_m[i] = radius_m * std::sqrt(std::max(0.0, 1.0 - u[i] * u[i]));
    }
  }
  Aabb box;
  box.min_m = element.start_m.cwiseMin(element.end_m) - reach_m;
  box.max_m = element.start_m.cwiseMax(element.end_m) + reach_m;
  return box;
}

}  // namespace rig::physics
