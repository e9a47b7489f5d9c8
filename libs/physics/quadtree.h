// The paper's collision broad phase (Chi & Kang 2010, section 8): a quadtree over the site in
// the world XY plane, so that a moving object (the hook, the load, ...) is tested only against
// the boxes in the leaves it overlaps instead of against every structural element.
//
// Our own structure, not ODE's dQuadTreeSpace: ODE's tree stores each geom in the deepest
// block that strictly contains it, so every member that straddles a block boundary (on a
// regular steel grid that is most beams) sits high in the tree and is tested by every query.
// Here a box is stored in every leaf it overlaps instead, and a visit stamp removes the
// duplicates at query time.
#pragma once

#include <cstdint>
#include <vector>

#include "physics/steel_scene.h"

namespace rig::physics {

// Parameters (defaults in brackets):
//   max_depth      [8]  levels below the root, in [0, kMaxDepth]; 0 = a single leaf.
//   leaf_capacity  [16] a node holding more boxes than this is split in four at its
//                       midpoints, in [1, 1 << 20]; not beyond max_depth, and not where the
//                       four children would hold more than twice the node's entries (boxes
//                       that mostly span the split lines stay together in one leaf). 16, not
//                       8: the tree does not split z, so a leaf at a grid node of a 10 storey
//                       frame holds its ~40 stacked column and beam ends whatever the
//                       capacity; 8 only deepens the tree (2x the build time at 26820
//                       members, same query time).
struct QuadTreeParams {
  int max_depth = 8;
  int leaf_capacity = 16;
};

class QuadTree {
 public:
  static constexpr int kMaxDepth = 16;

  // Builds the tree once over `boxes` (world frame, m); box i gets id i. The root is the XY
  // bounding rectangle of all boxes; z is not partitioned, only checked in Query. Throws
  // std::invalid_argument for parameters out of range or a box with a non-finite coordinate
  // or min_m > max_m on some axis.
  explicit QuadTree(std::vector<Aabb> boxes, const QuadTreeParams& params = {});

  // Appends to *out the id of every box that overlaps `box` in 3D (closed intervals, so
  // touching counts, as in ODE's AABB test), each id once, in no particular order. Does not
  // clear *out. Allocates nothing on the heap unless *out has to grow.
  //
  // Not thread-safe, although const: it writes the mutable visit stamps. Concurrent queries
  // on one tree race; give each thread its own tree.
  void Query(const Aabb& box, std::vector<int>* out) const;

  int size() const { return static_cast<int>(boxes_.size()); }
  const Aabb& box(int id) const { return boxes_[static_cast<size_t>(id)]; }

  // Shape of the built tree, for tests and tuning.
  int node_count() const { return static_cast<int>(nodes_.size()); }
  int leaf_count() const;
  int depth() const { return depth_; }
  // Leaf entries over boxes: how often a box is stored, on average (>= 1 when non-empty).
  double duplication() const;

 private:
  struct Node {
    double min_x_m = 0.0, min_y_m = 0.0, max_x_m = 0.0, max_y_m = 0.0;
    int first_child = -1;  // index of 4 consecutive children in nodes_; -1 for a leaf
    int item_begin = 0;    // leaf: first entry in items_
    int item_count = 0;    // leaf: number of entries in items_
  };

  void Build(int node, std::vector<int>* ids, int depth);

  QuadTreeParams params_;
  std::vector<Aabb> boxes_;
  std::vector<Node> nodes_;
  std::vector<int> items_;  // the leaves' box ids, one run per leaf
  int depth_ = 0;
  // visit_stamp_[id] == query_stamp_ once box id was seen by the current Query.
  mutable std::vector<uint32_t> visit_stamp_;
  mutable uint32_t query_stamp_ = 0;
};

}  // namespace rig::physics
