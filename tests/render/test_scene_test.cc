// make-test-log's steel frame must be the frame physics-proc builds from the same scene file:
// compared member by member with rig::physics::GenerateSteelFrame.
#include "tools/test_scene.h"

#include <gtest/gtest.h>

#include "physics/steel_scene.h"

namespace rig::render::testlog {
namespace {

TEST(TestSceneTest, FrameMatchesThePhysicsFrameForEverySceneFile) {
  for (const char* name : {"frame_840", "frame_1937", "frame_2682", "frame_26820"}) {
    FrameParams params;
    std::string error;
    const std::string path = std::string(RIG_SOURCE_DIR) + "/configs/scenes/" + name + ".yaml";
    ASSERT_TRUE(ReadFrameParamsFromYaml(path, &params, &error)) << error;
    const auto ours = GenerateFrame(params);

    physics::SteelFrameParams physics_params;
    physics_params.origin_m = Eigen::Vector3d(params.origin_m[0], params.origin_m[1], params.origin_m[2]);
    physics_params.bays_x = params.bays_x;
    physics_params.bays_y = params.bays_y;
    physics_params.storeys = params.storeys;
    physics_params.bay_x_m = params.bay_x_m;
    physics_params.bay_y_m = params.bay_y_m;
    physics_params.storey_height_m = params.storey_height_m;
    physics_params.column = {params.column_depth_m, params.column_width_m};
    physics_params.beam = {params.beam_depth_m, params.beam_width_m};
    physics_params.element_count = params.element_count;
    const auto theirs = physics::GenerateSteelFrame(physics_params);

    ASSERT_EQ(ours.size(), theirs.size()) << name;
    EXPECT_EQ(static_cast<int>(ours.size()), params.element_count) << name;
    for (size_t i = 0; i < ours.size(); ++i) {
      ASSERT_EQ(ours[i].id, theirs[i].id);
      ASSERT_EQ(ours[i].kind, static_cast<int>(theirs[i].kind));
      for (int k = 0; k < 3; ++k) {
        // Tolerance: the message carries float coordinates.
        ASSERT_NEAR(ours[i].start_m[k], theirs[i].start_m[k], 1e-4) << name << " member " << i;
        ASSERT_NEAR(ours[i].end_m[k], theirs[i].end_m[k], 1e-4) << name << " member " << i;
      }
      ASSERT_NEAR(ours[i].depth_m, theirs[i].depth_m, 1e-6);
      ASSERT_NEAR(ours[i].width_m, theirs[i].width_m, 1e-6);
    }
  }
}

TEST(TestSceneTest, YamlValuesThatAreNotNumbersAreNamed) {
  const std::string path = std::string(RENDER_TEST_OUT_DIR) + "/bad_scene.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("steel_frame:\n  bays_x: twelve\n", f);
  std::fclose(f);
  FrameParams params;
  std::string error;
  EXPECT_FALSE(ReadFrameParamsFromYaml(path, &params, &error));
  EXPECT_NE(error.find("bays_x = 'twelve'"), std::string::npos) << error;
  EXPECT_NE(error.find(":2:"), std::string::npos) << error;
}

}  // namespace
}  // namespace rig::render::testlog
