// The clearance monitor's closed-form distances against brute-force references that share no
// code with them: a point against a segment by projection, and dense sampling of one shape's
// surface (or axis) against the other. Each reference errs only by its sample spacing, which
// the tolerance states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "physics/distance.h"

namespace rig::physics {
namespace {

using Eigen::Vector3d;

class Random {
 public:
  explicit Random(uint32_t seed) : engine_(seed) {}
  double Real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  Vector3d Point(double half) { return {Real(-half, half), Real(-half, half), Real(-half, half)}; }
  Obb Box(double spread) {
    Obb b;
    b.center_m = Point(spread);
    b.axes = Eigen::Quaterniond(Eigen::Vector4d(Real(-1, 1), Real(-1, 1), Real(-1, 1), Real(-1, 1)).normalized())
                 .toRotationMatrix();
    b.half_m = {Real(0.05, 2.0), Real(0.05, 2.0), Real(0.05, 6.0)};
    return b;
  }

 private:
  std::mt19937 engine_;
};

// Reference: a point against a segment, by projection onto its line, clamped.
double PointSegment(const Vector3d& p, const Segment& s) {
  const Vector3d d = s.b_m - s.a_m;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - s.a_m).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (s.a_m + t * d)).norm();
}

// Reference: a point against a box, by the per-axis excess over the half extents.
double PointBoxReference(const Vector3d& p, const Obb& b) {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double x = std::abs(b.axes.col(i).dot(p - b.center_m)) - b.half_m[i];
    if (x > 0) sum += x * x;
  }
  return std::sqrt(sum);
}

// Points on the surface of `b`, n x n per face, and the spacing of that grid's longest cell.
std::vector<Vector3d> SurfaceGrid(const Obb& b, int n, double* cell_m) {
  std::vector<Vector3d> out;
  *cell_m = 2.0 * b.half_m.maxCoeff() / (n - 1);
  for (int axis = 0; axis < 3; ++axis) {
    const int j = (axis + 1) % 3, k = (axis + 2) % 3;
    for (int side = -1; side <= 1; side += 2) {
      for (int u = 0; u < n; ++u) {
        for (int v = 0; v < n; ++v) {
          Vector3d local;
          local[axis] = side * b.half_m[axis];
          local[j] = b.half_m[j] * (2.0 * u / (n - 1) - 1.0);
          local[k] = b.half_m[k] * (2.0 * v / (n - 1) - 1.0);
          out.push_back(b.center_m + b.axes * local);
        }
      }
    }
  }
  return out;
}

Closest Swapped(const Closest& c) { return {c.distance_m, c.on_second_m, c.on_first_m}; }

// The returned points realise the returned distance.
void ExpectConsistent(const Closest& c) {
  EXPECT_NEAR((c.on_first_m - c.on_second_m).norm(), c.distance_m, 1e-9);
}

TEST(DistanceTest, SegmentSegmentMatchesSampledProjectionWithinTheSampleSpacing) {
  Random rnd(11);
  constexpr int kSamples = 20001;
  for (int trial = 0; trial < 300; ++trial) {
    Segment s{rnd.Point(5), rnd.Point(5)}, t{rnd.Point(5), rnd.Point(5)};
    if (trial % 10 == 1) t = {s.a_m + Vector3d(0, 0.3, 0.2), s.b_m + Vector3d(0, 0.3, 0.2)};  // parallel
    if (trial % 10 == 2) t = {s.a_m + 0.3 * (s.b_m - s.a_m), s.b_m + 2.0 * (s.b_m - s.a_m)};     // collinear, overlapping
    if (trial % 10 == 3) t.b_m = t.a_m;                                                           // a point
    const Closest c = SegmentSegment(s, t);
    ExpectConsistent(c);
    double reference = INFINITY;
    for (int i = 0; i < kSamples; ++i) {
      const double u = static_cast<double>(i) / (kSamples - 1);
      reference = std::min(reference, PointSegment(s.a_m + u * (s.b_m - s.a_m), t));
    }
    const double spacing = (s.b_m - s.a_m).norm() / (kSamples - 1);
    EXPECT_LE(c.distance_m, reference + 1e-9) << "trial " << trial;
    EXPECT_GE(c.distance_m, reference - spacing - 1e-9) << "trial " << trial;
    EXPECT_NEAR(PointSegment(c.on_first_m, s), 0.0, 1e-9);
    EXPECT_NEAR(PointSegment(c.on_second_m, t), 0.0, 1e-9);
  }
}

