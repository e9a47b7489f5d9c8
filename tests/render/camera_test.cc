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
                          CameraMode::kHookTail, CameraMode::kFree}) {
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

}  // namespace
}  // namespace rig::render
