// Cameras (orbit, crane cab, hook, free fly), view/projection matrices and frustum culling.
// Conventions: world frame Z up, metres; OpenGL clip space (right-handed eye space looking
// down -z, NDC depth -1..1). Angles in radians inside, degrees only at the flag parser.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "render/interpolation.h"
#include "render/site.h"

namespace rig::render {

enum class CameraMode { kOrbit = 0, kCabMain, kCabTail, kHookMain, kHookTail, kFree, kSetDown };

// "orbit", "cab-main", "cab-tail", "hook-main", "hook-tail", "free", "setdown".
bool ParseCameraMode(const std::string& text, CameraMode* mode);
const char* CameraModeName(CameraMode mode);

struct OrbitSettings {
  float distance_m = 0.0f;    // from the site centre; 0 = fit the site bounds
  float yaw_rad = -2.0944f;   // azimuth of the camera seen from the centre, from +x, CCW (-120 deg)
  float pitch_rad = 0.3491f;  // elevation above the horizontal (20 deg)
};

struct FreeCamera {
  Eigen::Vector3f position_m = Eigen::Vector3f(-60.0f, -80.0f, 40.0f);
  float yaw_rad = 0.9f;      // heading of the view direction, from +x, CCW
  float pitch_rad = -0.25f;  // above the horizontal
};

// The operator's head in the cab: turned from where the cab camera aims (along the boom, pitched
// to what the crane carries), by the look-around keys or the mouse.
struct CabLook {
  float yaw_rad = 0.0f;    // + = to the left
  float pitch_rad = 0.0f;  // + = up
};

struct CameraPose {
  Eigen::Vector3f eye_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f forward = Eigen::Vector3f::UnitX();  // unit
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();       // not parallel to forward
  float fov_y_rad = 0.96f;
  float near_m = 0.5f;
  float far_m = 4000.0f;
};

// Places the camera for `mode`. Crane cameras fall back to the orbit camera while that crane
// is not in the state. A cab aims along the boom, pitched to its hook, or, while its slings are
// tied to the load, to the load's lower end (what lands: at set-down, the vessel's foot over the
// pad), then turned by `look`. The set-down camera frames the foundation from the side away from
// the main crane, 20 m off and 9 m up.
CameraPose ComputeCameraPose(CameraMode mode, const OrbitSettings& orbit, const FreeCamera& free, const SiteInfo& site,
                             const RenderState& state, const CabLook& look = CabLook());

// Orbit distance that frames the whole site for a vertical field of view.
float FitOrbitDistance(const SiteInfo& site, float fov_y_rad);

Eigen::Matrix4f LookAtMatrix(const Eigen::Vector3f& eye_m, const Eigen::Vector3f& forward, const Eigen::Vector3f& up);
Eigen::Matrix4f PerspectiveMatrix(float fov_y_rad, float aspect, float near_m, float far_m);

// The six planes of a view-projection matrix (Gribb & Hartmann), normals pointing inward.
class Frustum {
 public:
  static Frustum FromViewProjection(const Eigen::Matrix4f& view_projection);
  // Conservative: false only if the box lies completely outside one plane.
  bool IntersectsAabb(const Aabb3f& box) const;

 private:
  Eigen::Vector4f planes_[6];
};

}  // namespace rig::render
