#include "physics/steel_collision.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace rig::physics {
namespace {

constexpr int kMaxOdeQuadTreeDepth = 10;  // (4^11 - 1) / 3 blocks = 1.4 M, ~80 MB: enough
constexpr double kOdeQuadTreeMarginM = 1.0;

struct OrderedCall {
  void* data;
  dNearCallback* callback;
  dSpaceID steel_space;
};

// dSpaceCollide2 hands pairs over in either order; put the moving geom first. A moving
// "geom" that is itself a space (nested in the moving space) is descended into, so the
// user's callback only ever sees plain geoms.
void PutMovingFirst(void* data, dGeomID a, dGeomID b) {
  auto* call = static_cast<OrderedCall*>(data);
  const bool a_is_steel = dGeomGetSpace(a) == call->steel_space;
  dGeomID moving = a_is_steel ? b : a;
  dGeomID steel = a_is_steel ? a : b;
  // ODE 0.16.2's dSpaceCollide2 of two spaces checks the enabled flag only of the geoms of
  // the space it asks for partners, not of the geoms it iterates (here the moving ones), so
  // disabled moving geoms come through although the ODE manual says they are ignored.
  if (!dGeomIsEnabled(moving)) return;
  if (dGeomIsSpace(moving)) {
    dSpaceCollide2(moving, steel, data, &PutMovingFirst);
    return;
  }
  call->callback(call->data, moving, steel);
}

void CheckElement(const SteelElement& element, size_t index) {
  const std::string where = "SteelCollisionSet: element " + std::to_string(index);
  if (element.id != static_cast<int>(index)) {
    throw std::invalid_argument(where + " has id " + std::to_string(element.id) +
                                ": ids must be 0..n-1 in order");
  }
  const double length_m = (element.end_m - element.start_m).norm();
  if (!element.start_m.allFinite() || !element.end_m.allFinite() || !(length_m > 0.0)) {
    throw std::invalid_argument(where + ": start_m and end_m must be finite and distinct");
  }
  if (!std::isfinite(element.depth_m) || element.depth_m <= 0.0 ||
      !std::isfinite(element.width_m) || element.width_m <= 0.0) {
    throw std::invalid_argument(where + ": depth_m and width_m must be finite and > 0 m");
  }
}

// Depth for ODE's quadtree: about 8 members per leaf block, between 1 and 8 levels.
int AutoOdeQuadTreeDepth(size_t count) {
  int depth = 1;
  while (depth < 8 && (static_cast<size_t>(1) << (2 * depth)) * 8 < count) ++depth;
  return depth;
}

// The box of one member, in no space yet, with the section orientation documented in the
// header.
dGeomID CreateMemberBox(const SteelElement& element) {
  const double length_m = (element.end_m - element.start_m).norm();
  const Eigen::Matrix3d axes = MemberAxes(element);
  dMatrix3 rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rotation[4 * i + j] = axes(i, j);
    rotation[4 * i + 3] = 0.0;
  }
  const Eigen::Vector3d centre_m = 0.5 * (element.start_m + element.end_m);
  dGeomID box = dCreateBox(nullptr, length_m, element.width_m, element.depth_m);
  dGeomSetPosition(box, centre_m.x(), centre_m.y(), centre_m.z());
  dGeomSetRotation(box, rotation);
  dGeomSetCategoryBits(box, kSteelCategoryBits);
  dGeomSetCollideBits(box, ~kSteelCategoryBits);
  return box;
}

}  // namespace

const char* BroadPhaseName(BroadPhase kind) {
  switch (kind) {
    case BroadPhase::kOwnQuadTree:
      return "quadtree";
    case BroadPhase::kOdeQuadTree:
      return "ode-quadtree";
    case BroadPhase::kOdeHash:
      return "hash";
    case BroadPhase::kOdeSimple:
      return "simple";
  }
  return "unknown";
}

BroadPhase ParseBroadPhase(const std::string& name) {
  for (BroadPhase kind : {BroadPhase::kOwnQuadTree, BroadPhase::kOdeQuadTree, BroadPhase::kOdeHash,
                          BroadPhase::kOdeSimple}) {
    if (name == BroadPhaseName(kind)) return kind;
  }
  throw std::invalid_argument("broad phase \"" + name +
                              "\": must be one of quadtree, ode-quadtree, hash, simple");
}

