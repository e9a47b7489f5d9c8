#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include "render/crane_mesh.h"

namespace rig::render {
namespace {

constexpr float kOrbitFov_rad = 0.96f;  // 55 deg vertical
constexpr float kCabFov_rad = 1.13f;    // 65 deg: the cab sees more of its surroundings
constexpr float kHookFov_rad = 1.05f;   // 60 deg
constexpr float kHookCamHeight_m = 14.0f;
constexpr float kHookCamBack_m = 3.0f;  // toward the crane, so the rope is not edge-on

Eigen::Vector3f ToFloat(const Eigen::Vector3d& v) { return v.cast<float>(); }

// The foundation seen from the side away from the main crane: where the vessel lands.
CameraPose SetDownPose(const SiteInfo& site, const RenderState& state) {
  constexpr float kBack_m = 20.0f, kUp_m = 9.0f;
  CameraPose pose;
  pose.fov_y_rad = kOrbitFov_rad;
  pose.near_m = 0.3f;
  const Eigen::Vector3f top = site.foundation.centre_m + Eigen::Vector3f(0, 0, 0.5f * site.foundation.size_m.z());
  Eigen::Vector3f away = Eigen::Vector3f::UnitX();
  if (const CraneView* main = state.FindCrane(0)) {
    const Eigen::Vector3f d = top - ToFloat(main->base_world_m);
    if (std::hypot(d.x(), d.y()) > 1.0f) away = Eigen::Vector3f(d.x(), d.y(), 0.0f).normalized();
  }
  pose.eye_m = top + kBack_m * away + Eigen::Vector3f(0, 0, kUp_m);
  pose.forward = (top + Eigen::Vector3f(0, 0, 2.0f) - pose.eye_m).normalized();
  pose.up = Eigen::Vector3f::UnitZ();
  return pose;
}

// The lower end of the load's axis (the load frame's z is the vessel axis), if the load is drawn.
bool LoadLowerEnd(const SiteInfo& site, const RenderState& state, Eigen::Vector3f* out) {
  for (const BodyView& b : state.bodies) {
    if (b.kind != BodyKind::kLoad) continue;
    const Eigen::Vector3f axis = b.orientation.cast<float>().toRotationMatrix().col(2);
    const Eigen::Vector3f c = ToFloat(b.position_m), half = 0.5f * site.load_length_m * axis;
    const Eigen::Vector3f a = c + half, d = c - half;
    *out = a.z() < d.z() ? a : d;
    return true;
  }
  return false;
}

CameraPose OrbitPose(const OrbitSettings& orbit, const SiteInfo& site) {
  CameraPose pose;
  pose.fov_y_rad = kOrbitFov_rad;
  const float distance = orbit.distance_m > 0.0f ? orbit.distance_m : FitOrbitDistance(site, kOrbitFov_rad);
  const float pitch = std::clamp(orbit.pitch_rad, -1.55f, 1.55f);
  const Eigen::Vector3f dir(std::cos(pitch) * std::cos(orbit.yaw_rad), std::cos(pitch) * std::sin(orbit.yaw_rad),
                            std::sin(pitch));
  pose.eye_m = site.centre_m + distance * dir;
  pose.forward = -dir;
  pose.up = Eigen::Vector3f::UnitZ();
  pose.near_m = std::max(0.5f, 0.004f * distance);
  pose.far_m = std::max(4000.0f, 4.0f * distance);
  return pose;
}

}  // namespace

bool ParseCameraMode(const std::string& text, CameraMode* mode) {
  static const struct {
    const char* name;
    CameraMode mode;
  } kModes[] = {{"orbit", CameraMode::kOrbit},        {"cab-main", CameraMode::kCabMain},
                {"cab-tail", CameraMode::kCabTail},   {"hook-main", CameraMode::kHookMain},
                {"hook-tail", CameraMode::kHookTail}, {"free", CameraMode::kFree},
                {"setdown", CameraMode::kSetDown}};
  for (const auto& m : kModes) {
    if (text == m.name) {
      *mode = m.mode;
      return true;
    }
  }
  return false;
}

const char* CameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::kOrbit:
      return "orbit";
    case CameraMode::kCabMain:
      return "cab-main";
    case CameraMode::kCabTail:
      return "cab-tail";
    case CameraMode::kHookMain:
      return "hook-main";
    case CameraMode::kHookTail:
      return "hook-tail";
    case CameraMode::kFree:
      return "free";
    case CameraMode::kSetDown:
      return "setdown";
  }
  return "?";
}

float FitOrbitDistance(const SiteInfo& site, float fov_y_rad) {
  // The bounding sphere fills ~80 % of the view height.
  return std::max(20.0f, site.radius_m / std::tan(0.5f * fov_y_rad) * 0.8f);
}

