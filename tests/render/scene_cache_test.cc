#include "render/scene_cache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace rig::render {
namespace {

crane_msgs::lcmt_steel_element Element(int id, float x, float y) {
  crane_msgs::lcmt_steel_element e{};
  e.id = id;
  e.kind = 0;
  e.start_m[0] = e.end_m[0] = x;
  e.start_m[1] = e.end_m[1] = y;
  e.end_m[2] = 4.0f;
  e.depth_m = 0.4f;
  e.width_m = 0.3f;
  return e;
}

crane_msgs::lcmt_scene_description Chunk(int64_t hash, int index, int count, int per_chunk) {
  crane_msgs::lcmt_scene_description c{};
  c.scene_hash = hash;
  c.chunk_index = index;
  c.chunk_count = count;
  c.total_elements = count * per_chunk;
  c.num_cranes = 1;
  crane_msgs::lcmt_crane_geometry g{};
  g.name = "main";
  g.d1_m = 3.0;
  g.boom_length_m = 60.0;
  c.cranes.push_back(g);
  c.load_length_m = 30.0;
  c.load_diameter_m = 4.5;
  c.foundation_world_m[2] = 1.5;
  c.foundation_size_m[0] = c.foundation_size_m[1] = 8.0;
  c.foundation_size_m[2] = 1.5;
  for (int i = 0; i < per_chunk; ++i) {
    const int id = index * per_chunk + i;
    c.elements.push_back(Element(id, 40.0f + 8.0f * (id % 10), 30.0f + 8.0f * (id / 10)));
  }
  c.num_elements = per_chunk;
  return c;
}

TEST(SceneAssemblerTest, CompletesOnceEveryChunkArrivedInAnyOrder) {
  SceneAssembler assembler;
  std::string why;
  EXPECT_EQ(assembler.Add(Chunk(7, 2, 3, 5), &why), SceneAssembler::AddResult::kStored);
  EXPECT_EQ(assembler.Add(Chunk(7, 2, 3, 5), &why), SceneAssembler::AddResult::kDuplicate);
  EXPECT_EQ(assembler.Add(Chunk(7, 0, 3, 5), &why), SceneAssembler::AddResult::kStored);
  EXPECT_FALSE(assembler.complete());
  EXPECT_EQ(assembler.Add(Chunk(7, 1, 3, 5), &why), SceneAssembler::AddResult::kCompleted);
  ASSERT_TRUE(assembler.complete());
  EXPECT_EQ(assembler.generation(), 1);
  ASSERT_EQ(assembler.members().size(), 15u);
  for (int i = 0; i < 15; ++i) EXPECT_EQ(assembler.members()[static_cast<size_t>(i)].id, i);
  // The foundation box centre is half its height below the top centre of the message.
  EXPECT_NEAR(assembler.site().foundation.centre_m.z(), 0.75f, 1e-6f);
  // Repeats of the complete scene change nothing.
  EXPECT_EQ(assembler.Add(Chunk(7, 0, 3, 5), &why), SceneAssembler::AddResult::kDuplicate);
  EXPECT_EQ(assembler.generation(), 1);
  // A new scene replaces it once complete; until then the old one stays.
  EXPECT_EQ(assembler.Add(Chunk(8, 0, 2, 4), &why), SceneAssembler::AddResult::kStored);
  EXPECT_EQ(assembler.members().size(), 15u);
  EXPECT_EQ(assembler.Add(Chunk(8, 1, 2, 4), &why), SceneAssembler::AddResult::kCompleted);
  EXPECT_EQ(assembler.generation(), 2);
  EXPECT_EQ(assembler.scene_hash(), 8);
  EXPECT_EQ(assembler.members().size(), 8u);
}

TEST(SceneAssemblerTest, RejectsBadHeadersWithAReason) {
  SceneAssembler assembler;
  std::string why;
  auto chunk = Chunk(7, 3, 3, 2);  // index beyond the count
  EXPECT_EQ(assembler.Add(chunk, &why), SceneAssembler::AddResult::kRejected);
  EXPECT_NE(why.find("chunk_index 3"), std::string::npos) << why;
  chunk = Chunk(7, 0, 0, 2);
  EXPECT_EQ(assembler.Add(chunk, &why), SceneAssembler::AddResult::kRejected);
  EXPECT_NE(why.find("chunk_count 0"), std::string::npos) << why;
  chunk = Chunk(7, 0, 3, 2);
  chunk.load_diameter_m = NAN;
  EXPECT_EQ(assembler.Add(chunk, &why), SceneAssembler::AddResult::kRejected);
  ASSERT_EQ(assembler.Add(Chunk(7, 0, 3, 2), &why), SceneAssembler::AddResult::kStored);
  EXPECT_EQ(assembler.Add(Chunk(7, 1, 4, 2), &why), SceneAssembler::AddResult::kRejected);
  EXPECT_NE(why.find("earlier chunks said 3"), std::string::npos) << why;
}

TEST(SceneAssemblerTest, DropsAndCountsInvalidMembers) {
  SceneAssembler assembler;
  auto chunk = Chunk(9, 0, 1, 4);
  chunk.elements[1].start_m[0] = NAN;
  chunk.elements[2].depth_m = -1.0f;
  std::string why;
  ASSERT_EQ(assembler.Add(chunk, &why), SceneAssembler::AddResult::kCompleted);
  EXPECT_EQ(assembler.members().size(), 2u);
  EXPECT_EQ(assembler.dropped_members(), 2);
}

TEST(PartitionTest, GroupsHoldAtMostTheCapacityAndCoverEveryMemberOnce) {
  std::vector<SteelMember> members;
  for (int i = 0; i < 1037; ++i) {
    SteelMember m;
    m.id = i;
    m.start_m = Eigen::Vector3f(static_cast<float>(i % 31), static_cast<float>(i / 31), 0.0f);
    m.end_m = m.start_m + Eigen::Vector3f(0, 0, 4);
    members.push_back(m);
  }
  const auto groups = PartitionMembers(members, 200);
  std::set<int> seen;
  for (const auto& g : groups) {
    EXPECT_LE(g.size(), 200u);
    EXPECT_GE(g.size(), 100u);  // median splits keep groups balanced
    for (int i : g) EXPECT_TRUE(seen.insert(i).second);
  }
  EXPECT_EQ(seen.size(), members.size());
}

TEST(StaticSceneMeshTest, ChunksCoverEveryMemberAtBothLevelsOfDetail) {
  SceneAssembler assembler;
  std::string why;
  ASSERT_EQ(assembler.Add(Chunk(3, 0, 1, 450), &why), SceneAssembler::AddResult::kCompleted);
  StaticSceneMesh mesh;
  BuildStaticSceneMesh(assembler.site(), assembler.members(), 200, &mesh);
  // Median splits: 450 -> 2 x 225 -> 4 x ~112, all within the capacity of 200.
  ASSERT_EQ(mesh.chunks.size(), 4u);
  size_t ibeam = 0, box = 0;
  for (const SteelChunk& c : mesh.chunks) {
    ibeam += c.ibeam_index_count / 3;
    box += c.box_index_count / 3;
    EXPECT_EQ(c.ibeam_index_count, static_cast<uint32_t>(c.member_count * kIBeamTriangles * 3));
    EXPECT_EQ(c.box_index_count, static_cast<uint32_t>(c.member_count * kBoxTriangles * 3));
    EXPECT_FALSE(c.bounds.empty());
  }
  EXPECT_EQ(ibeam, 450u * 36u);
  EXPECT_EQ(box, 450u * 12u);
  EXPECT_EQ(mesh.ibeam.triangle_count(), 450u * 36u);
  EXPECT_EQ(mesh.site.triangle_count(), 12u);  // the foundation
  EXPECT_GT(mesh.grid.segment_count(), 0u);
}

TEST(StaticSceneMeshTest, SteelLineVertexIsTheUnlitColourWithTheWidthShareInAlpha) {
  SteelMember beam;
  beam.start_m = Eigen::Vector3f(0.0f, 0.0f, 4.0f);
  beam.end_m = Eigen::Vector3f(6.0f, 0.0f, 4.0f);
  beam.kind = 1;
  beam.depth_m = 0.5f;
  beam.width_m = 0.25f;
  const uint32_t rgba = SteelLineRgba(beam);
  EXPECT_EQ(rgba & 0x00FFFFFFu, PackRgba(SteelColour(1)) & 0x00FFFFFFu);  // lit by the shader, not here
  EXPECT_EQ(rgba >> 24, 85u);  // 0.25 / 0.75 of 255
  beam.width_m = 0.5f;
  EXPECT_EQ(SteelLineRgba(beam) >> 24, 128u);  // a square section: half (127.5 rounds up)
  beam.depth_m = beam.width_m = 0.0f;
  EXPECT_EQ(SteelLineRgba(beam) >> 24, 128u);  // no section: half, never a division by zero
}

}  // namespace
}  // namespace rig::render
