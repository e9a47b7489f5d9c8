#include "render/decode.h"

#include <gtest/gtest.h>

#include <vector>

#include "render/site_feed.h"

namespace rig::render {
namespace {

template <typename T>
std::vector<uint8_t> Encode(const T& message) {
  std::vector<uint8_t> bytes(static_cast<size_t>(message.getEncodedSize()));
  EXPECT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return bytes;
}

crane_msgs::lcmt_world_state World(int64_t utime) {
  crane_msgs::lcmt_world_state w{};
  w.utime = utime;
  w.real_time_factor = 1.0;
  crane_msgs::lcmt_crane_state c{};
  c.name = "main";
  c.rated_capacity_n = 1e6;
  w.cranes.push_back(c);
  w.num_cranes = 1;
  crane_msgs::lcmt_body_pose b{};
  b.quaternion_wxyz[0] = 1.0f;
  b.kind = 3;
  b.crane_index = -1;
  w.bodies.push_back(b);
  w.num_bodies = 1;
  return w;
}

crane_msgs::lcmt_scene_description Scene(int elements) {
  crane_msgs::lcmt_scene_description s{};
  s.scene_hash = 42;
  s.chunk_count = 1;
  s.total_elements = elements;
  s.num_cranes = 1;
  crane_msgs::lcmt_crane_geometry g{};
  g.name = "main";
  g.d1_m = 3.0;
  g.boom_length_m = 60.0;
  g.track_length_m = 10.0;
  g.track_gauge_m = 8.0;
  g.hook_block_size_m[0] = g.hook_block_size_m[1] = g.hook_block_size_m[2] = 1.0;
  g.sling_length_m = 3.0;
  s.cranes.push_back(g);
  s.load_length_m = 30.0;
  s.load_diameter_m = 4.5;
  s.foundation_size_m[0] = s.foundation_size_m[1] = s.foundation_size_m[2] = 1.0;
  s.num_saddles = 1;
  s.saddle_center_world_m.push_back({0.0, 0.0, 0.5});
  s.saddle_size_m.push_back({1.0, 1.0, 1.0});
  for (int i = 0; i < elements; ++i) {
    crane_msgs::lcmt_steel_element e{};
    e.id = i;
    e.end_m[2] = 4.0f;
    e.depth_m = 0.4f;
    e.width_m = 0.3f;
    s.elements.push_back(e);
  }
  s.num_elements = elements;
  return s;
}

TEST(DecodeTest, AcceptsWellFormedMessages) {
  const auto world_bytes = Encode(World(1234));
  crane_msgs::lcmt_world_state world;
  std::string why;
  ASSERT_TRUE(DecodeOrReject(world_bytes.data(), static_cast<int64_t>(world_bytes.size()), &world, &why)) << why;
  EXPECT_EQ(world.utime, 1234);
  const auto scene_bytes = Encode(Scene(3));
  crane_msgs::lcmt_scene_description scene;
  ASSERT_TRUE(DecodeOrReject(scene_bytes.data(), static_cast<int64_t>(scene_bytes.size()), &scene, &why)) << why;
  EXPECT_EQ(scene.elements.size(), 3u);
}

TEST(DecodeTest, RejectsTruncatedForeignAndOversizedPackets) {
  auto bytes = Encode(World(1));
  crane_msgs::lcmt_world_state world;
  std::string why;
  EXPECT_FALSE(DecodeOrReject(bytes.data(), static_cast<int64_t>(bytes.size()) - 3, &world, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_FALSE(DecodeOrReject(bytes.data(), 4, &world, &why));
  const auto scene_bytes = Encode(Scene(1));
  why.clear();
  EXPECT_FALSE(DecodeOrReject(scene_bytes.data(), static_cast<int64_t>(scene_bytes.size()), &world, &why));
  EXPECT_FALSE(why.empty());
  std::vector<uint8_t> huge(1 << 20, 0);
  std::copy(bytes.begin(), bytes.end(), huge.begin());
  EXPECT_FALSE(DecodeOrReject(huge.data(), static_cast<int64_t>(huge.size()), &world, &why));
}

TEST(DecodeTest, RejectsAnElementCountThatThePacketCannotHold) {
  // num_elements is the last field before the elements: with none, the last 4 bytes.
  auto bytes = Encode(Scene(0));
  for (size_t i = bytes.size() - 4; i < bytes.size(); ++i) bytes[i] = i == bytes.size() - 4 ? 0x7F : 0xFF;
  crane_msgs::lcmt_scene_description scene;
  std::string why;
  EXPECT_FALSE(DecodeOrReject(bytes.data(), static_cast<int64_t>(bytes.size()), &scene, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_LT(scene.elements.capacity(), 1000u);  // nothing was allocated for the claim
}

TEST(SiteFeedTest, CountsRejectedPacketsAndKeepsGoodOnes) {
  SiteFeed feed;
  const std::vector<uint8_t> junk(100, 0xAB);
  feed.OnPacket(kWorldStateChannel, junk.data(), static_cast<int64_t>(junk.size()));
  feed.OnPacket(kSceneChannel, junk.data(), static_cast<int64_t>(junk.size()));
  EXPECT_EQ(feed.rejected_packets(), 2);
  const auto world = Encode(World(5000));
  feed.OnPacket(kWorldStateChannel, world.data(), static_cast<int64_t>(world.size()));
  const auto scene = Encode(Scene(2));
  feed.OnPacket(kSceneChannel, scene.data(), static_cast<int64_t>(scene.size()));
  feed.OnPacket("other_channel", junk.data(), static_cast<int64_t>(junk.size()));
  EXPECT_EQ(feed.rejected_packets(), 2);
  EXPECT_TRUE(feed.states().has_state());
  EXPECT_EQ(feed.states().latest_utime(), 5000);
  EXPECT_TRUE(feed.scene().complete());
  EXPECT_EQ(feed.scene().members().size(), 2u);
}

TEST(SiteFeedTest, ABacktrackIsDrawnAtTheFirstStateOfItsEpoch) {
  // Epoch 0 at sim 20 s, then the instructor's backtrack: epoch 1 at sim 10 s. The very next
  // frame samples the restored state (no interpolation toward the abandoned timeline, no wait for
  // a second state), and an old-epoch straggler after it is not drawn.
  SiteFeed feed;
  for (int64_t t : {19'950'000, 20'000'000}) {
    const auto bytes = Encode(World(t));
    feed.OnPacket(kWorldStateChannel, bytes.data(), static_cast<int64_t>(bytes.size()));
  }
  crane_msgs::lcmt_world_state back = World(10'000'000);
  back.epoch = 1;
  back.load_tilt_rad = 0.25;
  const auto restored = Encode(back);
  feed.OnPacket(kWorldStateChannel, restored.data(), static_cast<int64_t>(restored.size()));
  RenderState frame;
  ASSERT_TRUE(feed.states().Sample(feed.states().latest_utime(), &frame));
  EXPECT_EQ(frame.utime, 10'000'000);
  EXPECT_DOUBLE_EQ(frame.load_tilt_rad, 0.25);
  EXPECT_EQ(feed.epochs_seen(), 2);
  EXPECT_EQ(feed.latest_world().epoch, 1);
  const auto straggler = Encode(World(20'016'000));  // epoch 0, sent before the backtrack
  feed.OnPacket(kWorldStateChannel, straggler.data(), static_cast<int64_t>(straggler.size()));
  EXPECT_EQ(feed.latest_world().epoch, 1) << "an old epoch's state was taken after the backtrack";
}

}  // namespace
}  // namespace rig::render