CameraPose ComputeCameraPose(CameraMode mode, const OrbitSettings& orbit, const FreeCamera& free, const SiteInfo& site,
                             const RenderState& state, const CabLook& look) {
  if (mode == CameraMode::kSetDown) return SetDownPose(site, state);
  if (mode == CameraMode::kFree) {
    CameraPose pose;
    pose.fov_y_rad = kOrbitFov_rad;
    pose.eye_m = free.position_m;
    const float pitch = std::clamp(free.pitch_rad, -1.55f, 1.55f);
    pose.forward = Eigen::Vector3f(std::cos(pitch) * std::cos(free.yaw_rad), std::cos(pitch) * std::sin(free.yaw_rad),
                                   std::sin(pitch));
    pose.near_m = 0.3f;
    return pose;
  }
  if (mode == CameraMode::kOrbit) {
    return OrbitPose(orbit, site);
  }

  const int crane_index = (mode == CameraMode::kCabMain || mode == CameraMode::kHookMain) ? 0 : 1;
  const CraneView* crane = state.FindCrane(crane_index);
  if (!crane) {
    return OrbitPose(orbit, site);
  }
  static const CraneDrawParams kDefaults;
  const CraneDrawParams* params = site.Crane(crane_index);
  if (!params) {
    params = &kDefaults;
  }
  const Eigen::Vector3f boom_dir = BoomDirectionHorizontal(*crane);
  const Eigen::Vector3f hook = ToFloat(crane->hook_world_m);
  CameraPose pose;
  if (mode == CameraMode::kCabMain || mode == CameraMode::kCabTail) {
    pose.fov_y_rad = kCabFov_rad;
    pose.near_m = 0.3f;
    pose.eye_m = CabEye(*crane, *params);
    // Along the boom, pitched to what the operator watches: the hook, or while tied the load's
    // lower end (a hook high above the cab would otherwise show the sky at set-down). The pitch
    // is clamped so that a hook right below the cab does not turn the view into the floor.
    Eigen::Vector3f target = hook;
    if (crane->rigging_attached > 0) LoadLowerEnd(site, state, &target);
    const Eigen::Vector3f to_target = target - pose.eye_m;
    const float horizontal = std::max(1.0f, std::hypot(to_target.x(), to_target.y()));
    const float pitch = std::clamp(std::atan2(to_target.z(), horizontal) + look.pitch_rad, -1.2f, 1.3f);
    const float c = std::cos(look.yaw_rad), s = std::sin(look.yaw_rad);
    const Eigen::Vector3f dir(c * boom_dir.x() - s * boom_dir.y(), s * boom_dir.x() + c * boom_dir.y(), 0.0f);
    pose.forward = std::cos(pitch) * dir + std::sin(pitch) * Eigen::Vector3f::UnitZ();
    pose.up = Eigen::Vector3f::UnitZ();
  } else {
    pose.fov_y_rad = kHookFov_rad;
    pose.near_m = 0.3f;
    pose.eye_m = hook + Eigen::Vector3f(0, 0, kHookCamHeight_m) - boom_dir * kHookCamBack_m;
    pose.forward = (hook - pose.eye_m).normalized();
    pose.up = boom_dir;  // not parallel: forward is nearly straight down
  }
  return pose;
}

Eigen::Matrix4f LookAtMatrix(const Eigen::Vector3f& eye_m, const Eigen::Vector3f& forward, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = forward.normalized();
  Eigen::Vector3f s = f.cross(up);
  if (s.norm() < 1e-6f) {
    s = f.cross(std::abs(f.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX());
  }
  s.normalize();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye_m);
  m(1, 3) = -u.dot(eye_m);
  m(2, 3) = f.dot(eye_m);
  return m;
}

Eigen::Matrix4f PerspectiveMatrix(float fov_y_rad, float aspect, float near_m, float far_m) {
  const float f = 1.0f / std::tan(0.5f * fov_y_rad);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2.0f * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1.0f;
  return m;
}

Frustum Frustum::FromViewProjection(const Eigen::Matrix4f& m) {
  Frustum frustum;
  const Eigen::Vector4f r0 = m.row(0), r1 = m.row(1), r2 = m.row(2), r3 = m.row(3);
  frustum.planes_[0] = r3 + r0;  // left
  frustum.planes_[1] = r3 - r0;  // right
  frustum.planes_[2] = r3 + r1;  // bottom
  frustum.planes_[3] = r3 - r1;  // top
  frustum.planes_[4] = r3 + r2;  // near
  frustum.planes_[5] = r3 - r2;  // far
  for (Eigen::Vector4f& p : frustum.planes_) {
    p /= p.head<3>().norm();
  }
  return frustum;
}

bool Frustum::IntersectsAabb(const Aabb3f& box) const {
  for (const Eigen::Vector4f& p : planes_) {
    // The box corner furthest along the plane normal.
    const Eigen::Vector3f corner((p.x() >= 0 ? box.max_m.x() : box.min_m.x()),
                                 (p.y() >= 0 ? box.max_m.y() : box.min_m.y()),
                                 (p.z() >= 0 ? box.max_m.z() : box.min_m.z()));
    if (p.head<3>().dot(corner) + p.w() < 0.0f) {
      return false;
    }
  }
  return true;
}

float DistanceToAabb(const Aabb3f& box, const Eigen::Vector3f& p) {
  const Eigen::Vector3f d = (box.min_m - p).cwiseMax(p - box.max_m).cwiseMax(0.0f);
  return d.norm();
}

}  // namespace rig::render
