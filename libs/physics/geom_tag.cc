#include "physics/geom_tag.h"

namespace rig::physics {

const char* GeomKindName(GeomKind kind) {
  switch (kind) {
    case GeomKind::kGround:
      return "ground";
    case GeomKind::kSteel:
      return "steel";
    case GeomKind::kRopePiece:
      return "rope_piece";
    case GeomKind::kHookBlock:
      return "hook_block";
    case GeomKind::kSpreader:
      return "spreader";
    case GeomKind::kLoad:
      return "load";
    case GeomKind::kBoom:
      return "boom";
    case GeomKind::kSaddle:
      return "saddle";
    case GeomKind::kFoundation:
      return "foundation";
    case GeomKind::kCraneBody:
      return "crane_body";
    case GeomKind::kSling:
      return "sling";
  }
  // A value outside the enum (a corrupted tag): say so rather than crash in a log line.
  return "unknown";
}

}  // namespace rig::physics