SteelCollisionSet::SteelCollisionSet(const std::vector<SteelElement>& elements, BroadPhase kind,
                                     const SteelCollisionOptions& options)
    : kind_(kind), elements_(elements) {
  if (options.ode_quadtree_depth < 0 || options.ode_quadtree_depth > kMaxOdeQuadTreeDepth) {
    throw std::invalid_argument(
        "SteelCollisionOptions.ode_quadtree_depth = " + std::to_string(options.ode_quadtree_depth) +
        ": must be in [0, " + std::to_string(kMaxOdeQuadTreeDepth) + "] (0 = automatic)");
  }
  for (size_t i = 0; i < elements_.size(); ++i) CheckElement(elements_[i], i);
  if (kind_ == BroadPhase::kOwnQuadTree) {
    // Fail on bad parameters before any ODE object exists.
    QuadTree probe({}, options.quadtree);
  }

  // Filled completely before any geom points into it, and never resized afterwards.
  tags_.resize(elements_.size());
  for (size_t i = 0; i < tags_.size(); ++i) {
    tags_[i].kind = GeomKind::kSteel;
    tags_[i].crane_index = -1;
    tags_[i].index = static_cast<int32_t>(i);
  }

  try {
    switch (kind_) {
      case BroadPhase::kOwnQuadTree:
        break;  // geoms in no space: the quadtree is the only index
      case BroadPhase::kOdeQuadTree: {
        Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
        Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
        for (size_t i = 0; i < elements_.size(); ++i) {
          const Aabb box = ElementAabb(elements_[i]);
          min_m = i == 0 ? box.min_m : min_m.cwiseMin(box.min_m);
          max_m = i == 0 ? box.max_m : max_m.cwiseMax(box.max_m);
        }
        // ODE keeps a geom in a block only if its AABB is strictly inside, so pad the root.
        dVector3 centre, extents;
        for (int i = 0; i < 3; ++i) {
          centre[i] = 0.5 * (min_m[i] + max_m[i]);
          extents[i] = 0.5 * (max_m[i] - min_m[i]) + kOdeQuadTreeMarginM;
        }
        centre[3] = extents[3] = 0.0;
        const int depth = options.ode_quadtree_depth > 0 ? options.ode_quadtree_depth
                                                         : AutoOdeQuadTreeDepth(elements_.size());
        space_ = dQuadTreeSpaceCreate(nullptr, centre, extents, depth);
        break;
      }
      case BroadPhase::kOdeHash:
        space_ = dHashSpaceCreate(nullptr);
        break;
      case BroadPhase::kOdeSimple:
        space_ = dSimpleSpaceCreate(nullptr);
        break;
    }
    if (space_ != nullptr) dSpaceSetCleanup(space_, 0);  // the destructor destroys the geoms

    geoms_.reserve(elements_.size());
    for (size_t i = 0; i < elements_.size(); ++i) {
      dGeomID box = CreateMemberBox(elements_[i]);
      geoms_.push_back(box);
      dGeomSetData(box, &tags_[i]);
      if (space_ == nullptr) continue;
      // Posed and with its AABB computed before it joins the space: ODE's quadtree files a
      // new geom in a block by its current AABB. Added unposed, every geom lands in the root
      // block and the first clean moves each one out with a linear search of the root's
      // list, O(n^2): 0.7 s instead of a few ms for the 26820 member frame.
      dReal aabb[6];
      dGeomGetAABB(box, aabb);
      dSpaceAdd(space_, box);
    }

    if (kind_ == BroadPhase::kOwnQuadTree) {
      // The tree indexes ODE's own AABBs of the boxes (tight for the section orientation),
      // not the roll-independent ElementAabb, so that it reports exactly the pairs that
      // ODE's spaces report.
      std::vector<Aabb> boxes(geoms_.size());
      for (size_t i = 0; i < geoms_.size(); ++i) {
        dReal aabb[6];
        dGeomGetAABB(geoms_[i], aabb);
        boxes[i].min_m = Eigen::Vector3d(aabb[0], aabb[2], aabb[4]);
        boxes[i].max_m = Eigen::Vector3d(aabb[1], aabb[3], aabb[5]);
      }
      quadtree_ = std::make_unique<QuadTree>(std::move(boxes), options.quadtree);
      candidates_.reserve(geoms_.size());
    } else {
      // Compute every AABB (and, for ODE's quadtree, move every geom to its block) now, so
      // that the first CollideWith does not pay for the whole frame.
      dSpaceClean(space_);
    }
  } catch (...) {
    for (dGeomID g : geoms_) dGeomDestroy(g);
    if (space_ != nullptr) dSpaceDestroy(space_);
    throw;
  }
}

SteelCollisionSet::~SteelCollisionSet() {
  // Geoms first (each leaves its space), then the space, which was told not to clean up.
  for (dGeomID g : geoms_) dGeomDestroy(g);
  if (space_ != nullptr) dSpaceDestroy(space_);
}

void SteelCollisionSet::CollideWith(dSpaceID moving_space, void* data, dNearCallback* callback) {
  if (moving_space == nullptr || callback == nullptr) {
    throw std::invalid_argument(
        "SteelCollisionSet::CollideWith: moving_space and callback "
        "must not be null");
  }
  if (kind_ != BroadPhase::kOwnQuadTree) {
    OrderedCall call{data, callback, space_};
    dSpaceCollide2(reinterpret_cast<dGeomID>(space_), reinterpret_cast<dGeomID>(moving_space),
                   &call, &PutMovingFirst);
    return;
  }

  if (dSpaceGetClass(moving_space) == dQuadTreeSpaceClass) {
    throw std::invalid_argument(
        "SteelCollisionSet::CollideWith: the moving space is an ODE "
        "quadtree space, which cannot list its geoms; use a simple "
        "or hash space for moving geoms");
  }
  const int count = dSpaceGetNumGeoms(moving_space);
  for (int i = 0; i < count; ++i) {
    dGeomID moving = dSpaceGetGeom(moving_space, i);
    if (!dGeomIsEnabled(moving)) continue;
    if (dGeomIsSpace(moving)) {
      CollideWith(reinterpret_cast<dSpaceID>(moving), data, callback);
      continue;
    }
    // ODE's filter (collideAABBs): a pair is tested if either geom's category meets the
    // other's collide bits.
    const unsigned long category = dGeomGetCategoryBits(moving);
    const unsigned long collide = dGeomGetCollideBits(moving);
    if ((kSteelCategoryBits & collide) == 0 && (category & ~kSteelCategoryBits) == 0) continue;

    dReal aabb[6];
    dGeomGetAABB(moving, aabb);
    Aabb box;
    box.min_m = Eigen::Vector3d(aabb[0], aabb[2], aabb[4]);
    box.max_m = Eigen::Vector3d(aabb[1], aabb[3], aabb[5]);
    candidates_.clear();
    quadtree_->Query(box, &candidates_);
    for (int id : candidates_) callback(data, moving, geoms_[static_cast<size_t>(id)]);
  }
}

}  // namespace rig::physics
