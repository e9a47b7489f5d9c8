#include "physics/distance.h"

#include <algorithm>
#include <cmath>

namespace rig::physics {
namespace {

using Eigen::Vector3d;

constexpr double kTiny_m2 = 1e-18;  // squared length below which a segment is a point

double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Box in its own frame: segment end points p, q given in box coordinates.
bool EntersBox(const Vector3d& p, const Vector3d& q, const Vector3d& half, double* t_enter) {
  double t0 = 0.0, t1 = 1.0;
  const Vector3d d = q - p;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(p[i]) > half[i]) return false;
      continue;
    }
    double ta = (-half[i] - p[i]) / d[i], tb = (half[i] - p[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  *t_enter = t0;
  return true;
}

// The 12 edges of a box of half extents h in its own frame, visited as f(a, b).
template <typename F>
void ForEachEdge(const Vector3d& h, F&& f) {
  for (int axis = 0; axis < 3; ++axis) {
    const int j = (axis + 1) % 3, k = (axis + 2) % 3;
    for (int sj = -1; sj <= 1; sj += 2) {
      for (int sk = -1; sk <= 1; sk += 2) {
        Vector3d a = Vector3d::Zero();
        a[j] = sj * h[j];
        a[k] = sk * h[k];
        Vector3d b = a;
        a[axis] = -h[axis];
        b[axis] = h[axis];
        f(a, b);
      }
    }
  }
}

// Least distance between the axis-aligned boxes [a_lo, a_hi] and [b_lo, b_hi]: a lower bound of
// the distance between anything inside them.
double AlignedGap(const Vector3d& a_lo, const Vector3d& a_hi, const Vector3d& b_lo, const Vector3d& b_hi) {
  return (a_lo - b_hi).cwiseMax(b_lo - a_hi).cwiseMax(0.0).norm();
}

// SegmentObb with the segment already in the box frame; the result is in the box frame. An edge
// whose bounds are further from the segment's than the best found is not measured.
Closest SegmentBoxLocal(const Vector3d& p, const Vector3d& q, const Vector3d& half, double enough_m = INFINITY) {
  Closest best;
  double t = 0.0;
  // Not even entering the box grown by enough_m on every side: further than enough_m.
  if (std::isfinite(enough_m) && !EntersBox(p, q, half + Vector3d::Constant(enough_m), &t)) {
    best.distance_m = enough_m;
    best.on_first_m = p;
    best.on_second_m = p.cwiseMax(-half).cwiseMin(half);
    return best;
  }
  if (EntersBox(p, q, half, &t)) {
    best.on_first_m = best.on_second_m = p + t * (q - p);
    return best;
  }
  best.distance_m = INFINITY;
  for (const Vector3d& e : {p, q}) {
    const Vector3d c = e.cwiseMax(-half).cwiseMin(half);
    const double d = (e - c).norm();
    if (d < best.distance_m) best = {d, e, c};
  }
  const Vector3d lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  ForEachEdge(half, [&](const Vector3d& a, const Vector3d& b) {
    if (AlignedGap(lo, hi, a.cwiseMin(b), a.cwiseMax(b)) >= best.distance_m) return;
    const Closest c = SegmentSegment({p, q}, {a, b});
    if (c.distance_m < best.distance_m) best = c;
  });
  return best;
}

Closest ToWorld(const Closest& local, const Obb& box) {
  return {local.distance_m, box.center_m + box.axes * local.on_first_m,
          box.center_m + box.axes * local.on_second_m};
}

Closest Swapped(const Closest& c) { return {c.distance_m, c.on_second_m, c.on_first_m}; }

// Moves the axis points of a capsule pair result out to the surfaces.
Closest Inflate(Closest c, double r_first_m, double r_second_m) {
  const Vector3d gap = c.on_second_m - c.on_first_m;
  const double d = gap.norm();
  const double r = r_first_m + r_second_m;
  if (d <= r) {
    // Touching or overlapping: a common point on the line between the axis points.
    const Vector3d mid = d > 0.0 ? c.on_first_m + gap * (r_first_m / r) : c.on_first_m;
    return {0.0, mid, mid};
  }
  const Vector3d u = gap / d;
  return {d - r, c.on_first_m + r_first_m * u, c.on_second_m - r_second_m * u};
}

}  // namespace

Closest SegmentSegment(const Segment& s, const Segment& t) {
  const Vector3d d1 = s.b_m - s.a_m, d2 = t.b_m - t.a_m, r = s.a_m - t.a_m;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double u = 0.0, v = 0.0;
  if (a <= kTiny_m2 && e <= kTiny_m2) {
    // two points
  } else if (a <= kTiny_m2) {
    v = Clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny_m2) {
      u = Clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      u = denom > 1e-12 * a * e ? Clamp01((b * f - c * e) / denom) : 0.0;
      v = (b * u + f) / e;
      if (v < 0.0) {
        v = 0.0;
        u = Clamp01(-c / a);
      } else if (v > 1.0) {
        v = 1.0;
        u = Clamp01((b - c) / a);
      }
    }
  }
  const Vector3d p = s.a_m + u * d1, q = t.a_m + v * d2;
  return {(q - p).norm(), p, q};
}

