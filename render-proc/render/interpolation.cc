#include "render/interpolation.h"

#include <algorithm>
#include <cmath>

namespace rig::render {
namespace {

constexpr int64_t kDefaultStateInterval_us = 16667;  // 60 Hz world_state
// Bounds for a measured interval: a paused or stalled sim must not freeze the sampling point
// far in the past, and two states with nearly the same time must not make it jump.
constexpr int64_t kMinStateInterval_us = 1000;
constexpr int64_t kMaxStateInterval_us = 200000;

bool Finite3(const double v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
bool Finite3(const float v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// Body positions beyond this are not from a sane simulation; drop them rather than let one
// blow up the camera or the depth range. Metres from the site origin.
constexpr double kMaxCoordinate_m = 1.0e5;

// cos(1e-3 rad): closer than this, Slerp uses normalised lerp.
constexpr double kNlerpCosThreshold = 0.9999995;

// int8_t message fields are small signed numbers (-1 = none), not characters.
int AsInt(int8_t value) { return value; }  // NOLINT(bugprone-signed-char-misuse)

bool InRange(const Eigen::Vector3d& p) { return p.cwiseAbs().maxCoeff() < kMaxCoordinate_m; }

}  // namespace

const CraneView* RenderState::FindCrane(int crane_index) const {
  for (const CraneView& crane : cranes) {
    if (crane.crane_index == crane_index) {
      return &crane;
    }
  }
  return nullptr;
}

void ToRenderState(const crane_msgs::lcmt_world_state& message, RenderState* state, ConversionStats* stats) {
  state->utime = message.utime;
  state->cranes.clear();
  for (const auto& c : message.cranes) {
    if (!Finite3(c.base_world_m) || !Finite3(c.boom_tip_world_m) || !Finite3(c.hook_world_m) ||
        !std::isfinite(c.heading_rad) || !std::isfinite(c.slew_rad)) {
      if (stats) {
        ++stats->dropped_cranes;
      }
      continue;
    }
    CraneView view;
    view.crane_index = AsInt(c.crane_index);
    view.name = c.name;
    view.base_world_m = Eigen::Vector3d(c.base_world_m[0], c.base_world_m[1], c.base_world_m[2]);
    view.heading_rad = c.heading_rad;
    view.slew_rad = c.slew_rad;
    view.boom_tip_world_m = Eigen::Vector3d(c.boom_tip_world_m[0], c.boom_tip_world_m[1], c.boom_tip_world_m[2]);
    view.hook_world_m = Eigen::Vector3d(c.hook_world_m[0], c.hook_world_m[1], c.hook_world_m[2]);
    view.lmi_state = AsInt(c.lmi_state);
    view.rigging_attached = AsInt(c.rigging_attached);
    if (!InRange(view.base_world_m) || !InRange(view.boom_tip_world_m) || !InRange(view.hook_world_m)) {
      if (stats) {
        ++stats->dropped_cranes;
      }
      continue;
    }
    state->cranes.push_back(std::move(view));
  }
  state->bodies.clear();
  for (const auto& b : message.bodies) {
    const float* q = b.quaternion_wxyz;
    const bool finite = Finite3(b.position_m) && std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]) &&
                        std::isfinite(q[3]);
    Eigen::Quaterniond orientation(q[0], q[1], q[2], q[3]);
    const double norm = finite ? orientation.norm() : 0.0;
    BodyView view;
    view.position_m = Eigen::Vector3d(b.position_m[0], b.position_m[1], b.position_m[2]);
    if (!finite || norm < 1e-6 || b.kind < 0 || b.kind > 3 || !InRange(view.position_m)) {
      if (stats) {
        ++stats->dropped_bodies;
      }
      continue;
    }
    view.id = b.id;
    view.kind = static_cast<BodyKind>(b.kind);
    view.crane_index = AsInt(b.crane_index);
    view.orientation = Eigen::Quaterniond(orientation.coeffs() / norm);
    state->bodies.push_back(view);
  }
  state->alarms.clear();
  for (const auto& a : message.alarms) {
    state->alarms.push_back(AlarmView{AsInt(a.code), AsInt(a.crane_index), a.object_a, a.object_b});
  }
  state->clearances.clear();
  for (const auto& c : message.clearances) {
    ClearanceView view;
    view.on_part_m = Eigen::Vector3f(c.point_part_m[0], c.point_part_m[1], c.point_part_m[2]).cast<double>();
    view.on_obstacle_m = Eigen::Vector3f(c.point_nearest_m[0], c.point_nearest_m[1], c.point_nearest_m[2]).cast<double>();
    view.distance_m = c.distance_m;
    view.level = AsInt(c.level);
    view.within_watch = c.nearest_kind != 0;
    if (view.on_part_m.allFinite() && view.on_obstacle_m.allFinite() && std::isfinite(view.distance_m)) {
      state->clearances.push_back(view);
    }
  }
  state->load_tilt_rad = std::isfinite(message.load_tilt_rad) ? message.load_tilt_rad : 0.0;
  state->valid = true;
}

Eigen::Vector3d Lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) { return a + (b - a) * t; }

Eigen::Quaterniond Slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t) {
  double cos_angle = a.dot(b);
  Eigen::Vector4d bv = b.coeffs();
  if (cos_angle < 0.0) {  // q and -q are the same rotation: take the short way
    cos_angle = -cos_angle;
    bv = -bv;
  }
  Eigen::Vector4d result;
  if (cos_angle > kNlerpCosThreshold) {
    // sin(angle) ~ 0 makes the slerp weights 0/0; below 1e-3 rad lerp differs by < 1e-10.
    result = a.coeffs() + (bv - a.coeffs()) * t;
  } else {
    const double angle = std::acos(std::min(1.0, cos_angle));
    const double sin_angle = std::sin(angle);
    const double wa = std::sin((1.0 - t) * angle) / sin_angle;
    const double wb = std::sin(t * angle) / sin_angle;
    result = wa * a.coeffs() + wb * bv;
  }
  Eigen::Quaterniond q(result);  // coeffs order x y z w, as stored
  q.normalize();
  return q;
}

