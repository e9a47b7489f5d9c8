// The steel's level of detail: which chunks are drawn as I-beams, boxes or lines, from the size
// their sections take on screen (hand-worked pixel spans, not the renderer's own figures).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/renderer.h"
#include "render/scene_cache.h"

namespace rig::render {
namespace {

// Pixels a metre spans at 1 m: 0.5 * P11 * H, P11 = 1 / tan(fov_y / 2).
float PixelsPerMetreAt1m(float fov_y_deg, int height_px) {
  return 0.5f * height_px / std::tan(0.5f * fov_y_deg * static_cast<float>(M_PI) / 180.0f);
}

TEST(SteelDetail, AnIBeamWhereA04mSectionSpansAtLeast5PxWithin1Percent) {
  const RendererSettings settings;  // 75 m cap, I-beams from 5 px, lines below 5 px
  // 1280x720, 55 deg: 691.1 px/m at 1 m, a 0.4 m section spans 5 px at 55.3 m.
  const float big = PixelsPerMetreAt1m(55.0f, 720);
  ASSERT_NEAR(big, 691.1f, 0.5f);
  EXPECT_EQ(ChooseSteelDetail(54.7f, 0.4f, big, settings), SteelDetail::kIBeam);
  EXPECT_EQ(ChooseSteelDetail(55.9f, 0.4f, big, settings), SteelDetail::kLine);
  // A station's 640x540 window, same view: 518.3 px/m, 5 px at 41.5 m.
  const float station = PixelsPerMetreAt1m(55.0f, 540);
  EXPECT_EQ(ChooseSteelDetail(41.0f, 0.4f, station, settings), SteelDetail::kIBeam);
  EXPECT_EQ(ChooseSteelDetail(42.0f, 0.4f, station, settings), SteelDetail::kLine);
}

TEST(SteelDetail, TheDistanceCapAndTheLineRuleStillHold) {
  RendererSettings settings;
  const float big = PixelsPerMetreAt1m(55.0f, 720);
  // A 2 m deep girder spans 18 px at 76 m: big enough, but beyond the 75 m cap, so a box; it
  // spans 5 px at 276 m, a line beyond.
  EXPECT_EQ(ChooseSteelDetail(76.0f, 2.0f, big, settings), SteelDetail::kBox);
  EXPECT_EQ(ChooseSteelDetail(74.0f, 2.0f, big, settings), SteelDetail::kIBeam);
  EXPECT_EQ(ChooseSteelDetail(270.0f, 2.0f, big, settings), SteelDetail::kBox);
  EXPECT_EQ(ChooseSteelDetail(282.0f, 2.0f, big, settings), SteelDetail::kLine);
  // With lines only below 1.5 px: 0.4 m spans 1.5 px at 184 m, a line beyond, a box before.
  settings.line_below_px = 1.5f;
  EXPECT_EQ(ChooseSteelDetail(180.0f, 0.4f, big, settings), SteelDetail::kBox);
  EXPECT_EQ(ChooseSteelDetail(190.0f, 0.4f, big, settings), SteelDetail::kLine);
  settings.line_below_px = 0.0f;  // lines off: boxes to the horizon
  EXPECT_EQ(ChooseSteelDetail(5000.0f, 0.4f, big, settings), SteelDetail::kBox);
  settings.ibeam_above_px = 0.0f;  // the pixel rule off: the cap alone, as before it existed
  EXPECT_EQ(ChooseSteelDetail(74.0f, 0.01f, big, settings), SteelDetail::kIBeam);
}

TEST(SteelDetail, LinesAreAsWideAsTheSectionLooksRoundedFrom1PxToTheDriversWidest) {
  const float big = PixelsPerMetreAt1m(55.0f, 720);  // 691.1 px/m at 1 m
  // 0.5 m at 100 m: 3.46 px; at 60 m: 5.76 px; at 1000 m: 0.35 px.
  EXPECT_EQ(SteelLineWidthPx(100.0f, 0.5f, big, 255.0f), 3.0f);
  EXPECT_EQ(SteelLineWidthPx(60.0f, 0.5f, big, 255.0f), 6.0f);
  EXPECT_EQ(SteelLineWidthPx(1000.0f, 0.5f, big, 255.0f), 1.0f);
  EXPECT_EQ(SteelLineWidthPx(60.0f, 0.5f, big, 4.0f), 4.0f);  // the driver's widest
  EXPECT_EQ(SteelLineWidthPx(60.0f, 0.5f, big, 1.0f), 1.0f);  // no wide lines (forward-compatible)
  EXPECT_EQ(SteelLineWidthPx(0.0f, 0.5f, big, 8.0f), 8.0f);   // at the eye: no division by zero
}

// N members along a line, 1 m apart (the median splits only need distinct positions).
std::vector<SteelMember> MembersInARow(int n) {
  std::vector<SteelMember> members(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    members[static_cast<size_t>(i)].start_m = Eigen::Vector3f(static_cast<float>(i), 0.0f, 0.0f);
    members[static_cast<size_t>(i)].end_m = Eigen::Vector3f(static_cast<float>(i), 0.0f, 5.0f);
  }
  return members;
}

TEST(SteelDetail, AutomaticChunksHoldAtMostA64thOfTheMembers32To200) {
  EXPECT_EQ(AutoChunkMembers(0, 2682), 41);
  EXPECT_EQ(AutoChunkMembers(0, 26820), 200);  // capped
  EXPECT_EQ(AutoChunkMembers(0, 450), 32);     // floor
  EXPECT_EQ(AutoChunkMembers(0, 0), 32);
  EXPECT_EQ(AutoChunkMembers(77, 2682), 77);   // the option wins
  // What the median splits make of it: 64 to 128 chunks, none over the capacity.
  for (int n : {2682, 5000, 12800}) {
    const int capacity = AutoChunkMembers(0, static_cast<size_t>(n));
    const auto chunks = PartitionMembers(MembersInARow(n), capacity);
    EXPECT_GE(chunks.size(), 64u) << n;
    EXPECT_LE(chunks.size(), 128u) << n;
    for (const auto& c : chunks) EXPECT_LE(static_cast<int>(c.size()), capacity) << n;
  }
  EXPECT_EQ(PartitionMembers(MembersInARow(2682), 41).size(), 122u);  // the shipped frame's count
}

}  // namespace
}  // namespace rig::render