TEST(DistanceTest, PointObbMatchesPerAxisExcessWithin1e9m) {
  Random rnd(12);
  for (int trial = 0; trial < 2000; ++trial) {
    const Obb b = rnd.Box(3);
    const Vector3d p = rnd.Point(8);
    const Closest c = PointObb(p, b);
    ExpectConsistent(c);
    EXPECT_NEAR(c.distance_m, PointBoxReference(p, b), 1e-9);
    EXPECT_NEAR(PointBoxReference(c.on_second_m, b), 0.0, 1e-9) << "closest point not on the box";
  }
}

TEST(DistanceTest, SegmentObbMatchesSampledSegmentWithinTheSampleSpacing) {
  Random rnd(13);
  constexpr int kSamples = 8001;
  int touching = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Obb b = rnd.Box(3);
    Segment s{rnd.Point(9), rnd.Point(9)};
    if (trial % 8 == 1) s.b_m = s.a_m + 0.01 * (s.b_m - s.a_m);  // short
    if (trial % 8 == 2) s = {b.center_m + b.axes * Vector3d(b.half_m.x() + 0.5, -4, 0),
                             b.center_m + b.axes * Vector3d(b.half_m.x() + 0.5, 4, 0)};  // parallel to a face
    const Closest c = SegmentObb(s, b);
    ExpectConsistent(c);
    double reference = INFINITY;
    for (int i = 0; i < kSamples; ++i) {
      const double u = static_cast<double>(i) / (kSamples - 1);
      reference = std::min(reference, PointBoxReference(s.a_m + u * (s.b_m - s.a_m), b));
    }
    const double spacing = (s.b_m - s.a_m).norm() / (kSamples - 1);
    EXPECT_LE(c.distance_m, reference + 1e-9) << "trial " << trial;
    EXPECT_GE(c.distance_m, reference - spacing - 1e-9) << "trial " << trial;
    EXPECT_NEAR(PointSegment(c.on_first_m, s), 0.0, 1e-9);
    EXPECT_NEAR(PointBoxReference(c.on_second_m, b), 0.0, 1e-9);
    touching += c.distance_m == 0.0;
  }
  EXPECT_GT(touching, 20) << "the trials must include segments that enter the box";
}

TEST(DistanceTest, ObbObbMatchesSampledSurfacesWithinHalfACellDiagonal) {
  Random rnd(14);
  int touching = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Obb a = rnd.Box(4), b = rnd.Box(4);
    const Closest c = ObbObb(a, b);
    ExpectConsistent(c);
    double cell_a = 0.0, cell_b = 0.0, reference = INFINITY;
    for (const Vector3d& p : SurfaceGrid(a, 61, &cell_a)) reference = std::min(reference, PointBoxReference(p, b));
    for (const Vector3d& p : SurfaceGrid(b, 61, &cell_b)) reference = std::min(reference, PointBoxReference(p, a));
    const double slack = 0.5 * std::sqrt(2.0) * std::max(cell_a, cell_b);
    EXPECT_LE(c.distance_m, reference + 1e-9) << "trial " << trial;
    EXPECT_GE(c.distance_m, reference - slack - 1e-9) << "trial " << trial;
    EXPECT_NEAR(PointBoxReference(c.on_first_m, a), 0.0, 1e-9);
    EXPECT_NEAR(PointBoxReference(c.on_second_m, b), 0.0, 1e-9);
    touching += c.distance_m == 0.0;
    EXPECT_LE(ObbGapLowerBound_m(a, b), c.distance_m + 1e-9) << "the separating-axis bound must stay below";
  }
  EXPECT_GT(touching, 5) << "the trials must include overlapping boxes";
  // One box inside the other: overlap, though no edge of the outer one meets the inner.
  Obb outer, inner;
  outer.half_m = {3, 3, 3};
  inner.half_m = {0.5, 0.5, 0.5};
  EXPECT_EQ(ObbObb(outer, inner).distance_m, 0.0);
  EXPECT_EQ(ObbObb(inner, outer).distance_m, 0.0);
}

