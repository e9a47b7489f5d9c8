#include "physics/quadtree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rig::physics {
namespace {

Aabb Box(double x0, double y0, double z0, double x1, double y1, double z1) {
  Aabb box;
  box.min_m = Eigen::Vector3d(x0, y0, z0);
  box.max_m = Eigen::Vector3d(x1, y1, z1);
  return box;
}

// Boxes of a few sizes scattered over a 200 m x 200 m x 60 m site: mostly member-sized,
// some long (beams, booms) and a few very large ones that span many leaves.
std::vector<Aabb> RandomBoxes(std::mt19937* rng, int count, double max_size_m) {
  std::uniform_real_distribution<double> position(-100.0, 100.0);
  std::uniform_real_distribution<double> height(0.0, 60.0);
  std::uniform_real_distribution<double> size(0.0, max_size_m);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Aabb> boxes;
  for (int i = 0; i < count; ++i) {
    const double scale = unit(*rng) < 0.02 ? 10.0 : (unit(*rng) < 0.2 ? 4.0 : 1.0);
    const Eigen::Vector3d low(position(*rng), position(*rng), height(*rng));
    const Eigen::Vector3d extent(scale * size(*rng), scale * size(*rng), size(*rng));
    Aabb box;
    box.min_m = low;
    box.max_m = low + extent;
    boxes.push_back(box);
  }
  return boxes;
}

std::vector<int> BruteForce(const std::vector<Aabb>& boxes, const Aabb& query) {
  std::vector<int> ids;
  for (size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].Overlaps(query)) ids.push_back(static_cast<int>(i));
  }
  return ids;
}

struct Case {
  QuadTreeParams params;
  const char* name;
};

class QuadTreeRandomTest : public ::testing::TestWithParam<Case> {};

TEST_P(QuadTreeRandomTest, QueryEqualsBruteForceOnRandomBoxes) {
  std::mt19937 rng(20100501);
  const std::vector<Aabb> boxes = RandomBoxes(&rng, 2000, 8.0);
  const QuadTree tree(boxes, GetParam().params);
  ASSERT_EQ(tree.size(), 2000);
  EXPECT_LE(tree.depth(), GetParam().params.max_depth);

  const std::vector<Aabb> queries = RandomBoxes(&rng, 1000, 12.0);
  std::vector<int> found;
  found.reserve(boxes.size());
  int non_empty = 0;
  for (size_t q = 0; q < queries.size(); ++q) {
    found.clear();
    tree.Query(queries[q], &found);
    const std::set<int> unique(found.begin(), found.end());
    ASSERT_EQ(unique.size(), found.size()) << "an id came back twice, query " << q;
    std::vector<int> sorted = found;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted, BruteForce(boxes, queries[q])) << "query " << q;
    non_empty += found.empty() ? 0 : 1;
  }
  // The data must exercise the tree, not only empty answers.
  EXPECT_GT(non_empty, 300);
}

INSTANTIATE_TEST_SUITE_P(Shapes, QuadTreeRandomTest,
                         ::testing::Values(Case{{}, "default"}, Case{{8, 8}, "capacity_8"},
                                           Case{{0, 8}, "single_leaf"}, Case{{16, 1}, "deepest"},
                                           Case{{4, 64}, "shallow_fat"}, Case{{6, 2}, "medium"}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

TEST(QuadTreeTest, TouchingCountsAndZIsChecked) {
  const std::vector<Aabb> boxes = {Box(0, 0, 0, 1, 1, 1), Box(1, 0, 0, 2, 1, 1),
                                   Box(0, 0, 5, 1, 1, 6)};
  const QuadTree tree(boxes, {8, 1});
  std::vector<int> found;
  tree.Query(Box(1, 0.5, 0.5, 1, 0.5, 0.5), &found);  // a point on the shared face
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<int>{0, 1}));
  found.clear();
  tree.Query(Box(0.2, 0.2, 2, 0.8, 0.8, 4), &found);  // above box 0, below box 2
  EXPECT_TRUE(found.empty());
}

TEST(QuadTreeTest, QueryAppendsAndDoesNotAllocateWithCapacity) {
  std::mt19937 rng(7);
  const std::vector<Aabb> boxes = RandomBoxes(&rng, 500, 8.0);
  const QuadTree tree(boxes);
  std::vector<int> found;
  found.reserve(boxes.size() + 1);
  found.push_back(-1);
  const int* data = found.data();
  const size_t capacity = found.capacity();
  tree.Query(Box(-100, -100, 0, 100, 100, 100), &found);  // everything
  EXPECT_EQ(found.front(), -1);
  EXPECT_EQ(found.size(), boxes.size() + 1);
  EXPECT_EQ(found.data(), data);
  EXPECT_EQ(found.capacity(), capacity);
}

TEST(QuadTreeTest, IdenticalAndSpanningBoxesTerminateAndDeduplicate) {
  std::vector<Aabb> boxes(50, Box(3, 3, 0, 4, 4, 1));
  boxes.push_back(Box(-50, -50, 0, 50, 50, 1));  // spans every leaf
  const QuadTree tree(boxes, {QuadTree::kMaxDepth, 1});
  std::vector<int> found;
  tree.Query(Box(3.5, 3.5, 0.5, 3.5, 3.5, 0.5), &found);
  EXPECT_EQ(found.size(), boxes.size());
  found.clear();
  tree.Query(Box(-40, -40, 0, -39, -39, 1), &found);
  EXPECT_EQ(found, (std::vector<int>{50}));
  EXPECT_GE(tree.duplication(), 1.0);
}

TEST(QuadTreeTest, EmptyTreeFindsNothing) {
  const QuadTree tree({});
  std::vector<int> found;
  tree.Query(Box(-1, -1, -1, 1, 1, 1), &found);
  EXPECT_TRUE(found.empty());
  EXPECT_EQ(tree.node_count(), 0);
}

std::string ThrownMessage(std::vector<Aabb> boxes, const QuadTreeParams& params) {
  try {
    QuadTree tree(std::move(boxes), params);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(nothing thrown)";
}

TEST(QuadTreeTest, RejectsBadParametersAndBoxes) {
  EXPECT_EQ(ThrownMessage({}, {17, 8}), "QuadTreeParams.max_depth = 17: must be in [0, 16]");
  EXPECT_EQ(ThrownMessage({}, {8, 0}), "QuadTreeParams.leaf_capacity = 0: must be in [1, 1048576]");
  EXPECT_EQ(ThrownMessage({Box(0, 0, 0, 1, 1, 1), Box(0, 0, 2, 1, 1, 1)}, {}),
            "QuadTree: box 1 must have finite coordinates and min_m <= max_m on every axis");
  EXPECT_NE(ThrownMessage({Box(0, 0, 0, std::nan(""), 1, 1)}, {}).find("box 0"), std::string::npos);
}

}  // namespace
}  // namespace rig::physics
