#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rig::render {
namespace {

Aabb3f Box(float x0, float y0, float z0, float x1, float y1, float z1) {
  Aabb3f box;
  box.min_m = Eigen::Vector3f(x0, y0, z0);
  box.max_m = Eigen::Vector3f(x1, y1, z1);
  return box;
}

// Eye at the origin looking along +x, 60 deg vertical view, 16:9, near 1 m, far 100 m.
Frustum TestFrustum() {
  const Eigen::Matrix4f view =
      LookAtMatrix(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitZ());
  const Eigen::Matrix4f projection = PerspectiveMatrix(static_cast<float>(M_PI / 3), 16.f / 9.f, 1.f, 100.f);
  return Frustum::FromViewProjection(projection * view);
}

TEST(FrustumTest, KeepsAChunkInFront) { EXPECT_TRUE(TestFrustum().IntersectsAabb(Box(10, -1, -1, 12, 1, 1))); }

TEST(FrustumTest, CullsAChunkBehindTheCamera) {
  EXPECT_FALSE(TestFrustum().IntersectsAabb(Box(-12, -1, -1, -10, 1, 1)));
}

TEST(FrustumTest, CullsAChunkOutsideTheSidePlanes) {
  // At x = 10 the half width of the view is 10 * tan(30 deg) * 16/9 = 10.3 m.
  EXPECT_FALSE(TestFrustum().IntersectsAabb(Box(10, 20, -1, 12, 22, 1)));
  EXPECT_FALSE(TestFrustum().IntersectsAabb(Box(10, -22, -1, 12, -20, 1)));
  EXPECT_FALSE(TestFrustum().IntersectsAabb(Box(10, -1, 12, 12, 1, 14)));  // above
}

TEST(FrustumTest, CullsAChunkBeyondTheFarPlane) {
  EXPECT_FALSE(TestFrustum().IntersectsAabb(Box(150, -1, -1, 160, 1, 1)));
}

TEST(FrustumTest, KeepsChunksThatStraddleAPlaneOrHoldTheEye) {
  EXPECT_TRUE(TestFrustum().IntersectsAabb(Box(10, 9, -1, 12, 30, 1)));   // side plane
  EXPECT_TRUE(TestFrustum().IntersectsAabb(Box(90, -1, -1, 130, 1, 1)));  // far plane
  EXPECT_TRUE(TestFrustum().IntersectsAabb(Box(-5, -5, -5, 5, 5, 5)));    // eye inside
  EXPECT_TRUE(TestFrustum().IntersectsAabb(Box(-500, -500, -500, 500, 500, 500)));
}

TEST(CameraTest, LookAtPutsTheEyeAtTheOriginLookingDownMinusZ) {
  const Eigen::Vector3f eye(3, 4, 5);
  const Eigen::Matrix4f view = LookAtMatrix(eye, Eigen::Vector3f(1, 0, 0), Eigen::Vector3f::UnitZ());
  const Eigen::Vector4f at_eye = view * Eigen::Vector4f(3, 4, 5, 1);
  EXPECT_NEAR(at_eye.head<3>().norm(), 0.0f, 1e-5f);
  const Eigen::Vector4f ahead = view * Eigen::Vector4f(13, 4, 5, 1);
  EXPECT_NEAR(ahead.z(), -10.0f, 1e-5f);
  EXPECT_NEAR(ahead.x(), 0.0f, 1e-5f);
}

TEST(CameraTest, ParsesEveryModeName) {
  for (CameraMode mode : {CameraMode::kOrbit, CameraMode::kCabMain, CameraMode::kCabTail, CameraMode::kHookMain,
                          CameraMode::kHookTail, CameraMode::kFree, CameraMode::kSetDown}) {
    CameraMode parsed = CameraMode::kOrbit;
    ASSERT_TRUE(ParseCameraMode(CameraModeName(mode), &parsed));
    EXPECT_EQ(parsed, mode);
  }
  CameraMode parsed;
  EXPECT_FALSE(ParseCameraMode("cab", &parsed));
}

TEST(CameraTest, CabLooksAlongTheBoomAndHookCamLooksDown) {
  SiteInfo site;
  site.cranes.resize(1);
  site.cranes[0].d1_m = 3.0f;
  RenderState state;
  CraneView crane;
  crane.crane_index = 0;
  crane.base_world_m = Eigen::Vector3d(29, 0, 0);
  crane.boom_tip_world_m = Eigen::Vector3d(9, 0, 55);  // boom toward -x
  crane.hook_world_m = Eigen::Vector3d(9, 0, 20);
  state.cranes.push_back(crane);
  const CameraPose cab = ComputeCameraPose(CameraMode::kCabMain, {}, {}, site, state);
  // In the cab: above the slew ring, within a few metres of the slew axis.
  EXPECT_GT(cab.eye_m.z(), 3.0f);
  EXPECT_LT(cab.eye_m.z(), 6.0f);
  EXPECT_LT((cab.eye_m - Eigen::Vector3f(29, 0, cab.eye_m.z())).norm(), 6.0f);
  EXPECT_LT(cab.forward.x(), -0.5f);          // toward the boom
  EXPECT_NEAR(cab.forward.y(), 0.0f, 1e-4f);  // along the boom, not at the hook beside it
  const CameraPose hook = ComputeCameraPose(CameraMode::kHookMain, {}, {}, site, state);
  EXPECT_GT(hook.eye_m.z(), 20.0f);
  EXPECT_LT(hook.forward.z(), -0.9f);
  // A crane that is not in the state falls back to the orbit camera.
  const CameraPose tail = ComputeCameraPose(CameraMode::kCabTail, {}, {}, site, state);
  const CameraPose orbit = ComputeCameraPose(CameraMode::kOrbit, {}, {}, site, state);
  EXPECT_EQ(tail.eye_m, orbit.eye_m);
}

TEST(CameraTest, OrbitCameraLooksAtTheSiteCentre) {
  SiteInfo site;
  site.centre_m = Eigen::Vector3f(50, 40, 5);
  OrbitSettings orbit;
  orbit.distance_m = 100.0f;
  orbit.yaw_rad = 0.0f;
  orbit.pitch_rad = 0.0f;
  const CameraPose pose = ComputeCameraPose(CameraMode::kOrbit, orbit, {}, site, RenderState());
  EXPECT_NEAR((pose.eye_m - Eigen::Vector3f(150, 40, 5)).norm(), 0.0f, 1e-3f);
  EXPECT_NEAR(pose.forward.x(), -1.0f, 1e-6f);
}

// The main crane at (29, 0), boom toward -x, the hook high up at the tip (the vessel nearly
// upright under it), the vessel's foot at (9, 0, 2): at set-down the cab must see the foot, not
// the sky around the hook.
RenderState UprightVesselUnderTheMainHook(int tied) {
  RenderState state;
  CraneView crane;
  crane.crane_index = 0;
  crane.base_world_m = Eigen::Vector3d(29, 0, 0);
  crane.boom_tip_world_m = Eigen::Vector3d(9, 0, 62);
  crane.hook_world_m = Eigen::Vector3d(9, 0, 50);
  crane.rigging_attached = tied;
  state.cranes.push_back(crane);
  BodyView load;
  load.kind = BodyKind::kLoad;
  load.position_m = Eigen::Vector3d(9, 0, 17);  // 30 m vessel, axis (body z) vertical: ends at 2 and 32 m
  state.bodies.push_back(load);
  return state;
}

TEST(CameraTest, ATiedCabLooksAtTheLoadsFootNotTheSkyAroundTheHook) {
  SiteInfo site;
  site.cranes.resize(1);
  site.cranes[0].d1_m = 3.0f;
  site.load_length_m = 30.0f;
  const CameraPose tied = ComputeCameraPose(CameraMode::kCabMain, {}, {}, site, UprightVesselUnderTheMainHook(2));
  // Along the boom (the cab sits beside the boom foot), pitched down to the foot.
  const Eigen::Vector3f to_foot = Eigen::Vector3f(9, 0, 2) - tied.eye_m;
  EXPECT_LT(tied.forward.z(), 0.0f);
  EXPECT_NEAR(std::asin(tied.forward.z()), std::atan2(to_foot.z(), std::hypot(to_foot.x(), to_foot.y())), 0.01f)
      << "the cab is not pitched to the vessel's foot";
  const CameraPose untied = ComputeCameraPose(CameraMode::kCabMain, {}, {}, site, UprightVesselUnderTheMainHook(0));
  EXPECT_GT(untied.forward.z(), 0.7f);  // an empty hook high above: the cab looks up at it
  // Looking around: 90 deg to the left of the boom (which points -x): the view turns to -y.
  CabLook left;
  left.yaw_rad = static_cast<float>(M_PI / 2);
  const CameraPose turned = ComputeCameraPose(CameraMode::kCabMain, {}, {}, site, UprightVesselUnderTheMainHook(2), left);
  EXPECT_LT(turned.forward.y(), -0.9f * std::hypot(turned.forward.x(), turned.forward.y()));
  EXPECT_NEAR(turned.forward.z(), tied.forward.z(), 1e-5f);  // the same pitch
}

TEST(CameraTest, TheSetDownCameraFramesTheFoundationFromTheFarSide) {
  SiteInfo site;
  site.foundation.centre_m = Eigen::Vector3f(40, 10, 0.5f);
  site.foundation.size_m = Eigen::Vector3f(6, 6, 1);
  const CameraPose pose = ComputeCameraPose(CameraMode::kSetDown, {}, {}, site, UprightVesselUnderTheMainHook(2));
  const Eigen::Vector3f pad = Eigen::Vector3f(40, 10, 1) - pose.eye_m;
  EXPECT_GT(pose.forward.dot(pad.normalized()), 0.99f);  // the pad near the middle of the picture
  EXPECT_GT(pose.eye_m.x(), 40.0f);                     // beyond it, seen from the main crane at x 29
  EXPECT_NEAR(pad.norm(), std::hypot(20.0f, 9.0f), 0.5f);
}

}  // namespace
}  // namespace rig::render
