#include "render/mesh.h"

#include <gtest/gtest.h>

namespace rig::render {
namespace {

Eigen::Vector3f P(const Vertex& v) { return Eigen::Vector3f(v.position_m[0], v.position_m[1], v.position_m[2]); }

// Every triangle faces away from `inside` (counter-clockwise seen from outside).
void ExpectOutward(const MeshBuffer& mesh, const Eigen::Vector3f& inside, size_t first_index = 0) {
  for (size_t i = first_index; i + 2 < mesh.indices.size(); i += 3) {
    const Eigen::Vector3f a = P(mesh.vertices[mesh.indices[i]]);
    const Eigen::Vector3f b = P(mesh.vertices[mesh.indices[i + 1]]);
    const Eigen::Vector3f c = P(mesh.vertices[mesh.indices[i + 2]]);
    const Eigen::Vector3f normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-9f) continue;  // degenerate
    EXPECT_GT(normal.dot((a + b + c) / 3.0f - inside), 0.0f) << "triangle " << i / 3;
  }
}

void Extents(const MeshBuffer& mesh, Eigen::Vector3f* lo, Eigen::Vector3f* hi) {
  *lo = Eigen::Vector3f::Constant(1e9f);
  *hi = Eigen::Vector3f::Constant(-1e9f);
  for (const Vertex& v : mesh.vertices) {
    *lo = lo->cwiseMin(P(v));
    *hi = hi->cwiseMax(P(v));
  }
}

TEST(MeshTest, BoxHasTwelveOutwardTriangles) {
  MeshBuffer mesh;
  AppendAlignedBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(2, 4, 6), Rgb{1, 0, 0}, &mesh);
  EXPECT_EQ(mesh.triangle_count(), static_cast<size_t>(kBoxTriangles));
  EXPECT_EQ(kBoxTriangles, 12);
  EXPECT_EQ(mesh.vertices.size(), 24u);
  ExpectOutward(mesh, Eigen::Vector3f(1, 2, 3));
}

TEST(MeshTest, IBeamHasThirtySixTrianglesAndTheSectionsExtent) {
  MeshBuffer mesh;
  // A beam along x with the web vertical: depth along z, flange width along y.
  AppendIBeam(Eigen::Vector3f(0, 0, 4), Eigen::Vector3f(8, 0, 4), 0.5f, 0.25f, Rgb{}, &mesh);
  EXPECT_EQ(mesh.triangle_count(), static_cast<size_t>(kIBeamTriangles));
  EXPECT_EQ(kIBeamTriangles, 36);
  Eigen::Vector3f lo, hi;
  Extents(mesh, &lo, &hi);
  EXPECT_NEAR(hi.x() - lo.x(), 8.0f, 1e-5f);
  EXPECT_NEAR(hi.y() - lo.y(), 0.25f, 1e-5f);
  EXPECT_NEAR(hi.z() - lo.z(), 0.5f, 1e-5f);
  // Each of the three boxes faces outward from its own centre.
  ExpectOutward(MeshBuffer{{mesh.vertices.begin(), mesh.vertices.begin() + 24},
                           {mesh.indices.begin(), mesh.indices.begin() + 36}},
                Eigen::Vector3f(4, 0, 4.25f - 0.02f));
}

TEST(MeshTest, MemberBoxHasTwelveTriangles) {
  MeshBuffer mesh;
  AppendMemberBox(Eigen::Vector3f(1, 1, 0), Eigen::Vector3f(1, 1, 4), 0.4f, 0.4f, Rgb{}, &mesh);
  EXPECT_EQ(mesh.triangle_count(), 12u);
  ExpectOutward(mesh, Eigen::Vector3f(1, 1, 2));
}

TEST(MeshTest, ColumnsHaveTheirWebAlongXAndBeamsStandUpright) {
  MemberFrame column, beam;
  ASSERT_TRUE(ComputeMemberFrame(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0, 0, 4), &column));
  EXPECT_NEAR(std::abs(column.axes.col(1).x()), 1.0f, 1e-6f);
  ASSERT_TRUE(ComputeMemberFrame(Eigen::Vector3f(0, 0, 4), Eigen::Vector3f(0, 8, 4), &beam));
  EXPECT_NEAR(beam.axes.col(1).z(), 1.0f, 1e-6f);
  EXPECT_NEAR(beam.axes.determinant(), 1.0f, 1e-5f);
  MemberFrame none;
  EXPECT_FALSE(ComputeMemberFrame(Eigen::Vector3f(1, 1, 1), Eigen::Vector3f(1, 1, 1), &none));
  MeshBuffer mesh;
  AppendIBeam(Eigen::Vector3f(1, 1, 1), Eigen::Vector3f(1, 1, 1), 0.4f, 0.3f, Rgb{}, &mesh);
  EXPECT_EQ(mesh.triangle_count(), 0u);
}

TEST(MeshTest, VesselHasTheRightSizeAndFacesOutward) {
  MeshBuffer mesh;
  const Eigen::Quaterniond lying(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitY()));  // z -> x
  AppendVessel(Eigen::Vector3f(15, 0, 5), lying.cast<float>(), 30.0f, 4.5f, Rgb{1, 0.45f, 0.05f}, 24, &mesh);
  EXPECT_EQ(mesh.triangle_count(), static_cast<size_t>(VesselTriangleCount(24)));
  Eigen::Vector3f lo, hi;
  Extents(mesh, &lo, &hi);
  EXPECT_NEAR(hi.x() - lo.x(), 30.0f, 1e-3f);
  EXPECT_NEAR(hi.z() - lo.z(), 4.5f, 1e-3f);
  ExpectOutward(mesh, Eigen::Vector3f(15, 0, 5));
}

TEST(MeshTest, ShadingKeepsTheHueAndLightsTopFacesMoreThanBottomFaces) {
  const Rgb orange{1.0f, 0.45f, 0.05f};
  const uint32_t top = ShadeRgba(orange, Eigen::Vector3f::UnitZ());
  const uint32_t bottom = ShadeRgba(orange, -Eigen::Vector3f::UnitZ());
  EXPECT_GT(top & 0xFF, bottom & 0xFF);
  EXPECT_GT((bottom >> 8) & 0xFF, 0u);
  EXPECT_EQ(top >> 24, 0xFFu);
}

}  // namespace
}  // namespace rig::render
