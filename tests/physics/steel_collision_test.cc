#include "physics/steel_collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rig::physics {
namespace {

using Pair = std::pair<int, int>;  // (moving geom index, steel element id)

constexpr BroadPhase kAllBroadPhases[] = {BroadPhase::kOwnQuadTree, BroadPhase::kOdeQuadTree,
                                          BroadPhase::kOdeHash, BroadPhase::kOdeSimple};

// A complete 3 x 2 bay, 2 storey frame at the world origin: 58 members.
std::vector<SteelElement> SmallFrame(int element_count = 0) {
  SteelFrameParams params;
  params.origin_m = Eigen::Vector3d::Zero();
  params.bays_x = 3;
  params.bays_y = 2;
  params.storeys = 2;
  params.element_count = element_count;
  return GenerateSteelFrame(params);
}

void SetRotationAboutY(dGeomID geom, double angle_rad) {
  dMatrix3 rotation;
  dRFromAxisAndAngle(rotation, 0.0, 1.0, 0.0, angle_rad);
  dGeomSetRotation(geom, rotation);
}

// Moving geoms among and away from the members of SmallFrame. Members: columns at
// x in {0, 8, 16, 24}, y in {0, 8, 16}, z 0-4 and 4-8; beams with axes at z 3.75 and 7.75.
class MovingGeoms {
 public:
  MovingGeoms() : space_(dSimpleSpaceCreate(nullptr)), nested_(dSimpleSpaceCreate(space_)) {
    Add(dCreateSphere(space_, 0.5), 0.3, 0.0, 2.0, true);        // against column (0, 0)
    Add(dCreateSphere(space_, 0.3), 4.0, 4.0, 2.0, true);        // inside a bay: nothing
    Add(dCreateSphere(space_, 0.3), 4.0, 0.0, 3.75, true);       // on an x beam
    Add(dCreateSphere(space_, 0.3), 0.45, 0.45, 2.0, true);      // AABB overlap, no contact
    Add(dCreateCapsule(space_, 0.2, 6.0), 8.1, 8.0, 5.0, true);  // along a column line
    dGeomID across = dCreateCapsule(space_, 0.2, 4.0);           // along x, across a y beam
    SetRotationAboutY(across, M_PI / 2);
    Add(across, 8.0, 4.0, 7.75, true);
    dGeomID turned = dCreateBox(space_, 1.0, 1.0, 1.0);  // at the corner column
    dMatrix3 rotation;
    dRFromAxisAndAngle(rotation, 0.0, 0.0, 1.0, M_PI / 6);
    dGeomSetRotation(turned, rotation);
    Add(turned, 24.5, 16.3, 1.0, true);
    Add(dCreateBox(space_, 2.0, 2.0, 2.0), 100.0, 100.0, 100.0, true);  // far away
    dGeomID disabled = dCreateSphere(space_, 0.5);  // on column (16, 0), disabled
    dGeomDisable(disabled);
    Add(disabled, 16.0, 0.0, 2.0, false);
    dGeomID ghost = dCreateSphere(space_, 0.5);  // on column (16, 8), no bits
    dGeomSetCategoryBits(ghost, 0);
    dGeomSetCollideBits(ghost, 0);
    Add(ghost, 16.0, 8.0, 2.0, false);
    dGeomID lying = dCreateCylinder(space_, 0.4, 3.0);  // along x over the edge
    SetRotationAboutY(lying, M_PI / 2);
    Add(lying, 24.3, 4.0, 3.9, true);
    Add(dCreateSphere(nested_, 0.4), 8.0, 0.2, 7.75, true);  // in a nested space
  }
  ~MovingGeoms() { dSpaceDestroy(space_); }  // cleanup mode 1: destroys geoms and nested_
  MovingGeoms(const MovingGeoms&) = delete;
  MovingGeoms& operator=(const MovingGeoms&) = delete;

  dSpaceID space() const { return space_; }
  const std::vector<dGeomID>& geoms() const { return geoms_; }
  bool testable(int i) const { return testable_[static_cast<size_t>(i)]; }
  int IndexOf(dGeomID geom) const {
    auto it = index_.find(geom);
    return it == index_.end() ? -1 : it->second;
  }

 private:
  void Add(dGeomID geom, double x, double y, double z, bool testable) {
    dGeomSetPosition(geom, x, y, z);
    index_[geom] = static_cast<int>(geoms_.size());
    geoms_.push_back(geom);
    testable_.push_back(testable);
  }

