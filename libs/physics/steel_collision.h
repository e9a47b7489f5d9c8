// Collision geometry of the steel frame and the broad phase that finds which members a moving
// object (rope pieces, hook blocks, spreaders, the load, booms) may touch.
//
// Every member is one static ODE box (no body) oriented along its axis; the set owns the
// geoms, their GeomTags and, for the ODE broad phases, the space holding them. The paper's
// broad phase is our own quadtree (physics/quadtree.h); ODE's quadtree, hash and simple
// spaces are kept behind the same interface for comparison (bench/broad_phase_bench.cc).
#pragma once

#include <ode/ode.h>

#include <memory>
#include <string>
#include <vector>

#include "physics/geom_tag.h"
#include "physics/quadtree.h"
#include "physics/steel_scene.h"

namespace rig::physics {

enum class BroadPhase {
  kOwnQuadTree,  // "quadtree": physics/quadtree.h over the members' AABBs (the paper's)
  kOdeQuadTree,  // "ode-quadtree": dQuadTreeSpaceCreate sized to the frame
  kOdeHash,      // "hash": dHashSpaceCreate with ODE's default levels
  kOdeSimple,    // "simple": dSimpleSpaceCreate, every pair tested
};

// "quadtree", "ode-quadtree", "hash", "simple" (the names ParseBroadPhase accepts).
const char* BroadPhaseName(BroadPhase kind);

// Inverse of BroadPhaseName. Throws std::invalid_argument naming the text and the four
// allowed names.
BroadPhase ParseBroadPhase(const std::string& name);

// ODE category bit of every steel geom. Steel geoms collide with everything except steel
// (collide bits = ~kSteelCategoryBits), so members never test against each other, even in
// dSpaceCollide of the steel space itself.
inline constexpr unsigned long kSteelCategoryBits = 1ul << 1;

// Parameters (defaults in brackets):
//   quadtree            [max_depth 8, leaf_capacity 16] our tree, for kOwnQuadTree.
//   ode_quadtree_depth  [0]  depth of dQuadTreeSpaceCreate, in [0, 10]; 0 = chosen from the
//                            member count (about 8 members per leaf, between 1 and 8 levels).
struct SteelCollisionOptions {
  QuadTreeParams quadtree;
  int ode_quadtree_depth = 0;
};

// Section orientation of the boxes: local x along the member axis (length = axis length),
// local z the section depth, local y the flange width. The depth direction is world z made
// perpendicular to the axis (beams stand upright), or world x for a vertical member.
//
// ODE must be initialised (dInitODE2, or a live physics::OdeLibrary) before construction
// and stay so until destruction. Not thread-safe: use one set from one thread at a time.
class SteelCollisionSet {
 public:
  // Throws std::invalid_argument for an element with a non-positive or non-finite length,
  // depth or width, for element ids that are not 0..n-1 in order, or for options out of
  // range.
  SteelCollisionSet(const std::vector<SteelElement>& elements, BroadPhase kind,
                    const SteelCollisionOptions& options = {});
  ~SteelCollisionSet();
  SteelCollisionSet(const SteelCollisionSet&) = delete;
  SteelCollisionSet& operator=(const SteelCollisionSet&) = delete;
  SteelCollisionSet(SteelCollisionSet&&) = delete;
  SteelCollisionSet& operator=(SteelCollisionSet&&) = delete;

  // Calls callback(data, moving_geom, steel_geom) for every candidate pair: a geom of
  // moving_space and a steel geom whose ODE AABBs overlap (closed intervals) and whose
  // category/collide bits allow a test. Candidates only: the callback runs dCollide.
  //
  // Argument order: the moving geom always comes first. ODE's manual promises no order for
  // dSpaceCollide2 (ODE 0.16.2 happens to put the first space's geom first; older releases
  // swapped depending on which space had fewer geoms), so the ODE broad phases go through a
  // small trampoline that orders each pair. A callback shared with other dSpaceCollide
  // calls must still check the GeomTags (dGeomGetData) and never assume the order there.
  //
  // Every broad phase reports the same pairs (the own quadtree indexes the steel geoms' ODE
  // AABBs and applies ODE's bit filter), in a different order, except that ODE may drop a
  // few more for geom classes that override ODE's per-class AABB test (none of box,
  // sphere, capsule, cylinder does). Disabled moving geoms are skipped in every broad
  // phase (ODE 0.16.2's dSpaceCollide2 would report them). A space nested in moving_space
  // is descended into: the callback only sees plain geoms. moving_space must not be an ODE
  // quadtree space for kOwnQuadTree (ODE's quadtree does not implement dSpaceGetGeom):
  // std::invalid_argument. The callback must not add geoms to or remove geoms from either
  // space, nor call CollideWith on this set. Throws std::invalid_argument for a null space
  // or callback.
  void CollideWith(dSpaceID moving_space, void* data, dNearCallback* callback);

  int size() const { return static_cast<int>(elements_.size()); }
  const SteelElement& element(int i) const { return elements_[static_cast<size_t>(i)]; }
  dGeomID geom(int i) const { return geoms_[static_cast<size_t>(i)]; }
  const GeomTag& tag(int i) const { return tags_[static_cast<size_t>(i)]; }
  BroadPhase broad_phase() const { return kind_; }
  // The ODE space holding the steel geoms; nullptr for kOwnQuadTree, whose geoms are in no
  // space. Owned by the set.
  dSpaceID space() const { return space_; }
  // The own quadtree; nullptr unless kOwnQuadTree.
  const QuadTree* quadtree() const { return quadtree_.get(); }

 private:
  BroadPhase kind_;
  std::vector<SteelElement> elements_;
  std::vector<GeomTag> tags_;  // tags_[i] is the data of geoms_[i]; never resized
  std::vector<dGeomID> geoms_;
  dSpaceID space_ = nullptr;
  std::unique_ptr<QuadTree> quadtree_;
  std::vector<int> candidates_;  // Query scratch, reserved to size(): no allocation per call
};

}  // namespace rig::physics
