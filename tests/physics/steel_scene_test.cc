#include "physics/steel_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rig::physics {
namespace {

constexpr double kTolM = 1e-12;

// The grids of configs/scenes/frame_*.yaml (keep in step with those files). Scenes 1-3 are
// one 12 x 7 bay, 10 storey building (capacity 2910) at three stages of erection, the
// paper's Table 2 counts; the large scene is a 40 x 20 bay, 11 storey building (27731).
SteelFrameParams SceneParams(int element_count) {
  SteelFrameParams params;
  params.origin_m = Eigen::Vector3d(40.0, 30.0, 0.0);
  params.bay_x_m = 8.0;
  params.bay_y_m = 8.0;
  params.storey_height_m = 4.0;
  params.column = {0.4, 0.4};
  params.beam = {0.5, 0.25};
  if (element_count > 2910) {
    params.bays_x = 40;
    params.bays_y = 20;
    params.storeys = 11;
  } else {
    params.bays_x = 12;
    params.bays_y = 7;
    params.storeys = 10;
  }
  params.element_count = element_count;
  return params;
}

SteelFrameParams Grid(int bays_x, int bays_y, int storeys) {
  SteelFrameParams params;
  params.bays_x = bays_x;
  params.bays_y = bays_y;
  params.storeys = storeys;
  params.element_count = 0;
  return params;
}

std::string ThrownMessage(const SteelFrameParams& params) {
  try {
    GenerateSteelFrame(params);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(nothing thrown)";
}

TEST(SteelFrameCapacityTest, MatchesClosedForm) {
  // Per storey: a column at each of (nx+1)(ny+1) nodes, nx(ny+1) beams along x and
  // ny(nx+1) along y.
  for (int nx : {1, 2, 5, 12, 40}) {
    for (int ny : {1, 3, 7, 20}) {
      for (int storeys : {1, 4, 11}) {
        const int per_storey = (nx + 1) * (ny + 1) + nx * (ny + 1) + ny * (nx + 1);
        EXPECT_EQ(SteelFrameCapacity(Grid(nx, ny, storeys)), per_storey * storeys)
            << nx << " x " << ny << " x " << storeys;
      }
    }
  }
  EXPECT_EQ(SteelFrameCapacity(Grid(1, 1, 1)), 8);
  EXPECT_EQ(SteelFrameCapacity(SceneParams(840)), 2910);
  EXPECT_EQ(SteelFrameCapacity(SceneParams(26820)), 27731);
}

TEST(SteelFrameCapacityTest, WholeFrameWhenElementCountIsZero) {
  const auto elements = GenerateSteelFrame(Grid(3, 2, 2));
  EXPECT_EQ(static_cast<int>(elements.size()), SteelFrameCapacity(Grid(3, 2, 2)));
}

class SceneCountTest : public ::testing::TestWithParam<int> {};

TEST_P(SceneCountTest, ExactCountPartlyBuiltAndIdsInOrder) {
  const SteelFrameParams params = SceneParams(GetParam());
  const auto elements = GenerateSteelFrame(params);
  ASSERT_EQ(static_cast<int>(elements.size()), GetParam());
  EXPECT_LT(GetParam(), SteelFrameCapacity(params)) << "the scene must be partly built";
  for (size_t i = 0; i < elements.size(); ++i) {
    ASSERT_EQ(elements[i].id, static_cast<int>(i));
  }
}

TEST_P(SceneCountTest, StaysClearOfTheLiftArea) {
  // The cranes work around the world origin: x in [-40, 35] m, y in [-20, 20] m.
  Aabb lift_area;
  lift_area.min_m = Eigen::Vector3d(-40.0, -20.0, -1000.0);
  lift_area.max_m = Eigen::Vector3d(35.0, 20.0, 1000.0);
  for (const SteelElement& element : GenerateSteelFrame(SceneParams(GetParam()))) {
    ASSERT_FALSE(ElementAabb(element).Overlaps(lift_area)) << "element " << element.id;
  }
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, SceneCountTest, ::testing::Values(840, 1937, 2682, 26820));

TEST(GenerateSteelFrameTest, ErectionOrderStoreyByStorey) {
  const SteelFrameParams params = SceneParams(0);  // 12 x 7 bays
  const auto elements = GenerateSteelFrame(params);
  const int columns = 13 * 8, beams_x = 12 * 8, beams_y = 7 * 13;
  const int per_storey = columns + beams_x + beams_y;
  ASSERT_EQ(per_storey, 291);
  for (int storey = 0; storey < params.storeys; ++storey) {
    const int base = storey * per_storey;
    const double top_m = 4.0 * (storey + 1);
    for (int k = 0; k < per_storey; ++k) {
      const SteelElement& e = elements[static_cast<size_t>(base + k)];
      const Eigen::Vector3d axis = e.end_m - e.start_m;
      if (k < columns) {
        ASSERT_EQ(e.kind, SteelKind::kColumn) << e.id;
        EXPECT_NEAR(e.start_m.z(), top_m - 4.0, kTolM);
        EXPECT_NEAR(e.end_m.z(), top_m, kTolM);
      } else {
        ASSERT_EQ(e.kind, SteelKind::kBeam) << e.id;
        // Top flange flush with the storey top.
        EXPECT_NEAR(e.start_m.z(), top_m - 0.25, kTolM);
        const bool along_x = k < columns + beams_x;
        EXPECT_NEAR(std::abs(along_x ? axis.x() : axis.y()), 8.0, kTolM) << e.id;
        EXPECT_NEAR(along_x ? axis.y() : axis.x(), 0.0, kTolM) << e.id;
        EXPECT_NEAR(axis.z(), 0.0, kTolM) << e.id;
        EXPECT_DOUBLE_EQ(e.depth_m, 0.5);
        EXPECT_DOUBLE_EQ(e.width_m, 0.25);
      }
    }
  }
  // The first column stands on the grid corner, the last y beam ends at the far corner.
  EXPECT_NEAR((elements.front().start_m - Eigen::Vector3d(40.0, 30.0, 0.0)).norm(), 0.0, kTolM);
  EXPECT_NEAR((elements.back().end_m - Eigen::Vector3d(136.0, 86.0, 39.75)).norm(), 0.0, kTolM);
}

TEST(GenerateSteelFrameTest, ColumnsAreVerticalWithStoreyHeightLength) {
  int columns = 0;
  for (const SteelElement& e : GenerateSteelFrame(SceneParams(2682))) {
    if (e.kind != SteelKind::kColumn) continue;
    ++columns;
    EXPECT_NEAR(e.end_m.x() - e.start_m.x(), 0.0, kTolM) << e.id;
    EXPECT_NEAR(e.end_m.y() - e.start_m.y(), 0.0, kTolM) << e.id;
    EXPECT_NEAR(e.end_m.z() - e.start_m.z(), 4.0, kTolM) << e.id;
    EXPECT_DOUBLE_EQ(e.depth_m, 0.4);
    EXPECT_DOUBLE_EQ(e.width_m, 0.4);
  }
  // 2682 = 9 full storeys (2619) + 63 columns of the tenth.
  EXPECT_EQ(columns, 9 * 104 + 63);
}

TEST(GenerateSteelFrameTest, PartlyBuiltStopsMidStorey) {
  // 840 = 2 * 291 + 258: storey 3 has its 104 columns, 96 x beams and 58 of its 91 y beams.
  const auto elements = GenerateSteelFrame(SceneParams(840));
  const SteelElement& last = elements.back();
  EXPECT_EQ(last.kind, SteelKind::kBeam);
  EXPECT_NEAR(last.start_m.z(), 12.0 - 0.25, kTolM);
  EXPECT_NEAR(std::abs(last.end_m.y() - last.start_m.y()), 8.0, kTolM);
}

// The eight corners of the member's section box for a roll angle about its axis.
std::vector<Eigen::Vector3d> BoxCorners(const SteelElement& e, double roll_rad) {
  const Eigen::Vector3d u = (e.end_m - e.start_m).normalized();
  const Eigen::Vector3d any =
      std::abs(u.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d a = u.cross(any).normalized();
  const Eigen::Vector3d b = u.cross(a);
  const Eigen::Vector3d d = std::cos(roll_rad) * a + std::sin(roll_rad) * b;
  const Eigen::Vector3d w = u.cross(d);
  std::vector<Eigen::Vector3d> corners;
  for (const Eigen::Vector3d& end : {e.start_m, e.end_m}) {
    for (double sd : {-0.5, 0.5}) {
      for (double sw : {-0.5, 0.5}) {
        corners.push_back(end + sd * e.depth_m * d + sw * e.width_m * w);
      }
    }
  }
  return corners;
}

bool Contains(const Aabb& box, const Eigen::Vector3d& p, double tol_m) {
  return (p.array() >= box.min_m.array() - tol_m).all() &&
         (p.array() <= box.max_m.array() + tol_m).all();
}

TEST(ElementAabbTest, ContainsBothEndsAndTheSectionForAnyRoll) {
  std::vector<SteelElement> members = GenerateSteelFrame(Grid(2, 1, 1));
  SteelElement brace;  // an inclined member, which the frame generator does not make
  brace.kind = SteelKind::kBrace;
  brace.start_m = Eigen::Vector3d(1.0, 2.0, 0.5);
  brace.end_m = Eigen::Vector3d(7.0, -1.0, 4.5);
  brace.depth_m = 0.3;
  brace.width_m = 0.2;
  members.push_back(brace);
  for (const SteelElement& e : members) {
    const Aabb box = ElementAabb(e);
    EXPECT_TRUE(Contains(box, e.start_m, 0.0)) << e.id;
    EXPECT_TRUE(Contains(box, e.end_m, 0.0)) << e.id;
    for (double roll_rad = 0.0; roll_rad < 6.3; roll_rad += 0.1) {
      for (const Eigen::Vector3d& corner : BoxCorners(e, roll_rad)) {
        EXPECT_TRUE(Contains(box, corner, 1e-12)) << e.id << " roll " << roll_rad;
      }
    }
  }
}

TEST(ElementAabbTest, ColumnBoundIsTheSectionDiagonal) {
  SteelElement column;
  column.start_m = Eigen::Vector3d(1.0, 2.0, 0.0);
  column.end_m = Eigen::Vector3d(1.0, 2.0, 4.0);
  column.depth_m = 0.4;
  column.width_m = 0.4;
  const Aabb box = ElementAabb(column);
  const double r_m = 0.5 * std::hypot(0.4, 0.4);
  EXPECT_NEAR(box.min_m.x(), 1.0 - r_m, kTolM);
  EXPECT_NEAR(box.max_m.y(), 2.0 + r_m, kTolM);
  EXPECT_NEAR(box.min_m.z(), 0.0, kTolM);  // no reach along the axis itself
  EXPECT_NEAR(box.max_m.z(), 4.0, kTolM);
}

TEST(GenerateSteelFrameTest, RejectsBadInputNamingFieldAndRange) {
  SteelFrameParams params = SceneParams(840);
  params.bays_x = 0;
  EXPECT_EQ(ThrownMessage(params), "SteelFrameParams.bays_x = 0: must be an integer in [1, 1000]");

  params = SceneParams(840);
  params.storeys = 501;
  EXPECT_EQ(ThrownMessage(params),
            "SteelFrameParams.storeys = 501: must be an integer in [1, 500]");

  params = SceneParams(840);
  params.bay_y_m = -8.0;
  EXPECT_EQ(ThrownMessage(params), "SteelFrameParams.bay_y_m = -8: must be a finite length > 0 m");

  params = SceneParams(840);
  params.beam.depth_m = std::nan("");
  EXPECT_EQ(ThrownMessage(params),
            "SteelFrameParams.beam.depth_m = nan: must be a finite length > 0 m");

  params = SceneParams(2911);
  params.bays_x = 12;  // SceneParams picked the large grid for 2911; force the small one
  params.bays_y = 7;
  params.storeys = 10;
  EXPECT_EQ(ThrownMessage(params),
            "SteelFrameParams.element_count = 2911: must be in [0, 2910] for a 12 x 7 bay, "
            "10 storey grid (0 = the whole frame)");

  params = SceneParams(840);
  params.element_count = -1;
  EXPECT_NE(ThrownMessage(params).find("element_count = -1"), std::string::npos);

  EXPECT_THROW(SteelFrameCapacity(Grid(1, 0, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace rig::physics