Closest PointObb(const Vector3d& p_m, const Obb& box) {
  const Vector3d local = box.axes.transpose() * (p_m - box.center_m);
  const Vector3d c = local.cwiseMax(-box.half_m).cwiseMin(box.half_m);
  return {(local - c).norm(), p_m, box.center_m + box.axes * c};
}

Closest SegmentObb(const Segment& s, const Obb& box, double enough_m) {
  const Eigen::Matrix3d to_box = box.axes.transpose();
  const Vector3d p = to_box * (s.a_m - box.center_m), q = to_box * (s.b_m - box.center_m);
  return ToWorld(SegmentBoxLocal(p, q, box.half_m, enough_m), box);
}

double ObbGapLowerBound_m(const Obb& a, const Obb& b) {
  // Separating-axis projections: along a unit axis L, the boxes' centres are |t.L| apart and
  // reach sum |h_i a_i.L| each; the gap between the projections bounds the distance below.
  const Eigen::Matrix3d r = a.axes.transpose() * b.axes;  // b's axes in a's frame
  const Eigen::Matrix3d abs_r = r.cwiseAbs();
  const Vector3d t = a.axes.transpose() * (b.center_m - a.center_m);
  const Vector3d& ha = a.half_m;
  const Vector3d& hb = b.half_m;
  double gap = 0.0;
  for (int i = 0; i < 3; ++i) {
    gap = std::max(gap, std::abs(t[i]) - ha[i] - abs_r.row(i).dot(hb));
    gap = std::max(gap, std::abs(t.dot(r.col(i))) - abs_r.col(i).dot(ha) - hb[i]);
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double norm = std::sqrt(std::max(0.0, 1.0 - r(i, j) * r(i, j)));
      if (norm < 1e-6) continue;  // parallel axes: covered by the face axes
      const double centres = std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j));
      const double reach = ha[i1] * abs_r(i2, j) + ha[i2] * abs_r(i1, j) + hb[j1] * abs_r(i, j2) + hb[j2] * abs_r(i, j1);
      gap = std::max(gap, (centres - reach) / norm);
    }
  }
  return gap;
}

Closest ObbObb(const Obb& a, const Obb& b, double enough_m) {
  Closest best;
  best.distance_m = INFINITY;
  const double lower_m = ObbGapLowerBound_m(a, b);
  if (lower_m >= enough_m) {
    best.distance_m = lower_m;
    best.on_first_m = a.center_m;
    best.on_second_m = b.center_m;
    return best;
  }
  // a's edges in b's frame, then b's edges in a's frame.
  const Eigen::Matrix3d a_in_b = b.axes.transpose() * a.axes;
  const Vector3d a_center_in_b = b.axes.transpose() * (a.center_m - b.center_m);
  ForEachEdge(a.half_m, [&](const Vector3d& e0, const Vector3d& e1) {
    const Vector3d p = a_center_in_b + a_in_b * e0, q = a_center_in_b + a_in_b * e1;
    if (AlignedGap(p.cwiseMin(q), p.cwiseMax(q), -b.half_m, b.half_m) >= best.distance_m) return;
    const Closest c = SegmentBoxLocal(p, q, b.half_m, std::min(best.distance_m, enough_m));
    if (c.distance_m < best.distance_m) best = ToWorld(c, b);
  });
  const Eigen::Matrix3d b_in_a = a_in_b.transpose();
  const Vector3d b_center_in_a = a.axes.transpose() * (b.center_m - a.center_m);
  ForEachEdge(b.half_m, [&](const Vector3d& e0, const Vector3d& e1) {
    const Vector3d p = b_center_in_a + b_in_a * e0, q = b_center_in_a + b_in_a * e1;
    if (AlignedGap(p.cwiseMin(q), p.cwiseMax(q), -a.half_m, a.half_m) >= best.distance_m) return;
    const Closest c = SegmentBoxLocal(p, q, a.half_m, std::min(best.distance_m, enough_m));
    if (c.distance_m < best.distance_m) best = Swapped(ToWorld(c, a));
  });
  return best;
}

