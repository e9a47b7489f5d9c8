#include "physics/quadtree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace rig::physics {
namespace {

constexpr int kMaxLeafCapacity = 1 << 20;
// A node is split only if its children hold at most this many times its entries.
constexpr double kMaxSplitGrowth = 2.0;

// Closed-interval overlap in XY of a node rectangle and a box.
template <typename NodeT>
bool OverlapsXy(const NodeT& node, const Aabb& box) {
  return node.min_x_m <= box.max_m.x() && box.min_m.x() <= node.max_x_m &&
         node.min_y_m <= box.max_m.y() && box.min_m.y() <= node.max_y_m;
}

}  // namespace

QuadTree::QuadTree(std::vector<Aabb> boxes, const QuadTreeParams& params)
    : params_(params), boxes_(std::move(boxes)) {
  if (params_.max_depth < 0 || params_.max_depth > kMaxDepth) {
    throw std::invalid_argument("QuadTreeParams.max_depth = " + std::to_string(params_.max_depth) +
                                ": must be in [0, " + std::to_string(kMaxDepth) + "]");
  }
  if (params_.leaf_capacity < 1 || params_.leaf_capacity > kMaxLeafCapacity) {
    throw std::invalid_argument(
        "QuadTreeParams.leaf_capacity = " + std::to_string(params_.leaf_capacity) +
        ": must be in [1, " + std::to_string(kMaxLeafCapacity) + "]");
  }
  if (boxes_.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("QuadTree: " + std::to_string(boxes_.size()) +
                                " boxes: at most 2^31 - 1 allowed");
  }
  for (size_t i = 0; i < boxes_.size(); ++i) {
    const Aabb& b = boxes_[i];
    if (!b.min_m.allFinite() || !b.max_m.allFinite() ||
        !(b.min_m.array() <= b.max_m.array()).all()) {
      throw std::invalid_argument("QuadTree: box " + std::to_string(i) +
                                  " must have finite coordinates and min_m <= max_m on every "
                                  "axis");
    }
  }
  visit_stamp_.assign(boxes_.size(), 0u);
  if (boxes_.empty()) return;

  Node root;
  root.min_x_m = root.min_y_m = std::numeric_limits<double>::infinity();
  root.max_x_m = root.max_y_m = -std::numeric_limits<double>::infinity();
  for (const Aabb& b : boxes_) {
    root.min_x_m = std::min(root.min_x_m, b.min_m.x());
    root.min_y_m = std::min(root.min_y_m, b.min_m.y());
    root.max_x_m = std::max(root.max_x_m, b.max_m.x());
    root.max_y_m = std::max(root.max_y_m, b.max_m.y());
  }
  nodes_.push_back(root);
  std::vector<int> ids(boxes_.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  Build(0, &ids, 0);
}

// Makes nodes_[node] a leaf holding *ids, or splits it at its midpoints and recurses. Every
// box goes to each child whose closed rectangle it overlaps, so a query that overlaps a box
// anywhere inside the root always reaches a leaf holding it. Build time allocation is fine:
// the tree is built once per scene.
void QuadTree::Build(int node, std::vector<int>* ids, int depth) {
  depth_ = std::max(depth_, depth);
  const bool small = static_cast<int>(ids->size()) <= params_.leaf_capacity;
  if (!small && depth < params_.max_depth) {
    const Node parent = nodes_[static_cast<size_t>(node)];
    const double mid_x_m = 0.5 * (parent.min_x_m + parent.max_x_m);
    const double mid_y_m = 0.5 * (parent.min_y_m + parent.max_y_m);
    Node children[4];
    std::vector<int> child_ids[4];
    for (int c = 0; c < 4; ++c) {
      children[c] = parent;
      children[c].first_child = -1;
      if (c & 1) {
        children[c].min_x_m = mid_x_m;
      } else {
        children[c].max_x_m = mid_x_m;
      }
      if (c & 2) {
        children[c].min_y_m = mid_y_m;
      } else {
        children[c].max_y_m = mid_y_m;
      }
      for (int id : *ids) {
        if (OverlapsXy(children[c], boxes_[static_cast<size_t>(id)])) child_ids[c].push_back(id);
      }
    }
    // A split that would more than double the entries separates little: the boxes mostly
    // span the split lines (the extreme: every child inherits every box). Keep such a node a
    // leaf; otherwise a region where a few boxes overlap is chased down to max_depth along
    // every box edge, and big boxes get copied into thousands of leaves.
    size_t entries = 0;
    for (const auto& list : child_ids) entries += list.size();
    if (static_cast<double>(entries) <= kMaxSplitGrowth * static_cast<double>(ids->size())) {
      const int first = static_cast<int>(nodes_.size());
      nodes_[static_cast<size_t>(node)].first_child = first;
      for (const Node& child : children) nodes_.push_back(child);
      ids->clear();
      ids->shrink_to_fit();
      for (int c = 0; c < 4; ++c) Build(first + c, &child_ids[c], depth + 1);
      return;
    }
  }
  Node& leaf = nodes_[static_cast<size_t>(node)];
  leaf.item_begin = static_cast<int>(items_.size());
  leaf.item_count = static_cast<int>(ids->size());
  items_.insert(items_.end(), ids->begin(), ids->end());
}

void QuadTree::Query(const Aabb& box, std::vector<int>* out) const {
  if (nodes_.empty()) return;
  if (++query_stamp_ == 0) {
    // Wrapped after 2^32 queries: stale stamps could match again, so start over.
    std::fill(visit_stamp_.begin(), visit_stamp_.end(), 0u);
    query_stamp_ = 1;
  }
  // Depth-first with a fixed stack: each level pops one node and pushes at most four, so
  // 3 * depth + 1 entries suffice.
  int stack[3 * kMaxDepth + 4];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<size_t>(stack[--top])];
    if (!OverlapsXy(node, box)) continue;
    if (node.first_child >= 0) {
      for (int c = 0; c < 4; ++c) stack[top++] = node.first_child + c;
      continue;
    }
    const int* item = items_.data() + node.item_begin;
    const int* const end = item + node.item_count;
    for (; item != end; ++item) {
      const int id = *item;
      uint32_t& stamp = visit_stamp_[static_cast<size_t>(id)];
      if (stamp == query_stamp_) continue;
      stamp = query_stamp_;
      if (boxes_[static_cast<size_t>(id)].Overlaps(box)) out->push_back(id);
    }
  }
}

int QuadTree::leaf_count() const {
  int leaves = 0;
  for (const Node& node : nodes_) leaves += node.first_child < 0 ? 1 : 0;
  return leaves;
}

double QuadTree::duplication() const {
  if (boxes_.empty()) return 0.0;
  return static_cast<double>(items_.size()) / static_cast<double>(boxes_.size());
}

}  // namespace rig::physics