  dSpaceID space_;
  dSpaceID nested_;
  std::vector<dGeomID> geoms_;
  std::vector<bool> testable_;  // enabled, with category/collide bits that meet steel's
  std::map<dGeomID, int> index_;
};

struct Collector {
  const SteelCollisionSet* set = nullptr;
  const MovingGeoms* moving = nullptr;
  std::vector<Pair> candidates;
  int wrong_order = 0;
};

bool Touch(dGeomID a, dGeomID b) {
  dContactGeom contacts[4];
  return dCollide(a, b, 4, contacts, sizeof(dContactGeom)) > 0;
}

void CollectCandidate(void* data, dGeomID moving, dGeomID steel) {
  auto* collector = static_cast<Collector*>(data);
  const auto* tag = static_cast<const GeomTag*>(dGeomGetData(steel));
  const int index = collector->moving->IndexOf(moving);
  if (index < 0 || tag == nullptr || tag->kind != GeomKind::kSteel ||
      collector->set->geom(tag->index) != steel) {
    ++collector->wrong_order;
    return;
  }
  collector->candidates.emplace_back(index, tag->index);
}

std::vector<Pair> Candidates(SteelCollisionSet* set, const MovingGeoms& moving, int* wrong_order) {
  Collector collector;
  collector.set = set;
  collector.moving = &moving;
  set->CollideWith(moving.space(), &collector, &CollectCandidate);
  *wrong_order = collector.wrong_order;
  return collector.candidates;
}

class SteelCollisionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dInitODE2(0); }
  static void TearDownTestSuite() { dCloseODE(); }
};

// What a perfect broad phase plus dCollide would find: every testable moving geom against
// every member.
std::set<Pair> BruteForceContacts(const SteelCollisionSet& set, const MovingGeoms& moving) {
  std::set<Pair> contacts;
  for (size_t k = 0; k < moving.geoms().size(); ++k) {
    if (!moving.testable(static_cast<int>(k))) continue;
    for (int e = 0; e < set.size(); ++e) {
      if (Touch(moving.geoms()[k], set.geom(e))) contacts.emplace(static_cast<int>(k), e);
    }
  }
  return contacts;
}

TEST_F(SteelCollisionTest, EveryBroadPhaseFindsTheBruteForceContacts) {
  const std::vector<SteelElement> frame = SmallFrame();
  ASSERT_EQ(frame.size(), 58u);
  std::set<Pair> reference_candidates;
  for (BroadPhase kind : kAllBroadPhases) {
    SCOPED_TRACE(BroadPhaseName(kind));
    MovingGeoms moving;
    SteelCollisionSet set(frame, kind);
    const std::set<Pair> expected = BruteForceContacts(set, moving);
    // The scene must have contacts, misses and AABB-only candidates to mean anything.
    ASSERT_GE(expected.size(), 6u);

    int wrong_order = 0;
    const std::vector<Pair> candidates = Candidates(&set, moving, &wrong_order);
    EXPECT_EQ(wrong_order, 0);
    const std::set<Pair> unique(candidates.begin(), candidates.end());
    EXPECT_EQ(unique.size(), candidates.size()) << "a pair was reported twice";

    std::set<Pair> found;
    for (const Pair& pair : unique) {
      EXPECT_TRUE(moving.testable(pair.first)) << "geom " << pair.first << " must be skipped";
      if (Touch(moving.geoms()[static_cast<size_t>(pair.first)], set.geom(pair.second))) {
        found.insert(pair);
      }
    }
    EXPECT_EQ(found, expected);
    EXPECT_GT(unique.size(), found.size()) << "expected some candidates without contact";
    // Same AABBs, same filter: all four report exactly the same candidates.
    if (reference_candidates.empty()) reference_candidates = unique;
    EXPECT_EQ(unique, reference_candidates);
  }
}

TEST_F(SteelCollisionTest, MovingGeomComesFirstWhenTheSteelSpaceIsSmaller) {
  // Five members and 12 moving geoms: dSpaceCollide2 now iterates the steel space and asks
  // the moving space for partners, the other argument order.
  const std::vector<SteelElement> frame = SmallFrame(5);
  for (BroadPhase kind : kAllBroadPhases) {
    SCOPED_TRACE(BroadPhaseName(kind));
    MovingGeoms moving;
    SteelCollisionSet set(frame, kind);
    int wrong_order = 0;
    const std::vector<Pair> candidates = Candidates(&set, moving, &wrong_order);
    EXPECT_EQ(wrong_order, 0);
    std::set<Pair> found;
    for (const Pair& pair : candidates) {
      if (Touch(moving.geoms()[static_cast<size_t>(pair.first)], set.geom(pair.second))) {
        found.insert(pair);
      }
    }
    EXPECT_EQ(found, BruteForceContacts(set, moving));
    EXPECT_FALSE(found.empty());
  }
}

TEST_F(SteelCollisionTest, BoxesFollowTheMemberAxisAndSection) {
  const std::vector<SteelElement> frame = SmallFrame();
  SteelCollisionSet set(frame, BroadPhase::kOdeHash);
  ASSERT_EQ(set.size(), 58);
  for (int i = 0; i < set.size(); ++i) {
    const SteelElement& e = set.element(i);
    dVector3 lengths;
    dGeomBoxGetLengths(set.geom(i), lengths);
    EXPECT_NEAR(lengths[0], (e.end_m - e.start_m).norm(), 1e-12);
    EXPECT_NEAR(lengths[1], e.width_m, 1e-12);
    EXPECT_NEAR(lengths[2], e.depth_m, 1e-12);

    dReal aabb[6];
    dGeomGetAABB(set.geom(i), aabb);
    const Aabb bound = ElementAabb(e);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_GE(aabb[2 * axis], bound.min_m[axis] - 1e-9) << "element " << i;
      EXPECT_LE(aabb[2 * axis + 1], bound.max_m[axis] + 1e-9) << "element " << i;
    }
    if (e.kind == SteelKind::kBeam) {
      EXPECT_NEAR(aabb[5] - aabb[4], e.depth_m, 1e-9) << "beams stand upright";
    } else {
      EXPECT_NEAR(aabb[1] - aabb[0], e.depth_m, 1e-9) << "column depth along world x";
      EXPECT_NEAR(aabb[5] - aabb[4], 4.0, 1e-9);
    }

    const auto* tag = static_cast<const GeomTag*>(dGeomGetData(set.geom(i)));
    ASSERT_EQ(tag, &set.tag(i));
    EXPECT_EQ(tag->kind, GeomKind::kSteel);
    EXPECT_EQ(tag->index, i);
    EXPECT_EQ(tag->crane_index, -1);
    EXPECT_EQ(dGeomGetBody(set.geom(i)), nullptr);
  }
}

