#include "physics/contact.h"

#include <algorithm>
#include <cstdio>

namespace rig::physics {
namespace {

constexpr int kMaxContactsPerPair = 16;

GeomTag TagOf(dGeomID geom) {
  const void* data = dGeomGetData(geom);
  return data ? *static_cast<const GeomTag*>(data) : GeomTag{};
}

struct BodyShare {
  dBodyID body = nullptr;  // null: the world (static, kinematic, or a kinematic link end)
  double share = 1.0;
  bool at_end = false;     // a line's end: the force acts where the line is attached
  dVector3 end{};          // that end, world
};

constexpr double kMinContactShare = 1e-3;

dBodyID DynamicOrNull(dBodyID b) { return b && !dBodyIsKinematic(b) ? b : nullptr; }

// Who takes a contact at `pos` on geom g. A line capsule (a rope link or sling, on its lower
// body, z from the lower end to the upper) splits it between its two end bodies by where along
// it the contact lies: the force is then the gradient of the contact's spring energy in both
// ends, so the rope is pushed where it is touched and the contact puts no energy in. A share
// on a kinematic end (the boom tip) is dropped: that end does not move. Returns the count.
int Shares(dGeomID g, const GeomTag& tag, dBodyID body, bool dynamic, const dReal* pos, BodyShare out[2]) {
  if (!tag.upper_body || dGeomGetClass(g) != dCapsuleClass) {
    out[0] = {dynamic ? body : nullptr, 1.0};
    return 1;
  }
  dReal radius = 0, length = 0;
  dGeomCapsuleGetParams(g, &radius, &length);
  const dReal* c = dGeomGetPosition(g);
  const dReal* r = dGeomGetRotation(g);  // row-major 3x4: column 2 is the capsule's z
  const double along = (pos[0] - c[0]) * r[2] + (pos[1] - c[1]) * r[6] + (pos[2] - c[2]) * r[10];
  const double s = length > 0 ? std::clamp(0.5 + along / length, 0.0, 1.0) : 0.5;
  out[0] = {dynamic ? body : nullptr, 1.0 - s, true, {}};
  out[1] = {DynamicOrNull(tag.upper_body), s, true, {}};
  for (int i = 0; i < 3; ++i) {
    const double half_axis = 0.5 * length * r[4 * i + 2];
    out[0].end[i] = c[i] - half_axis;
    out[1].end[i] = c[i] + half_axis;
  }
  return 2;
}

bool IsRigging(GeomKind k) {
  return k == GeomKind::kRopePiece || k == GeomKind::kHookBlock || k == GeomKind::kSpreader ||
         k == GeomKind::kSling;
}

bool IsSupport(GeomKind k) {
  return k == GeomKind::kSaddle || k == GeomKind::kFoundation;
}

// Pairs that never produce contacts: parts of one crane's own rig touching each other (the rope
// folds onto its hook when slack), and kinematic parts against the ground or each other's crane
// body (they cannot react).
bool Ignored(const GeomTag& a, const GeomTag& b) {
  if (IsRigging(a.kind) && IsRigging(b.kind) && a.crane_index == b.crane_index) return true;
  // A crane's own boom against its own boom segments or its own hoist rope and hook (the line
  // leaves the boom tip sheave; contact there is the rope running over the sheave).
  if (a.crane_index == b.crane_index && a.crane_index >= 0 &&
      ((a.kind == GeomKind::kBoom && (b.kind == GeomKind::kBoom || IsRigging(b.kind))) ||
       (b.kind == GeomKind::kBoom && IsRigging(a.kind)))) {
    return true;
  }
  return false;
}

// Whether a touching pair is a clash a lift planner must hear about.
bool IsClash(const GeomTag& a, const GeomTag& b) {
  const GeomKind x = a.kind, y = b.kind;
  if (IsSupport(x) || IsSupport(y)) {
    // Load resting on saddles or set on the foundation is the plan; anything else there clashes.
    return !(x == GeomKind::kLoad || y == GeomKind::kLoad);
  }
  if ((x == GeomKind::kLoad && IsRigging(y)) || (y == GeomKind::kLoad && IsRigging(x))) {
    return false;  // a sling or hook touching the load it carries
  }
  return true;
}

// One key per pair of things a person would name: a rope (or a sling) is one thing against a
// column, whichever of its pieces touches it, so a rope dragged along a member is one event.
uint64_t PartKey(const GeomTag& t) {
  const bool whole = t.kind == GeomKind::kRopePiece || t.kind == GeomKind::kSling;
  return (static_cast<uint64_t>(t.kind) << 48) ^ (static_cast<uint64_t>(static_cast<uint8_t>(t.crane_index)) << 40) ^
         static_cast<uint64_t>(static_cast<uint32_t>(whole ? 0 : t.index));
}

uint64_t PairKey(const GeomTag& a, const GeomTag& b) {
  uint64_t x = PartKey(a), y = PartKey(b);
  if (x > y) std::swap(x, y);
  return (x * 0x9E3779B97F4A7C15ull) ^ (y + 0x632BE59BD9B4E019ull + (x << 6) + (x >> 2));
}

}  // namespace

std::string DescribeGeom(const GeomTag& tag, const std::vector<std::string>& crane_names) {
  std::string name;
  if (tag.crane_index >= 0 && tag.crane_index < static_cast<int>(crane_names.size())) {
    name = crane_names[tag.crane_index] + "/";
  }
  name += GeomKindName(tag.kind);
  if (tag.kind == GeomKind::kSteel || tag.kind == GeomKind::kRopePiece ||
      tag.kind == GeomKind::kBoom || tag.kind == GeomKind::kSaddle || tag.kind == GeomKind::kSling) {
    name += "/" + std::to_string(tag.index);
  }
  return name;
}

ContactTracker::ContactTracker() {
  recent_.reserve(1024);
  events_.reserve(4096);
  scratch_.resize(kMaxContactsPerPair);
}

void ContactTracker::Begin(dWorldID world, dJointGroupID group, const ContactSettings& settings,
                           double time_s, int64_t step) {
  world_ = world;
  group_ = group;
  settings_ = settings;
  time_s_ = time_s;
  step_ = step;
  contact_points_ = 0;
}

void ContactTracker::End() {
  recent_.erase(std::remove_if(recent_.begin(), recent_.end(),
                               [&](const Touch& t) { return t.last_step < step_ - kEventHoldSteps; }),
                recent_.end());
}

bool ContactTracker::TouchedRecently(uint64_t key) {
  for (Touch& t : recent_) {
    if (t.key == key) {
      t.last_step = step_;
      return true;
    }
  }
  recent_.push_back({key, step_});
  return false;
}

void ContactTracker::TruncateEvents(size_t n, int64_t clash_count) {
  if (n < events_.size()) events_.resize(n);
  clash_count_ = clash_count;
}

void ContactTracker::NearCallback(void* self, dGeomID o1, dGeomID o2) {
  static_cast<ContactTracker*>(self)->Handle(o1, o2);
}

void ContactTracker::Handle(dGeomID g1, dGeomID g2) {
  if (dGeomIsSpace(g1) || dGeomIsSpace(g2)) {  // space against space: descend into it
    dSpaceCollide2(g1, g2, this, &ContactTracker::NearCallback);
    return;
  }
  dBodyID b1 = dGeomGetBody(g1), b2 = dGeomGetBody(g2);
  if (b1 && b1 == b2) return;
  if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
  const GeomTag t1 = TagOf(g1), t2 = TagOf(g2);
  if (Ignored(t1, t2)) return;
  const bool dynamic1 = b1 && !dBodyIsKinematic(b1);
  const bool dynamic2 = b2 && !dBodyIsKinematic(b2);

  const int max_contacts = std::clamp(settings_.max_contacts_per_pair, 1, kMaxContactsPerPair);
  const int n = dCollide(g1, g2, max_contacts, &scratch_[0].geom, sizeof(dContact));
  if (n <= 0) return;

  const uint64_t key = PairKey(t1, t2);
  contact_points_ += n;
  if (!TouchedRecently(key)) {
    CollisionEvent event;
    event.time_s = time_s_;
    event.a = t1;
    event.b = t2;
    int deepest = 0;
    for (int i = 1; i < n; ++i) {
      if (scratch_[i].geom.depth > scratch_[deepest].geom.depth) deepest = i;
    }
    const dContactGeom& c = scratch_[deepest].geom;
    event.position_m = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    event.depth_m = c.depth;
    event.clash = IsClash(t1, t2);
    if (event.clash) ++clash_count_;
    events_.push_back(event);
  }

  if (!dynamic1 && !dynamic2) return;  // kinematic or static on both sides: report only
  auto line = [](const GeomTag& t) { return t.kind == GeomKind::kRopePiece || t.kind == GeomKind::kSling; };
  const bool soft = line(t1) || line(t2);
  for (int i = 0; i < n; ++i) {
    dContact& contact = scratch_[i];
    contact.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    contact.surface.mu = settings_.mu;
    contact.surface.soft_erp = soft ? settings_.line_erp : settings_.erp;
    const double cfm = soft ? settings_.line_cfm : settings_.cfm;
    // Each side: the body it acts on, or for a line the two ends of the link in shares that
    // sum to 1 (a spring k split k (1 - s), k s keeps the contact's erp; cfm grows as 1/share).
    BodyShare side1[2], side2[2];
    const int n1 = Shares(g1, t1, b1, dynamic1, contact.geom.pos, side1);
    const int n2 = Shares(g2, t2, b2, dynamic2, contact.geom.pos, side2);
    for (int j = 0; j < n1; ++j) {
      for (int k = 0; k < n2; ++k) {
        const double share = side1[j].share * side2[k].share;
        if (share < kMinContactShare || (!side1[j].body && !side2[k].body)) continue;
        contact.surface.soft_cfm = cfm / share;
        // Against the world, a line's share acts at the end it belongs to: the line pulls the
        // body there (a sling at its lug or spreader end, a rope at its bead), not at the point
        // touched. Against another moving body the touched point stays (its torque is real).
        dContact shared = contact;
        const BodyShare* line_end = !side2[k].body && side1[j].at_end ? &side1[j]
                                    : !side1[j].body && side2[k].at_end ? &side2[k]
                                                                        : nullptr;
        if (line_end) {
          for (int a = 0; a < 3; ++a) shared.geom.pos[a] = line_end->end[a];
        }
        dJointID joint = dJointCreateContact(world_, group_, &shared);
        dJointAttach(joint, side1[j].body, side2[k].body);
      }
    }
  }
}

}  // namespace rig::physics