Closest CylinderShape(const ConvexShape& cylinder, const ConvexShape& other, double enough_m) {
  const Segment& axis = cylinder.axis;
  const double r = cylinder.radius_m;
  const bool box = other.kind == ConvexShape::Kind::kBox;
  const Closest to_axis = box ? SegmentObb(axis, other.box, enough_m + r) : SegmentSegment(axis, other.axis);
  const double other_r = box ? 0.0 : other.radius_m;
  const Closest capsule = Inflate(to_axis, r, other_r);
  const Vector3d d = axis.b_m - axis.a_m;
  const double length = d.norm();
  const double t = length > 0.0 ? (to_axis.on_first_m - axis.a_m).dot(d) / (length * length) : 0.0;
  constexpr double kEnd = 1e-9;
  if ((t > kEnd && t < 1.0 - kEnd) || capsule.distance_m >= enough_m) return capsule;
  // Beyond an end: the circumscribed prism, as six boxes.
  constexpr int kBoxes = 6;
  const Vector3d u = length > 0.0 ? Vector3d(d / length) : Vector3d::UnitZ();
  const Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  Closest best = capsule;
  for (int k = 0; k < kBoxes; ++k) {
    const double a = k * M_PI / (2 * kBoxes);
    Obb prism;
    prism.center_m = 0.5 * (axis.a_m + axis.b_m);
    prism.axes.col(0) = std::cos(a) * e1 + std::sin(a) * e2;
    prism.axes.col(1) = u.cross(prism.axes.col(0));
    prism.axes.col(2) = u;
    prism.half_m = Vector3d(r, r, 0.5 * length);
    const Closest c = box ? ObbObb(prism, other.box, enough_m)
                          : Inflate(Swapped(SegmentObb(other.axis, prism)), 0.0, other_r);
    if (c.distance_m > best.distance_m) best = c;
    if (best.distance_m >= enough_m) break;
  }
  return best;
}

Closest ShapeDistance(const ConvexShape& first, const ConvexShape& second, double enough_m) {
  using Kind = ConvexShape::Kind;
  if (first.kind == Kind::kCylinder && second.kind == Kind::kCylinder) {
    return Inflate(SegmentSegment(first.axis, second.axis), first.radius_m, second.radius_m);
  }
  if (first.kind == Kind::kCylinder) return CylinderShape(first, second, enough_m);
  if (second.kind == Kind::kCylinder) return Swapped(CylinderShape(second, first, enough_m));
  if (first.kind == Kind::kCapsule && second.kind == Kind::kCapsule) {
    return Inflate(SegmentSegment(first.axis, second.axis), first.radius_m, second.radius_m);
  }
  if (first.kind == Kind::kCapsule) {
    return Inflate(SegmentObb(first.axis, second.box, enough_m + first.radius_m), first.radius_m, 0.0);
  }
  if (second.kind == Kind::kCapsule) {
    return Inflate(Swapped(SegmentObb(second.axis, first.box, enough_m + second.radius_m)), 0.0, second.radius_m);
  }
  return ObbObb(first.box, second.box, enough_m);
}

Bounds ShapeBounds(const ConvexShape& shape) {
  if (shape.kind == ConvexShape::Kind::kCylinder) {
    // The end discs: radius r perpendicular to unit axis u reaches r sqrt(1 - u_i^2) along axis i.
    const Vector3d d = shape.axis.b_m - shape.axis.a_m;
    const Vector3d u = d.norm() > 0.0 ? Vector3d(d.normalized()) : Vector3d::UnitZ();
    const Vector3d reach = shape.radius_m * (Vector3d::Ones() - u.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
    return {shape.axis.a_m.cwiseMin(shape.axis.b_m) - reach, shape.axis.a_m.cwiseMax(shape.axis.b_m) + reach};
  }
  if (shape.kind == ConvexShape::Kind::kCapsule) {
    const Vector3d r = Vector3d::Constant(shape.radius_m);
    return {shape.axis.a_m.cwiseMin(shape.axis.b_m) - r, shape.axis.a_m.cwiseMax(shape.axis.b_m) + r};
  }
  const Vector3d reach = shape.box.axes.cwiseAbs() * shape.box.half_m;
  return {shape.box.center_m - reach, shape.box.center_m + reach};
}

ConvexShape BoundingCapsule(const ConvexShape& shape) {
  if (shape.kind == ConvexShape::Kind::kCapsule) return shape;
  ConvexShape c;
  if (shape.kind == ConvexShape::Kind::kCylinder) {
    // The rim: sqrt(r^2 + 0) from the end centres, so the axis capsule of radius r holds it.
    c.axis = shape.axis;
    c.radius_m = shape.radius_m;
    return c;
  }
  const Obb& b = shape.box;
  int longest = 0;
  b.half_m.maxCoeff(&longest);
  const Vector3d reach = b.axes.col(longest) * b.half_m[longest];
  c.axis = {b.center_m - reach, b.center_m + reach};
  Vector3d across = b.half_m;
  across[longest] = 0.0;
  c.radius_m = across.norm();
  return c;
}

double CapsuleGap_m(const ConvexShape& a, const ConvexShape& b) {
  return std::max(0.0, SegmentSegment(a.axis, b.axis).distance_m - a.radius_m - b.radius_m);
}

double BoundsDistance_m(const Bounds& a, const Bounds& b) { return AlignedGap(a.min_m, a.max_m, b.min_m, b.max_m); }

}  // namespace rig::physics
