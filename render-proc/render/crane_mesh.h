// Per-frame geometry of everything that moves: both cranes (tracks, superstructure slewed
// toward the boom, lattice boom, pendants), hoist ropes, hook blocks, spreader bars, slings
// and the load, plus the red highlights of objects in active collision alarms.
// Built on the CPU in world coordinates each frame (a few thousand vertices) into buffers
// whose capacity is kept between frames.
#pragma once

#include <string>
#include <vector>

#include "render/interpolation.h"
#include "render/mesh.h"
#include "render/scene_cache.h"
#include "render/site.h"

namespace rig::render {

struct CraneHighlight {
  bool body = false;  // tracks and superstructure
  bool boom = false;
  bool rope = false;  // hoist rope and slings
  bool hook = false;
  bool spreader = false;
};

// What the active collision alarms (code 4) name, parsed from object_a / object_b:
// "steel/<id>", "<crane name>/<part>" (hook, rope, spreader, boom, sling; anything else is the
// crane body), "load" (or the load's name), "saddle/<i>", "foundation".
struct Highlights {
  std::vector<int> steel_ids;          // sorted, unique
  std::vector<CraneHighlight> cranes;  // indexed by crane_index
  bool load = false;
  bool foundation = false;
  std::vector<int> saddles;
  bool any() const;
};

void CollectHighlights(const RenderState& state, const SiteInfo& site, Highlights* out);

struct DynamicGeometry {
  MeshBuffer triangles;
  MeshBuffer highlight;  // drawn after `triangles` with a polygon offset toward the camera
  LineBuffer lines;
  void Clear() {
    triangles.Clear();
    highlight.Clear();
    lines.Clear();
  }
};

// Boom foot for drawing: on the slew axis at ring height d1, a2 toward the boom tip.
Eigen::Vector3f BoomFoot(const CraneView& crane, const CraneDrawParams& params);

// Horizontal unit direction from the slew axis toward the boom tip; when the tip is right above
// the axis, Eq. 2's -(cos(theta1 + theta2), sin(theta1 + theta2)).
Eigen::Vector3f BoomDirectionHorizontal(const CraneView& crane);

// Eye of the cab camera: the operator's seat in the cab drawn by BuildDynamicGeometry.
Eigen::Vector3f CabEye(const CraneView& crane, const CraneDrawParams& params);

// Fills *out (cleared first). `members` sorted by id (for steel highlights).
void BuildDynamicGeometry(const SiteInfo& site, const std::vector<SteelMember>& members, const RenderState& state,
                          const Highlights& highlights, DynamicGeometry* out);

}  // namespace rig::render
