// Closed-form least distances between the convex shapes of the clearance monitor: segments,
// capsules (a segment swept by a radius) and oriented boxes. Pure Eigen, no ODE (ODE has no
// distance query, only contact generation).
//
// Method: segment-segment by the clamped normal equations of the two lines (both parameters
// clamped to [0, 1], the other re-solved after each clamp). A segment against a box: zero when
// the segment enters the box (slab test), otherwise the least of its two end points against
// the box (clamped to the box) and of the segment against the box's 12 edges. That is exact:
// an interior point of the segment can be closest only to an edge, or to a face the segment runs
// parallel to, and then an end point or an edge crossing gives the same distance. A box against
// a box: the least over each box's 12 edges against the other box, by the same argument (a
// vertex is an end of an edge; two intersecting boxes always have an edge of one in the other).
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace rig::physics {

struct Segment {
  Eigen::Vector3d a_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_m = Eigen::Vector3d::Zero();
};

// Oriented box: world centre, rotation whose columns are the box axes in the world frame, half
// extents along those axes (m, >= 0).
struct Obb {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_m = Eigen::Vector3d::Zero();
};

// The least distance between two sets and a pair of points that realises it (world, m). Zero
// distance: the sets touch or overlap (the points are then a common point).
struct Closest {
  double distance_m = 0.0;
  Eigen::Vector3d on_first_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_second_m = Eigen::Vector3d::Zero();
};

Closest SegmentSegment(const Segment& s, const Segment& t);
Closest PointObb(const Eigen::Vector3d& p_m, const Obb& box);
// enough_m: as for ObbObb.
Closest SegmentObb(const Segment& s, const Obb& box, double enough_m = INFINITY);
// enough_m: as for CylinderShape below; a result >= enough_m may be the separating-axis bound
// (its points are then the centres).
Closest ObbObb(const Obb& a, const Obb& b, double enough_m = INFINITY);
// A lower bound of the distance between two boxes from the 15 separating axes (0 if none
// separates them); cheap, and exact when the nearest features are two faces.
double ObbGapLowerBound_m(const Obb& a, const Obb& b);

// A convex shape of a part: a capsule (radius 0: a segment, a == b: a sphere), a box, or a
// flat-ended cylinder (the load).
struct ConvexShape {
  enum class Kind : int8_t { kCapsule, kBox, kCylinder };
  Kind kind = Kind::kCapsule;
  Segment axis;           // kCapsule, kCylinder: end centre to end centre
  double radius_m = 0.0;  // kCapsule, kCylinder
  Obb box;                // kBox
};

// A cylinder against a box or a capsule. Exact when the point of the cylinder's axis closest to
// the other shape lies between its ends (the closest point is then on the shell, where the
// cylinder and the capsule of its axis agree). Beyond an end: the larger of two lower bounds,
// that capsule's distance and the distance to the circumscribed 24-sided prism (six boxes turned
// 15 degrees apart about the axis, each holding the cylinder); never more than the true
// distance, and short of it by at most (radius + distance) (1 - cos 7.5 deg), 0.86 %.
// enough_m: a caller that only wants to know whether the distance is below it may stop there
// (the result is then some value >= enough_m).
Closest CylinderShape(const ConvexShape& cylinder, const ConvexShape& other, double enough_m = INFINITY);

// Surface-to-surface distance (>= 0) and the surface points, for any pair of shapes (two
// cylinders: the capsules of their axes, a lower bound).
Closest ShapeDistance(const ConvexShape& first, const ConvexShape& second, double enough_m = INFINITY);

// World-axis bounds of a shape and the least distance between two such bounds (a lower bound
// of the shapes' distance, 0 when the bounds overlap).
struct Bounds {
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
};
Bounds ShapeBounds(const ConvexShape& shape);

// A capsule holding the shape (itself for a capsule; a box's or cylinder's longest axis with the
// radius that reaches its corners or rim): the capsules' distance bounds the shapes' below, at
// the cost of one segment-segment distance.
ConvexShape BoundingCapsule(const ConvexShape& shape);
double CapsuleGap_m(const ConvexShape& a, const ConvexShape& b);
double BoundsDistance_m(const Bounds& a, const Bounds& b);

}  // namespace rig::physics
