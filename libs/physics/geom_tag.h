// Identity of a collision geom, stored with dGeomSetData so that a near callback can tell what
// touched what without lookups.
#pragma once

#include <ode/ode.h>

#include <cstdint>

namespace rig::physics {

enum class GeomKind : int8_t {
  kGround = 0,
  kSteel = 1,       // one structural element of the steel frame
  kRopePiece = 2,
  kHookBlock = 3,
  kSpreader = 4,
  kLoad = 5,
  kBoom = 6,        // a segment of a crane's lattice boom (kinematic)
  kSaddle = 7,
  kFoundation = 8,
  kCraneBody = 9,   // crawler and superstructure (kinematic)
  kSling = 10,      // one sling between a crane's spreader (or hook) and its lug on the load
};

const char* GeomKindName(GeomKind kind);

struct GeomTag {
  GeomKind kind = GeomKind::kGround;
  int8_t crane_index = -1;  // owning crane, -1 for none
  int32_t index = 0;        // element id, rope piece index, boom segment index, ...
  // A rope link's or sling's capsule hangs on the body at its lower end; this is the body at its
  // upper end (a bead, the boom tip, the spreader or hook), which takes its share of a contact.
  dBodyID upper_body = nullptr;
};

}  // namespace rig::physics