void CountPair(void* data, dGeomID, dGeomID) { ++*static_cast<int*>(data); }

TEST_F(SteelCollisionTest, SteelNeverTestsAgainstSteel) {
  const std::vector<SteelElement> frame = SmallFrame();
  for (BroadPhase kind : {BroadPhase::kOdeQuadTree, BroadPhase::kOdeHash, BroadPhase::kOdeSimple}) {
    SCOPED_TRACE(BroadPhaseName(kind));
    SteelCollisionSet set(frame, kind);
    ASSERT_NE(set.space(), nullptr);
    EXPECT_EQ(dSpaceGetNumGeoms(set.space()), 58);
    int pairs = 0;
    dSpaceCollide(set.space(), &pairs, &CountPair);  // columns and beams touch at every node
    EXPECT_EQ(pairs, 0);
    EXPECT_EQ(dGeomGetCategoryBits(set.geom(0)), kSteelCategoryBits);
    EXPECT_EQ(dGeomGetCollideBits(set.geom(0)), ~kSteelCategoryBits);
  }
  SteelCollisionSet own(frame, BroadPhase::kOwnQuadTree);
  EXPECT_EQ(own.space(), nullptr);
  ASSERT_NE(own.quadtree(), nullptr);
  EXPECT_EQ(own.quadtree()->size(), 58);
}

TEST_F(SteelCollisionTest, OwnQuadTreeRejectsAnOdeQuadTreeMovingSpace) {
  SteelCollisionSet set(SmallFrame(), BroadPhase::kOwnQuadTree);
  const dVector3 centre = {0, 0, 0, 0};
  const dVector3 extents = {50, 50, 50, 0};
  dSpaceID quadtree = dQuadTreeSpaceCreate(nullptr, centre, extents, 3);
  int pairs = 0;
  try {
    set.CollideWith(quadtree, &pairs, &CountPair);
    ADD_FAILURE() << "nothing thrown";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("quadtree space"), std::string::npos);
  }
  dSpaceDestroy(quadtree);
}

TEST_F(SteelCollisionTest, EmptyFrameReportsNothing) {
  for (BroadPhase kind : kAllBroadPhases) {
    MovingGeoms moving;
    SteelCollisionSet set({}, kind);
    int wrong_order = 0;
    EXPECT_TRUE(Candidates(&set, moving, &wrong_order).empty()) << BroadPhaseName(kind);
  }
}

TEST_F(SteelCollisionTest, RejectsBadElementsAndOptions) {
  std::vector<SteelElement> frame = SmallFrame();
  frame[3].id = 7;
  EXPECT_THROW(SteelCollisionSet(frame, BroadPhase::kOdeHash), std::invalid_argument);
  frame = SmallFrame();
  frame[2].end_m = frame[2].start_m;
  try {
    SteelCollisionSet set(frame, BroadPhase::kOwnQuadTree);
    ADD_FAILURE() << "nothing thrown";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "SteelCollisionSet: element 2: start_m and end_m must be finite and distinct");
  }
  SteelCollisionOptions options;
  options.ode_quadtree_depth = 11;
  EXPECT_THROW(SteelCollisionSet(SmallFrame(), BroadPhase::kOdeQuadTree, options),
               std::invalid_argument);
  options = {};
  options.quadtree.leaf_capacity = 0;
  EXPECT_THROW(SteelCollisionSet(SmallFrame(), BroadPhase::kOwnQuadTree, options),
               std::invalid_argument);
}

TEST(BroadPhaseNameTest, RoundTripsAndRejectsUnknownNames) {
  for (BroadPhase kind : kAllBroadPhases) {
    EXPECT_EQ(ParseBroadPhase(BroadPhaseName(kind)), kind);
  }
  EXPECT_STREQ(BroadPhaseName(BroadPhase::kOwnQuadTree), "quadtree");
  EXPECT_STREQ(BroadPhaseName(BroadPhase::kOdeQuadTree), "ode-quadtree");
  try {
    ParseBroadPhase("octree");
    ADD_FAILURE() << "nothing thrown";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "broad phase \"octree\": must be one of quadtree, ode-quadtree, hash, simple");
  }
}

}  // namespace
}  // namespace rig::physics