TEST(DistanceTest, CapsuleShapesAreTheAxisDistanceLessTheRadiiWithin1e9m) {
  Random rnd(15);
  for (int trial = 0; trial < 500; ++trial) {
    ConvexShape cap1, cap2, box;
    cap1.axis = {rnd.Point(5), rnd.Point(5)};
    cap1.radius_m = rnd.Real(0.0, 0.8);
    cap2.axis = {rnd.Point(5), rnd.Point(5)};
    cap2.radius_m = rnd.Real(0.0, 0.8);
    box.kind = ConvexShape::Kind::kBox;
    box.box = rnd.Box(3);
    const double axes = SegmentSegment(cap1.axis, cap2.axis).distance_m;
    const Closest cc = ShapeDistance(cap1, cap2);
    EXPECT_NEAR(cc.distance_m, std::max(0.0, axes - cap1.radius_m - cap2.radius_m), 1e-9);
    ExpectConsistent(cc);
    if (cc.distance_m > 0) {
      EXPECT_NEAR(PointSegment(cc.on_first_m, cap1.axis), cap1.radius_m, 1e-9);
    }
    const Closest cb = ShapeDistance(cap1, box), bc = ShapeDistance(box, cap1);
    EXPECT_NEAR(cb.distance_m, std::max(0.0, SegmentObb(cap1.axis, box.box).distance_m - cap1.radius_m), 1e-9);
    EXPECT_EQ(cb.distance_m, bc.distance_m);
    EXPECT_NEAR(PointBoxReference(cb.on_second_m, box.box), 0.0, 1e-9);
    // Bounds never exceed the distance they bound.
    EXPECT_LE(BoundsDistance_m(ShapeBounds(cap1), ShapeBounds(box)), cb.distance_m + 1e-12);
    EXPECT_LE(BoundsDistance_m(ShapeBounds(cap1), ShapeBounds(cap2)), cc.distance_m + 1e-12);
  }
}

// The load's cylinder against boxes and capsules, against its surface sampled (shell and both end
// discs). Beside the shell exact; off the ends a lower bound at most 0.86 % of (radius +
// distance) short. Both within the sample spacing.
TEST(DistanceTest, CylinderIsALowerBoundWithin0p86PercentOfRadiusPlusDistance) {
  Random rnd(16);
  int exact = 0, bounded = 0;
  for (int trial = 0; trial < 150; ++trial) {
    ConvexShape cyl;
    cyl.kind = ConvexShape::Kind::kCylinder;
    cyl.axis = {rnd.Point(3), rnd.Point(3)};
    cyl.radius_m = rnd.Real(0.3, 2.5);
    ConvexShape other;
    if (trial % 2 == 0) {
      other.kind = ConvexShape::Kind::kBox;
      other.box = rnd.Box(7);
    } else {
      other.axis = {rnd.Point(8), rnd.Point(8)};
      other.radius_m = rnd.Real(0.0, 0.7);
    }
    auto to_other = [&](const Vector3d& p) {
      return other.kind == ConvexShape::Kind::kBox ? PointBoxReference(p, other.box)
                                                   : std::max(0.0, PointSegment(p, other.axis) - other.radius_m);
    };
    const Vector3d d = cyl.axis.b_m - cyl.axis.a_m;
    const Vector3d u = d.normalized(), e1 = u.unitOrthogonal(), e2 = u.cross(e1);
    constexpr int kAround = 360, kAlong = 200, kRings = 40;
    double reference = INFINITY;
    for (int i = 0; i < kAround; ++i) {
      const double a = 2 * M_PI * i / kAround;
      const Vector3d radial = std::cos(a) * e1 + std::sin(a) * e2;
      for (int j = 0; j <= kAlong; ++j) {
        reference = std::min(reference, to_other(cyl.axis.a_m + d * (double(j) / kAlong) + cyl.radius_m * radial));
      }
      for (int j = 0; j < kRings; ++j) {
        const double rho = cyl.radius_m * j / kRings;
        reference = std::min({reference, to_other(cyl.axis.a_m + rho * radial), to_other(cyl.axis.b_m + rho * radial)});
      }
    }
    const double spacing = std::max({d.norm() / kAlong, 2 * M_PI * cyl.radius_m / kAround, cyl.radius_m / kRings});
    const Closest c = ShapeDistance(cyl, other);
    ExpectConsistent(c);
    EXPECT_EQ(c.distance_m, Swapped(ShapeDistance(other, cyl)).distance_m);
    if (reference <= spacing) continue;  // touching: the sampling cannot tell
    EXPECT_LE(c.distance_m, reference + 1e-9) << "trial " << trial;
    EXPECT_GE(c.distance_m, reference - 0.0086 * (cyl.radius_m + reference) - spacing) << "trial " << trial;
    if (std::abs(c.distance_m - reference) <= spacing) ++exact; else ++bounded;
  }
  EXPECT_GT(exact, 50);
  std::printf("%d cases exact within the sample spacing, %d lower bounds\n", exact, bounded);
}

}  // namespace
}  // namespace rig::physics
