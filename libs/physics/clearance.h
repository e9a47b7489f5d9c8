// Clearances (paper section 8's collision warnings, as distances): every clearance.period_s
// (100 Hz by default; every step if asked), the least distance from each moving part to the steel frame and to the other crane, with the pair of
// points that realises it.
//
// Parts, per crane: its hook (hook block and spreader bar, boxes), its rope (every rope link and
// tied sling, capsules of the rope's and slings' radii) and its boom (one capsule foot pin ->
// tip, the collision capsules' radius); and the load. Targets: every steel member (its box, the
// collision model's), and the other crane's hook, rope and boom. The load is measured to the
// steel and to both booms (it hangs from the ropes and hooks, so those are not obstacles to it).
//
// The load is its cylinder: exact where the nearest point is on the shell; beyond an end a lower
// bound, never more than the true clearance and at most 0.86 % of (radius + clearance) short of
// it (distance.h, CylinderShape). Everything else is exact.
//
// Cost: steel candidates come from a quadtree over the members (the paper's broad phase), queried
// with the part's bounds grown by the last step's distance + 1 m and grown again until the
// nearest member found lies inside the searched margin (or the margin reaches watch_m); a member
// whose bounds are further than the best found is not measured. Nothing is allocated per step.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "physics/distance.h"
#include "physics/quadtree.h"
#include "physics/scenario.h"

namespace rig::physics {

class Suspension;

enum class PartKind : int8_t { kLoad = 0, kHook = 1, kRope = 2, kBoom = 3 };
enum class ObstacleKind : int8_t { kNone = 0, kSteel = 1, kCranePart = 2 };

struct Clearance {
  double distance_m = 0.0;  // least surface distance; watch_m when nothing is within watch_m
  ObstacleKind obstacle = ObstacleKind::kNone;
  int obstacle_id = -1;     // kSteel: member id; kCranePart: index into ClearanceMonitor::parts()
  Eigen::Vector3d on_part_m = Eigen::Vector3d::Zero();      // world
  Eigen::Vector3d on_obstacle_m = Eigen::Vector3d::Zero();  // world
  int8_t level = 0;         // 0 clear, 1 within warning_m, 2 within alarm_m
};

// The least clearance of one part over a run (part of SimState).
struct ClearanceRecord {
  Clearance least;          // distance_m = watch_m and obstacle kNone if nothing came within
  double time_s = -1.0;     // when, -1 if never within watch_m
};

struct ClearancePart {
  PartKind kind = PartKind::kLoad;
  int crane = -1;           // -1 for the load
  std::string name;         // "load", "main/hook", "main/rope", "main/boom"
  std::vector<ConvexShape> shapes;  // this step's shapes in [0, shape_count) (sized once)
  std::vector<Bounds> shape_bounds;
  std::vector<ConvexShape> shape_cores;  // BoundingCapsule of each shape
  int shape_count = 0;
  Bounds bounds;            // of the shapes
};

class ClearanceMonitor {
 public:
  // Throws std::invalid_argument for thresholds outside 0 < alarm_m <= warning_m <= watch_m.
  ClearanceMonitor(const Scenario& scenario, const ClearanceParams& params);

  // Reads the suspension's bodies and the booms' lines, measures every part, fills clearances().
  void Update(const Suspension& suspension, const std::vector<Segment>& boom_lines_m);

  const std::vector<ClearancePart>& parts() const { return parts_; }
  const std::vector<Clearance>& clearances() const { return clearances_; }  // per part
  const ClearanceParams& params() const { return params_; }
  // "steel/1234 (column)", "tail/boom", or "" for none.
  std::string ObstacleName(const Clearance& c) const;

 private:
  void PlaceShapes(const Suspension& suspension, const std::vector<Segment>& boom_lines_m);
  void MeasureSteel(int part, Clearance* best);
  void MeasurePart(int part, int other, Clearance* best) const;
  Closest PartToShape(const ClearancePart& part, const ConvexShape& shape, const Bounds& shape_bounds,
                      const ConvexShape& shape_core, double beat_m) const;

  const Scenario& scenario_;
  ClearanceParams params_;
  std::vector<ConvexShape> steel_;  // a box per member, id = index
  std::vector<Bounds> steel_bounds_;
  std::vector<ConvexShape> steel_cores_;  // BoundingCapsule of each member
  std::unique_ptr<QuadTree> tree_;  // over the members; null without steel
  std::vector<ClearancePart> parts_;
  std::vector<Clearance> clearances_;
  std::vector<int> candidates_;     // quadtree scratch, reserved to the member count
  std::vector<std::pair<double, int>> ranked_;  // candidates by their bounds' distance, likewise
};

}  // namespace rig::physics
