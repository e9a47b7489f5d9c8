#include "render/crane_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/palette.h"

namespace rig::render {
namespace {

using Eigen::Vector3f;

constexpr int kVesselSlices = 24;
constexpr float kChord_m = 0.22f;  // lattice boom chord section
constexpr float kPanel_m = 3.0f;   // lacing panel length
constexpr float kHighlightInflate_m = 0.03f;
constexpr float kTrackHeight_m = 1.2f;

Vector3f F(const Eigen::Vector3d& v) { return v.cast<float>(); }

Rgb Darken(const Rgb& c, float f) { return Rgb{c.r * f, c.g * f, c.b * f}; }

// Right-handed frame with x along `forward` (horizontal) and z up.
Eigen::Matrix3f YawFrame(const Vector3f& forward) {
  Eigen::Matrix3f axes;
  axes.col(0) = forward;
  axes.col(1) = Vector3f::UnitZ().cross(forward);
  axes.col(2) = Vector3f::UnitZ();
  return axes;
}

bool ParseIndex(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9) {
    return false;
  }
  for (char c : text) {
    if (c < '0' || c > '9') {
      return false;
    }
  }
  *value = std::atoi(text.c_str());
  return true;
}

void MarkObject(const std::string& name, const RenderState& state, const SiteInfo& site, Highlights* out) {
  if (name.empty()) {
    return;
  }
  const size_t slash = name.find('/');
  const std::string head = name.substr(0, slash);
  const std::string tail = slash == std::string::npos ? "" : name.substr(slash + 1);
  int index = 0;
  if (head == "steel") {
    if (ParseIndex(tail, &index)) {
      out->steel_ids.push_back(index);
    }
    return;
  }
  if (head == "load" || head == "vessel") {
    out->load = true;
    return;
  }
  if (head == "foundation") {
    out->foundation = true;
    return;
  }
  if (head == "saddle") {
    if (ParseIndex(tail, &index)) {
      out->saddles.push_back(index);
    }
    return;
  }
  int crane_index = -1;
  for (const CraneView& c : state.cranes) {
    if (c.name == head) {
      crane_index = c.crane_index;
    }
  }
  for (size_t i = 0; crane_index < 0 && i < site.cranes.size(); ++i) {
    if (site.cranes[i].name == head) {
      crane_index = static_cast<int>(i);
    }
  }
  if (crane_index < 0 || crane_index >= 64) {
    return;
  }
  if (out->cranes.size() <= static_cast<size_t>(crane_index)) {
    out->cranes.resize(static_cast<size_t>(crane_index) + 1);
  }
  CraneHighlight& h = out->cranes[static_cast<size_t>(crane_index)];
  if (tail.find("hook") != std::string::npos) {
    h.hook = true;
  } else if (tail.find("rope") != std::string::npos || tail.find("sling") != std::string::npos) {
    h.rope = true;
  } else if (tail.find("spreader") != std::string::npos) {
    h.spreader = true;
  } else if (tail.find("boom") != std::string::npos) {
    h.boom = true;
  } else {
    h.body = true;
  }
}

CraneHighlight HighlightFor(const Highlights& h, int crane_index) {
  if (crane_index < 0 || static_cast<size_t>(crane_index) >= h.cranes.size()) {
    return {};
  }
  return h.cranes[static_cast<size_t>(crane_index)];
}

// Section half-size of the lattice boom at fraction x of its length: narrow at the foot pin,
// widest over the middle, tapering to the tip head.
float BoomHalfSection(float x, float boom_length_m) {
  const float full = std::clamp(0.018f * boom_length_m, 0.7f, 1.2f);
  if (x < 0.12f) {
    return full * (0.6f + 0.4f * x / 0.12f);
  }
  if (x > 0.8f) {
    return full * (1.0f - 0.55f * (x - 0.8f) / 0.2f);
  }
  return full;
}

void AppendBoom(const Vector3f& foot, const Vector3f& tip, const Vector3f& boom_dir_h, float boom_length_m,
                const Rgb& colour, DynamicGeometry* out) {
  const Vector3f axis = tip - foot;
  const float length = axis.norm();
  if (length < 1.0f) {
    return;
  }
  const Vector3f u = axis / length;
  Vector3f lateral = u.cross(Vector3f::UnitZ());
  if (lateral.norm() < 1e-3f) {
    lateral = boom_dir_h.cross(Vector3f::UnitZ());
  }
  lateral.normalize();
  const Vector3f normal = lateral.cross(u);  // in the luffing plane, perpendicular to the boom
  const float corner_sign[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  auto corner = [&](float x, int c) {
    const float half = BoomHalfSection(x, boom_length_m);
    return Vector3f(foot + u * (x * length) + lateral * (corner_sign[c][0] * half) +
                    normal * (corner_sign[c][1] * half));
  };
  // Chords: one box per chord per tapered segment.
  const float stations[] = {0.0f, 0.12f, 0.8f, 1.0f};
  for (int s = 0; s + 1 < 4; ++s) {
    for (int c = 0; c < 4; ++c) {
      AppendMemberBox(corner(stations[s], c), corner(stations[s + 1], c), kChord_m, kChord_m, colour, &out->triangles);
    }
  }
  // Lacing: a batten square at every panel point and a zigzag diagonal on each face.
  const int panels = std::max(2, static_cast<int>(std::round(length / kPanel_m)));
  const Rgb lacing = Darken(colour, 0.75f);
  for (int k = 0; k <= panels; ++k) {
    const float x0 = static_cast<float>(k) / panels;
    for (int c = 0; c < 4; ++c) {
      AppendLine(corner(x0, c), corner(x0, (c + 1) % 4), lacing, &out->lines);
    }
    if (k == panels) {
      break;
    }
    const float x1 = static_cast<float>(k + 1) / panels;
    for (int c = 0; c < 4; ++c) {
      const int a = (k % 2 == 0) ? c : (c + 1) % 4;
      const int b = (k % 2 == 0) ? (c + 1) % 4 : c;
      AppendLine(corner(x0, a), corner(x1, b), lacing, &out->lines);
    }
  }
  // Tip head with the sheaves.
  Eigen::Matrix3f head_axes;
  head_axes.col(0) = u;
  head_axes.col(1) = normal;
  head_axes.col(2) = u.cross(normal);
  AppendBox(tip, head_axes, Vector3f(0.6f, 0.5f, 0.45f), Darken(colour, 0.8f), &out->triangles);
}

const BodyView* FindBody(const RenderState& state, BodyKind kind, int crane_index) {
  for (const BodyView& b : state.bodies) {
    if (b.kind == kind && b.crane_index == crane_index) {
      return &b;
    }
  }
  return nullptr;
}

// Hoist rope: boom tip, the rope pieces ordered by distance from the tip (robust to any id
// order; the rope hangs from the tip so distance grows along it), then the hook's top.
void AppendRope(const RenderState& state, const CraneView& crane, const Vector3f& hook_top, const Rgb& colour,
                DynamicGeometry* out, std::vector<std::pair<float, Vector3f>>* scratch) {
  const Vector3f tip = F(crane.boom_tip_world_m);
  scratch->clear();
  for (const BodyView& b : state.bodies) {
    if (b.kind == BodyKind::kRopePiece && b.crane_index == crane.crane_index) {
      const Vector3f p = F(b.position_m);
      scratch->emplace_back((p - tip).squaredNorm(), p);
    }
  }
  std::sort(scratch->begin(), scratch->end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Vector3f previous = tip;
  for (const auto& piece : *scratch) {
    AppendLine(previous, piece.second, colour, &out->lines);
    previous = piece.second;
  }
  AppendLine(previous, hook_top, colour, &out->lines);
}

// Where the superstructure's parts sit for a crane; shared by the mesh and the cab camera.
struct Superstructure {
  Vector3f boom_dir;     // horizontal, toward the boom
  Eigen::Matrix3f axes;  // x = boom_dir, z up
  float deck_length_m;
  float deck_half_width_m;
  float deck_bottom_m;  // heights above the crane base
  float deck_top_m;
  Vector3f cab_centre_m;  // world
};
constexpr float kCabHalfLength_m = 1.2f;
constexpr float kCabHalfWidth_m = 0.6f;
constexpr float kCabHalfHeight_m = 1.0f;

Superstructure Layout(const CraneView& crane, const CraneDrawParams& p) {
  Superstructure s;
  s.boom_dir = BoomDirectionHorizontal(crane);
  s.axes = YawFrame(s.boom_dir);
  s.deck_length_m = std::clamp(0.13f * p.boom_length_m, 6.0f, 12.0f);
  s.deck_half_width_m = std::clamp(0.3f * p.track_gauge_m, 1.8f, 3.0f);
  s.deck_bottom_m = kTrackHeight_m + 0.3f;
  s.deck_top_m = std::max(s.deck_bottom_m + 0.8f, p.d1_m + 0.8f);
  // Cab beside the boom foot, on the right seen from the cab looking along the boom.
  s.cab_centre_m = F(crane.base_world_m) + s.boom_dir * (0.15f * s.deck_length_m) -
                   s.axes.col(1) * (s.deck_half_width_m + kCabHalfWidth_m) + Vector3f(0, 0, s.deck_top_m - 0.2f);
  return s;
}

void AppendCraneBody(const CraneView& crane, const CraneDrawParams& p, const Rgb& body, const Rgb& track,
                     DynamicGeometry* out) {
  const Vector3f base = F(crane.base_world_m);
  const float h = static_cast<float>(crane.heading_rad);
  const Vector3f along(std::cos(h), std::sin(h), 0.0f);
  const Eigen::Matrix3f track_axes = YawFrame(along);
  const Vector3f lateral = track_axes.col(1);
  const float shoe = std::max(0.8f, 0.16f * p.track_gauge_m);
  for (float side : {-1.0f, 1.0f}) {
    AppendBox(base + lateral * (0.5f * side * p.track_gauge_m) + Vector3f(0, 0, 0.5f * kTrackHeight_m), track_axes,
              Vector3f(0.5f * p.track_length_m, 0.5f * shoe, 0.5f * kTrackHeight_m), track, &out->triangles);
  }
  AppendBox(base + Vector3f(0, 0, 0.85f * kTrackHeight_m), track_axes,
            Vector3f(0.25f * p.track_length_m, 0.5f * (p.track_gauge_m - shoe), 0.35f), track, &out->triangles);

  // Superstructure, turned with the slew toward the boom.
  const Superstructure s = Layout(crane, p);
  const Vector3f b = s.boom_dir;
  const Eigen::Matrix3f& axes = s.axes;
  const Vector3f left = axes.col(1);
  const float deck_length = s.deck_length_m;
  const float deck_half_width = s.deck_half_width_m;
  const float deck_bottom = s.deck_bottom_m;
  const float deck_top = s.deck_top_m;
  const Vector3f deck_centre = base - b * (0.2f * deck_length) + Vector3f(0, 0, 0.5f * (deck_bottom + deck_top));
  AppendBox(deck_centre, axes, Vector3f(0.5f * deck_length, deck_half_width, 0.5f * (deck_top - deck_bottom)), body,
            &out->triangles);
  // Counterweight at the rear.
  AppendBox(base - b * (0.7f * deck_length) + Vector3f(0, 0, deck_top - 0.2f), axes,
            Vector3f(0.9f, deck_half_width, 1.3f), palette::kCounterweight, &out->triangles);
  // Cab and its front window.
  const Vector3f cab = s.cab_centre_m;
  AppendBox(cab, axes, Vector3f(kCabHalfLength_m, kCabHalfWidth_m, kCabHalfHeight_m), body, &out->triangles);
  AppendBox(cab + b * (kCabHalfLength_m - 0.15f), axes, Vector3f(0.2f, 0.55f, 0.8f), palette::kCabinGlass,
            &out->triangles);
  // Gantry (A-frame) and the boom pendants from its top to the tip.
  const Vector3f gantry_top = base - b * (0.35f * deck_length) + Vector3f(0, 0, deck_top + 5.0f);
  const Rgb frame = Darken(body, 0.7f);
  for (float side : {-1.0f, 1.0f}) {
    const Vector3f off = left * (0.7f * side * deck_half_width);
    AppendLine(base - b * (0.7f * deck_length) + off + Vector3f(0, 0, deck_top), gantry_top + off * 0.3f, frame,
               &out->lines);
    AppendLine(base + off + Vector3f(0, 0, deck_top), gantry_top + off * 0.3f, frame, &out->lines);
    AppendLine(gantry_top + off * 0.3f, F(crane.boom_tip_world_m) + off * 0.15f, palette::kRope, &out->lines);
  }
}

void AppendRigging(const RenderState& state, const SiteInfo& site, const CraneView& crane, const CraneDrawParams& p,
                   const CraneHighlight& hl, const BodyView* load, DynamicGeometry* out,
                   std::vector<std::pair<float, Vector3f>>* scratch) {
  const BodyView* hook = FindBody(state, BodyKind::kHookBlock, crane.crane_index);
  const Vector3f hook_centre = hook ? F(hook->position_m) : F(crane.hook_world_m);
  const Eigen::Matrix3f hook_axes =
      hook ? hook->orientation.cast<float>().toRotationMatrix() : Eigen::Matrix3f::Identity();
  const Vector3f hook_up = hook_axes.col(2);  // hook block frame: z along the rope
  const Vector3f hook_top = hook_centre + hook_up * (0.5f * p.hook_block_size_m.z());
  const Vector3f hook_bottom = hook_centre - hook_up * (0.5f * p.hook_block_size_m.z());
  AppendRope(state, crane, hook_top, hl.rope ? palette::kCollision : palette::kRope, out, scratch);
  AppendBox(hook_centre, hook_axes, 0.5f * p.hook_block_size_m, hl.hook ? palette::kCollision : palette::kHookBlock,
            hl.hook ? &out->highlight : &out->triangles);

  // Sling tops: the spreader's two ends, or the hook's bottom.
  Vector3f tops[2] = {hook_bottom, hook_bottom};
  int top_count = 1;
  Vector3f spreader_x = hook_axes.col(0);
  const BodyView* spreader = FindBody(state, BodyKind::kSpreader, crane.crane_index);
  if (spreader && p.spreader_length_m > 0.0f) {
    const Eigen::Matrix3f axes = spreader->orientation.cast<float>().toRotationMatrix();
    const Vector3f centre = F(spreader->position_m);
    spreader_x = axes.col(0);  // the bar lies along its body x
    AppendBox(centre, axes, Vector3f(0.5f * p.spreader_length_m, 0.25f, 0.25f),
              hl.spreader ? palette::kCollision : palette::kSpreader, hl.spreader ? &out->highlight : &out->triangles);
    const Vector3f centre_top = centre + axes.col(2) * 0.25f;
    AppendLine(hook_bottom, centre_top, palette::kSling, &out->lines);
    tops[0] = centre + spreader_x * (0.5f * p.spreader_length_m);
    tops[1] = centre - spreader_x * (0.5f * p.spreader_length_m);
    top_count = 2;
  }
  if (!load || crane.rigging_attached <= 0) {
    return;
  }
  // Slings to the load end nearest this crane's rigging (main: top lugs, tail: tailing lug).
  const Eigen::Matrix3f load_axes = load->orientation.cast<float>().toRotationMatrix();
  const Vector3f axis = load_axes.col(2);  // load frame: z along the vessel axis
  const Vector3f centre = F(load->position_m);
  const float half = 0.5f * site.load_length_m;
  const Vector3f ends[2] = {centre + axis * half, centre - axis * half};
  const Vector3f end = (ends[0] - hook_bottom).norm() < (ends[1] - hook_bottom).norm() ? ends[0] : ends[1];
  Vector3f side = spreader_x - spreader_x.dot(axis) * axis;
  side = side.norm() > 1e-3f ? side.normalized() : load_axes.col(0);
  const float r = 0.5f * site.load_diameter_m;
  const Rgb sling = hl.rope ? palette::kCollision : palette::kSling;
  if (top_count == 2) {
    AppendLine(tops[0], end - axis * r + side * r, sling, &out->lines);
    AppendLine(tops[1], end - axis * r - side * r, sling, &out->lines);
  } else {
    AppendLine(tops[0], end, sling, &out->lines);
  }
}

}  // namespace

bool Highlights::any() const {
  if (!steel_ids.empty() || load || foundation || !saddles.empty()) {
    return true;
  }
  for (const CraneHighlight& c : cranes) {
    if (c.body || c.boom || c.rope || c.hook || c.spreader) {
      return true;
    }
  }
  return false;
}

void CollectHighlights(const RenderState& state, const SiteInfo& site, Highlights* out) {
  out->steel_ids.clear();
  out->cranes.clear();
  out->saddles.clear();
  out->load = out->foundation = false;
  constexpr int kCollisionCode = 4;
  for (const AlarmView& alarm : state.alarms) {
    if (alarm.code != kCollisionCode) {
      continue;
    }
    MarkObject(alarm.object_a, state, site, out);
    MarkObject(alarm.object_b, state, site, out);
  }
  std::sort(out->steel_ids.begin(), out->steel_ids.end());
  out->steel_ids.erase(std::unique(out->steel_ids.begin(), out->steel_ids.end()), out->steel_ids.end());
}

Eigen::Vector3f BoomDirectionHorizontal(const CraneView& crane) {
  Vector3f d = F(crane.boom_tip_world_m - crane.base_world_m);
  d.z() = 0.0f;
  if (d.norm() > 0.05f) {
    return d.normalized();
  }
  const double a = crane.heading_rad + crane.slew_rad;  // Eq. 2: tip at -(c12, s12) * radius
  return Vector3f(static_cast<float>(-std::cos(a)), static_cast<float>(-std::sin(a)), 0.0f);
}

Eigen::Vector3f CabEye(const CraneView& crane, const CraneDrawParams& params) {
  // Just ahead of the window pane, so that the cab's own faces (culled from inside) and the
  // window never fill the view.
  const Superstructure s = Layout(crane, params);
  return s.cab_centre_m + s.boom_dir * (kCabHalfLength_m + 0.1f) + Vector3f(0, 0, 0.45f);
}

Eigen::Vector3f BoomFoot(const CraneView& crane, const CraneDrawParams& params) {
  return F(crane.base_world_m) + Vector3f(0, 0, params.d1_m) + BoomDirectionHorizontal(crane) * params.a2_m;
}

namespace {

// The nearest pair of all parts' clearances: a bar between the two closest points with a cube at
// each end, green, yellow within the warning distance, red within the alarm distance.
void AppendNearestPair(const RenderState& state, MeshBuffer* out) {
  const ClearanceView* nearest = nullptr;
  for (const ClearanceView& c : state.clearances) {
    if (c.within_watch && (nearest == nullptr || c.distance_m < nearest->distance_m)) nearest = &c;
  }
  if (nearest == nullptr) return;
  const Rgb& colour = nearest->level >= 2   ? palette::kCollision
                      : nearest->level == 1 ? palette::kClearanceWarning
                                            : palette::kClearanceClear;
  const Vector3f a = F(nearest->on_part_m), b = F(nearest->on_obstacle_m);
  constexpr float kBar_m = 0.15f, kCube_m = 0.35f;  // half widths, m
  const Eigen::Matrix3f identity = Eigen::Matrix3f::Identity();
  AppendBox(a, identity, Vector3f::Constant(kCube_m), colour, out);
  AppendBox(b, identity, Vector3f::Constant(kCube_m), colour, out);
  const float length = (b - a).norm();
  if (length < 1e-3f) return;
  const Vector3f x = (b - a) / length;
  Eigen::Matrix3f axes;
  axes.col(0) = x;
  axes.col(1) = x.unitOrthogonal();
  axes.col(2) = x.cross(axes.col(1));
  AppendBox(0.5f * (a + b), axes, Vector3f(0.5f * length, kBar_m, kBar_m), colour, out);
}

}  // namespace

void BuildDynamicGeometry(const SiteInfo& site, const std::vector<SteelMember>& members, const RenderState& state,
                          const Highlights& highlights, DynamicGeometry* out) {
  out->Clear();
  static thread_local std::vector<std::pair<float, Vector3f>> scratch;
  const BodyView* load = FindBody(state, BodyKind::kLoad, -1);
  if (!load) {
    for (const BodyView& b : state.bodies) {
      if (b.kind == BodyKind::kLoad) {
        load = &b;
      }
    }
  }
  for (const CraneView& crane : state.cranes) {
    static const CraneDrawParams kDefaults;
    const CraneDrawParams* p = site.Crane(crane.crane_index);
    if (!p) {
      p = &kDefaults;
    }
    const CraneHighlight hl = HighlightFor(highlights, crane.crane_index);
    Rgb colour = crane.crane_index == 0 ? palette::kMainCrane : palette::kTailCrane;
    if (crane.lmi_state >= 2) {
      colour = palette::Mix(colour, palette::kLmiTint, palette::kLmiTintAmount);
    }
    AppendCraneBody(crane, *p, hl.body ? palette::kCollision : colour, hl.body ? palette::kCollision : palette::kTrack,
                    out);
    const Vector3f boom_dir = BoomDirectionHorizontal(crane);
    AppendBoom(BoomFoot(crane, *p), F(crane.boom_tip_world_m), boom_dir, p->boom_length_m,
               hl.boom ? palette::kCollision : colour, out);
    AppendRigging(state, site, crane, *p, hl, load, out, &scratch);
  }
  if (load) {
    AppendVessel(F(load->position_m), load->orientation.cast<float>(), site.load_length_m, site.load_diameter_m,
                 highlights.load ? palette::kCollision : palette::kLoad, kVesselSlices, &out->triangles);
  }
  AppendNearestPair(state, &out->highlight);
  // Steel, saddles and foundation in collision: red copies drawn over the static geometry.
  for (int id : highlights.steel_ids) {
    auto it = std::lower_bound(members.begin(), members.end(), id,
                               [](const SteelMember& m, int value) { return m.id < value; });
    if (it == members.end() || it->id != id) {
      continue;
    }
    AppendIBeam(it->start_m, it->end_m, it->depth_m, it->width_m, palette::kCollision, &out->highlight,
                kHighlightInflate_m);
  }
  for (int index : highlights.saddles) {
    if (index < 0 || static_cast<size_t>(index) >= site.saddles.size()) {
      continue;
    }
    const BoxSite& s = site.saddles[static_cast<size_t>(index)];
    AppendAlignedBox(s.centre_m - 0.5f * s.size_m, s.centre_m + 0.5f * s.size_m, palette::kCollision, &out->highlight);
  }
  if (highlights.foundation) {
    AppendAlignedBox(site.foundation.centre_m - 0.5f * site.foundation.size_m,
                     site.foundation.centre_m + 0.5f * site.foundation.size_m, palette::kCollision, &out->highlight);
  }
}

}  // namespace rig::render