double LerpAngle(double a_rad, double b_rad, double t) {
  double delta = std::remainder(b_rad - a_rad, 2.0 * M_PI);  // in [-pi, pi]
  return a_rad + delta * t;
}

void InterpolateStates(const RenderState& a, const RenderState& b, double t, RenderState* out) {
  t = std::clamp(t, 0.0, 1.0);
  out->utime = a.utime + static_cast<int64_t>(std::llround((b.utime - a.utime) * t));
  out->valid = b.valid;
  out->load_tilt_rad = a.load_tilt_rad + (b.load_tilt_rad - a.load_tilt_rad) * t;
  out->alarms = b.alarms;
  out->clearances = b.clearances;
  out->cranes.resize(b.cranes.size());
  for (size_t i = 0; i < b.cranes.size(); ++i) {
    const CraneView& cb = b.cranes[i];
    CraneView& o = out->cranes[i];
    o = cb;
    const CraneView* ca = a.FindCrane(cb.crane_index);
    if (!ca) {
      continue;
    }
    o.base_world_m = Lerp(ca->base_world_m, cb.base_world_m, t);
    o.boom_tip_world_m = Lerp(ca->boom_tip_world_m, cb.boom_tip_world_m, t);
    o.hook_world_m = Lerp(ca->hook_world_m, cb.hook_world_m, t);
    o.heading_rad = LerpAngle(ca->heading_rad, cb.heading_rad, t);
    o.slew_rad = LerpAngle(ca->slew_rad, cb.slew_rad, t);
  }
  out->bodies.resize(b.bodies.size());
  for (size_t i = 0; i < b.bodies.size(); ++i) {
    const BodyView& vb = b.bodies[i];
    BodyView& o = out->bodies[i];
    o = vb;
    // Bodies keep their order between states in practice: try the same index first.
    const BodyView* va = nullptr;
    if (i < a.bodies.size() && a.bodies[i].id == vb.id) {
      va = &a.bodies[i];
    } else {
      for (const BodyView& candidate : a.bodies) {
        if (candidate.id == vb.id) {
          va = &candidate;
          break;
        }
      }
    }
    if (!va || va->kind != vb.kind) {
      continue;
    }
    o.position_m = Lerp(va->position_m, vb.position_m, t);
    o.orientation = Slerp(va->orientation, vb.orientation, t);
  }
}

bool StateInterpolator::Push(const crane_msgs::lcmt_world_state& message) {
  if (count_ > 0 && message.utime <= latest_.utime) {
    return false;
  }
  ToRenderState(message, &scratch_, &stats_);
  // Rotate the three buffers instead of copying: their vectors keep their capacity, so after
  // the first few states pushing allocates nothing.
  std::swap(previous_, latest_);
  std::swap(latest_, scratch_);
  count_ = std::min(count_ + 1, 2);
  return true;
}

void StateInterpolator::Reset() {
  count_ = 0;
  previous_.valid = latest_.valid = false;
}

bool StateInterpolator::Sample(int64_t render_utime, RenderState* out) const {
  if (count_ == 0) {
    return false;
  }
  if (count_ == 1 || render_utime >= latest_.utime) {
    *out = latest_;
    return true;
  }
  const int64_t span = latest_.utime - previous_.utime;
  const double t = span > 0 ? static_cast<double>(render_utime - previous_.utime) / span : 1.0;
  InterpolateStates(previous_, latest_, t, out);
  return true;
}

int64_t StateInterpolator::state_interval_us() const {
  if (count_ < 2) {
    return kDefaultStateInterval_us;
  }
  return std::clamp(latest_.utime - previous_.utime, kMinStateInterval_us, kMaxStateInterval_us);
}

int64_t LiveRenderTime(int64_t latest_utime, int64_t state_interval_us, double wall_since_latest_s,
                       double real_time_factor) {
  real_time_factor = UsableRealTimeFactor(real_time_factor);
  if (!std::isfinite(wall_since_latest_s) || wall_since_latest_s < 0.0) {
    wall_since_latest_s = 0.0;
  }
  const int64_t advanced_us = static_cast<int64_t>(wall_since_latest_s * real_time_factor * 1e6);
  return latest_utime - state_interval_us + std::min(advanced_us, state_interval_us);
}

double UsableRealTimeFactor(double real_time_factor) {
  return std::isfinite(real_time_factor) && real_time_factor > 0.0 && real_time_factor <= 100.0 ? real_time_factor
                                                                                                 : 1.0;
}

int64_t NextFrameDueUtime(std::optional<int64_t> last_due_utime, int64_t drawn_utime, int64_t period_utime) {
  const int64_t anchored = drawn_utime + period_utime;
  if (!last_due_utime) return anchored;
  const int64_t due = *last_due_utime + period_utime;
  return std::abs(due - anchored) > period_utime ? anchored : due;
}

bool StateStartsFrame(bool had_drawn, int64_t drawn_utime, int64_t latest_utime, int64_t due_utime,
                      int64_t state_interval_us) {
  if (!had_drawn || latest_utime < drawn_utime) return true;
  return latest_utime > drawn_utime && latest_utime >= due_utime - state_interval_us / 2;
}

}  // namespace rig::render
