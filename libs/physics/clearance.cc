#include "physics/clearance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/suspension.h"

namespace rig::physics {
namespace {

using Eigen::Vector3d;

constexpr double kFirstMargin_m = 1.0;   // search margin beyond the last step's distance

ConvexShape Box(const Vector3d& center_m, const Eigen::Matrix3d& axes, const Vector3d& half_m) {
  ConvexShape s;
  s.kind = ConvexShape::Kind::kBox;
  s.box = {center_m, axes, half_m};
  return s;
}

ConvexShape Capsule(const Vector3d& a_m, const Vector3d& b_m, double radius_m) {
  ConvexShape s;
  s.kind = ConvexShape::Kind::kCapsule;
  s.axis = {a_m, b_m};
  s.radius_m = radius_m;
  return s;
}

Bounds Merge(const Bounds& a, const Bounds& b) {
  return {a.min_m.cwiseMin(b.min_m), a.max_m.cwiseMax(b.max_m)};
}

const char* KindName(SteelKind kind) {
  switch (kind) {
    case SteelKind::kColumn: return "column";
    case SteelKind::kBeam: return "beam";
    case SteelKind::kBrace: return "brace";
  }
  return "member";
}

}  // namespace

ClearanceMonitor::ClearanceMonitor(const Scenario& scenario, const ClearanceParams& params)
    : scenario_(scenario), params_(params) {
  if (!(params.alarm_m > 0.0 && params.alarm_m <= params.warning_m && params.warning_m <= params.watch_m &&
        std::isfinite(params.watch_m))) {
    throw std::invalid_argument("clearance: need 0 < alarm_m <= warning_m <= watch_m");
  }
  std::vector<Aabb> aabbs;
  aabbs.reserve(scenario.steel.size());
  for (const SteelElement& e : scenario.steel) {
    const double length_m = (e.end_m - e.start_m).norm();
    steel_.push_back(Box(0.5 * (e.start_m + e.end_m), MemberAxes(e),
                         Vector3d(0.5 * length_m, 0.5 * e.width_m, 0.5 * e.depth_m)));
    steel_bounds_.push_back(ShapeBounds(steel_.back()));
    steel_cores_.push_back(BoundingCapsule(steel_.back()));
    aabbs.push_back({steel_bounds_.back().min_m, steel_bounds_.back().max_m});
  }
  if (!aabbs.empty()) tree_ = std::make_unique<QuadTree>(std::move(aabbs));
  candidates_.reserve(steel_.size());
  ranked_.reserve(steel_.size());

  auto add = [&](PartKind kind, int crane, std::string name, int shapes) {
    ClearancePart p;
    p.kind = kind;
    p.crane = crane;
    p.name = std::move(name);
    p.shapes.resize(static_cast<size_t>(shapes));
    p.shape_bounds.resize(static_cast<size_t>(shapes));
    p.shape_cores.resize(static_cast<size_t>(shapes));
    parts_.push_back(std::move(p));
  };
  add(PartKind::kLoad, -1, "load", 1);
  for (size_t i = 0; i < scenario.cranes.size(); ++i) {
    const CraneSetup& c = scenario.cranes[i];
    const int crane = static_cast<int>(i);
    const int rope_links = std::max(1, scenario.sim.rope_pieces) + 1;
    add(PartKind::kHook, crane, c.crane.name + "/hook", 2);
    add(PartKind::kRope, crane, c.crane.name + "/rope", rope_links + static_cast<int>(c.rigging.lugs.size()));
    add(PartKind::kBoom, crane, c.crane.name + "/boom", 1);
  }
  Clearance none;
  none.distance_m = params_.watch_m;
  clearances_.assign(parts_.size(), none);
}

void ClearanceMonitor::PlaceShapes(const Suspension& s, const std::vector<Segment>& boom_lines_m) {
  const LoadParams& load = scenario_.load;
  for (ClearancePart& part : parts_) {
    part.shape_count = 0;
    auto put = [&part](const ConvexShape& shape) {
      part.shapes[static_cast<size_t>(part.shape_count++)] = shape;
    };
    if (part.kind == PartKind::kLoad) {
      const Eigen::Matrix3d r = s.Rotation(s.load());
      const Vector3d center = s.Position_m(s.load()) - r * load.cog_load_m;
      const Vector3d half_axis = 0.5 * load.length_m * r.col(2);
      ConvexShape cylinder = Capsule(center - half_axis, center + half_axis, 0.5 * load.diameter_m);
      cylinder.kind = ConvexShape::Kind::kCylinder;
      put(cylinder);
    } else {
      const int i = part.crane;
      const CraneRig& rig = s.rig(i);
      const CraneSetup& setup = scenario_.cranes[static_cast<size_t>(i)];
      if (part.kind == PartKind::kHook) {
        put(Box(s.Position_m(rig.hook), s.Rotation(rig.hook), 0.5 * setup.rigging.hook_block_size_m));
        if (rig.spreader != nullptr) {
          const double half_section = 0.5 * setup.rigging.spreader_section_m;
          put(Box(s.Position_m(rig.spreader), s.Rotation(rig.spreader),
                  Vector3d(0.5 * setup.rigging.spreader_length_m, half_section, half_section)));
        }
      } else if (part.kind == PartKind::kRope) {
        Vector3d upper = s.Position_m(rig.tip);
        for (dBodyID bead : rig.beads) {
          const Vector3d lower = s.Position_m(bead);
          put(Capsule(upper, lower, setup.rope.radius_m));
          upper = lower;
        }
        const Vector3d hook_top = s.Position_m(rig.hook) + s.Rotation(rig.hook) * Vector3d(0, 0, rig.hook_half_height_m);
        put(Capsule(upper, hook_top, setup.rope.radius_m));
        for (size_t k = 0; k < rig.slings.size(); ++k) {
          if (rig.slings[k].joint == nullptr) continue;
          put(Capsule(s.SlingTopWorld_m(i, static_cast<int>(k)), s.LugWorld_m(rig.lug_index[k]),
                      setup.rigging.sling_radius_m));
        }
      } else {
        const Segment& line = boom_lines_m[static_cast<size_t>(i)];
        put(Capsule(line.a_m, line.b_m, kBoomRadius_m));
      }
    }
    for (int k = 0; k < part.shape_count; ++k) {
      part.shape_bounds[static_cast<size_t>(k)] = ShapeBounds(part.shapes[static_cast<size_t>(k)]);
      part.shape_cores[static_cast<size_t>(k)] = BoundingCapsule(part.shapes[static_cast<size_t>(k)]);
      part.bounds = k == 0 ? part.shape_bounds[0] : Merge(part.bounds, part.shape_bounds[static_cast<size_t>(k)]);
    }
  }
}

Closest ClearanceMonitor::PartToShape(const ClearancePart& part, const ConvexShape& shape, const Bounds& shape_bounds,
                                      const ConvexShape& shape_core, double beat_m) const {
  Closest best;
  best.distance_m = beat_m;
  bool found = false;
  for (int k = 0; k < part.shape_count; ++k) {
    const size_t u = static_cast<size_t>(k);
    if (BoundsDistance_m(part.shape_bounds[u], shape_bounds) >= best.distance_m) continue;
    if (CapsuleGap_m(part.shape_cores[u], shape_core) >= best.distance_m) continue;
    const Closest c = ShapeDistance(part.shapes[u], shape, best.distance_m);
    if (c.distance_m < best.distance_m) {
      best = c;
      found = true;
    }
  }
  if (!found) best.distance_m = INFINITY;
  return best;
}

void ClearanceMonitor::MeasureSteel(int index, Clearance* best) {
  if (!tree_) return;
  const ClearancePart& part = parts_[static_cast<size_t>(index)];
  const double watch = params_.watch_m;
  const Clearance& last = clearances_[static_cast<size_t>(index)];
  double margin = std::min(watch, last.distance_m + kFirstMargin_m);
  // Last step's nearest member first: the distance changes little from step to step, so every
  // other candidate is then rejected by its bounds, and the first query can be that tight.
  if (last.obstacle == ObstacleKind::kSteel) {
    const size_t m = static_cast<size_t>(last.obstacle_id);
    const Closest c = PartToShape(part, steel_[m], steel_bounds_[m], steel_cores_[m], best->distance_m);
    if (c.distance_m < best->distance_m) {
      *best = {c.distance_m, ObstacleKind::kSteel, last.obstacle_id, c.on_first_m, c.on_second_m, 0};
      margin = best->distance_m;
    }
  }
  bool searched = false;  // an earlier query of this step covered `previous`
  Aabb previous;
  while (true) {
    const Aabb query{part.bounds.min_m - Vector3d::Constant(margin), part.bounds.max_m + Vector3d::Constant(margin)};
    candidates_.clear();
    tree_->Query(query, &candidates_);
    // Nearest bounds first: once a member's bounds are further than the best found, so are the
    // rest, and the exact distance is computed for a few members only.
    ranked_.clear();
    for (int id : candidates_) {
      // Measured by the earlier query already (the same overlap test the tree made then).
      if (searched && tree_->box(id).Overlaps(previous)) continue;
      const Bounds& b = steel_bounds_[static_cast<size_t>(id)];
      const double lower_m = BoundsDistance_m(part.bounds, b);
      if (lower_m < best->distance_m) ranked_.emplace_back(lower_m, id);
    }
    std::sort(ranked_.begin(), ranked_.end());
    for (const auto& [lower_m, id] : ranked_) {
      if (lower_m >= best->distance_m) break;
      const size_t m = static_cast<size_t>(id);
      const Closest c = PartToShape(part, steel_[m], steel_bounds_[m], steel_cores_[m], best->distance_m);
      if (c.distance_m < best->distance_m) {
        *best = {c.distance_m, ObstacleKind::kSteel, id, c.on_first_m, c.on_second_m, 0};
      }
    }
    // Every member closer than the margin was a candidate: the best is final once inside it.
    if (best->distance_m <= margin || margin >= watch) return;
    searched = true;
    previous = query;
    margin = std::min(watch, std::max(2.0 * margin, kFirstMargin_m));
  }
}

void ClearanceMonitor::MeasurePart(int index, int other, Clearance* best) const {
  const ClearancePart& part = parts_[static_cast<size_t>(index)];
  const ClearancePart& obstacle = parts_[static_cast<size_t>(other)];
  if (BoundsDistance_m(part.bounds, obstacle.bounds) >= best->distance_m) return;
  for (int k = 0; k < obstacle.shape_count; ++k) {
    const size_t u = static_cast<size_t>(k);
    const Closest c = PartToShape(part, obstacle.shapes[u], obstacle.shape_bounds[u], obstacle.shape_cores[u],
                                  best->distance_m);
    if (c.distance_m < best->distance_m) {
      *best = {c.distance_m, ObstacleKind::kCranePart, other, c.on_first_m, c.on_second_m, 0};
    }
  }
}

void ClearanceMonitor::Update(const Suspension& suspension, const std::vector<Segment>& boom_lines_m) {
  PlaceShapes(suspension, boom_lines_m);
  for (size_t p = 0; p < parts_.size(); ++p) {
    Clearance best;
    best.distance_m = params_.watch_m;
    MeasureSteel(static_cast<int>(p), &best);
    const ClearancePart& part = parts_[p];
    for (size_t q = 0; q < parts_.size(); ++q) {
      const ClearancePart& other = parts_[q];
      // The other crane's hook, rope and boom; for the load, every boom.
      const bool obstacle = part.kind == PartKind::kLoad ? other.kind == PartKind::kBoom
                                                         : other.crane >= 0 && other.crane != part.crane;
      if (obstacle) MeasurePart(static_cast<int>(p), static_cast<int>(q), &best);
    }
    if (best.obstacle != ObstacleKind::kNone) {
      best.level = best.distance_m <= params_.alarm_m ? 2 : best.distance_m <= params_.warning_m ? 1 : 0;
    }
    clearances_[p] = best;
  }
}

std::string ClearanceMonitor::ObstacleName(const Clearance& c) const {
  if (c.obstacle == ObstacleKind::kSteel) {
    const SteelElement& e = scenario_.steel[static_cast<size_t>(c.obstacle_id)];
    return "steel/" + std::to_string(e.id) + " (" + KindName(e.kind) + ")";
  }
  if (c.obstacle == ObstacleKind::kCranePart) return parts_[static_cast<size_t>(c.obstacle_id)].name;
  return "";
}

}  // namespace rig::physics
