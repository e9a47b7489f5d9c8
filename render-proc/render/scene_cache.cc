#include "render/scene_cache.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "render/palette.h"

namespace rig::render {
namespace {

bool Finite(double v) { return std::isfinite(v); }
bool Finite3(const double v[3]) { return Finite(v[0]) && Finite(v[1]) && Finite(v[2]); }

Eigen::Vector3f V3(const double v[3]) {
  return Eigen::Vector3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}
Eigen::Vector3f V3(const float v[3]) { return Eigen::Vector3f(v[0], v[1], v[2]); }

bool ValidMember(const crane_msgs::lcmt_steel_element& e, const SceneLimits& limits) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(e.start_m[i]) || !std::isfinite(e.end_m[i]) ||
        std::abs(e.start_m[i]) > limits.max_coordinate_m || std::abs(e.end_m[i]) > limits.max_coordinate_m) {
      return false;
    }
  }
  if (!(e.depth_m > 0.0f && e.depth_m <= limits.max_section_m)) {
    return false;
  }
  if (!(e.width_m > 0.0f && e.width_m <= limits.max_section_m)) {
    return false;
  }
  const float length = (V3(e.end_m) - V3(e.start_m)).norm();
  return length > 1e-3f && length <= limits.max_member_m;
}

bool CheckHeader(const crane_msgs::lcmt_scene_description& c, const SceneLimits& limits, std::string* why) {
  auto fail = [&](const std::string& text) {
    if (why) {
      *why = text;
    }
    return false;
  };
  if (c.chunk_count < 1 || c.chunk_count > limits.max_chunks) {
    return fail("chunk_count " + std::to_string(c.chunk_count) + " outside [1, " + std::to_string(limits.max_chunks) +
                "]");
  }
  if (c.chunk_index < 0 || c.chunk_index >= c.chunk_count) {
    return fail("chunk_index " + std::to_string(c.chunk_index) + " outside [0, chunk_count " +
                std::to_string(c.chunk_count) + ")");
  }
  if (c.total_elements < 0 || c.total_elements > limits.max_total_elements) {
    return fail("total_elements " + std::to_string(c.total_elements) + " out of range");
  }
  if (c.num_cranes < 0 || c.num_cranes > limits.max_cranes || static_cast<int>(c.cranes.size()) != c.num_cranes) {
    return fail("num_cranes " + std::to_string(c.num_cranes) + " out of range");
  }
  if (c.num_saddles < 0 || c.num_saddles > limits.max_saddles) {
    return fail("num_saddles " + std::to_string(c.num_saddles) + " out of range");
  }
  if (!(c.load_length_m > 0.0 && c.load_length_m < 1000.0) || !(c.load_diameter_m > 0.0 && c.load_diameter_m < 100.0)) {
    return fail("load_length_m / load_diameter_m not finite and positive");
  }
  if (!Finite3(c.foundation_world_m) || !Finite3(c.foundation_size_m)) {
    return fail("foundation not finite");
  }
  for (int i = 0; i < c.num_saddles; ++i) {
    if (!Finite3(c.saddle_center_world_m[i].data()) || !Finite3(c.saddle_size_m[i].data())) {
      return fail("saddle " + std::to_string(i) + " not finite");
    }
  }
  for (const auto& g : c.cranes) {
    const double values[] = {g.heading_rad,   g.d1_m,           g.a2_m,          g.d3_m,
                             g.boom_length_m, g.track_length_m, g.track_gauge_m, g.spreader_length_m,
                             g.sling_length_m};
    bool ok = Finite3(g.base_world_m) && Finite3(g.hook_block_size_m);
    for (double v : values) {
      ok = ok && Finite(v) && std::abs(v) < 1000.0;
    }
    if (!ok) {
      return fail("crane geometry '" + g.name + "' not finite or beyond 1000 m");
    }
  }
  if (static_cast<int>(c.elements.size()) != c.num_elements) {
    return fail("num_elements disagrees with the decoded elements");
  }
  return true;
}

float PositiveOr(double value, float fallback) { return value > 0.0 ? static_cast<float>(value) : fallback; }

}  // namespace

SceneAssembler::SceneAssembler(SceneLimits limits) : limits_(limits) {}

SceneAssembler::AddResult SceneAssembler::Add(const crane_msgs::lcmt_scene_description& chunk, std::string* why) {
  if (!CheckHeader(chunk, limits_, why)) {
    return AddResult::kRejected;
  }
  if (complete() && chunk.scene_hash == scene_hash_) {
    return AddResult::kDuplicate;
  }
  if (!pending_ || chunk.scene_hash != pending_hash_) {
    // A new scene (or the first): start collecting it.
    pending_ = true;
    pending_hash_ = chunk.scene_hash;
    pending_chunk_count_ = chunk.chunk_count;
    pending_total_ = chunk.total_elements;
    pending_received_ = 0;
    pending_have_.assign(static_cast<size_t>(chunk.chunk_count), 0);
    pending_members_.assign(static_cast<size_t>(chunk.chunk_count), {});
    pending_header_ = chunk;
    pending_header_.elements.clear();
    pending_header_.num_elements = 0;
  } else if (chunk.chunk_count != pending_chunk_count_ || chunk.total_elements != pending_total_) {
    if (why) {
      *why = "chunk " + std::to_string(chunk.chunk_index) + " of scene " + std::to_string(chunk.scene_hash) +
             " says chunk_count " + std::to_string(chunk.chunk_count) + " / total_elements " +
             std::to_string(chunk.total_elements) + ", earlier chunks said " + std::to_string(pending_chunk_count_) +
             " / " + std::to_string(pending_total_);
    }
    return AddResult::kRejected;
  }
  const size_t index = static_cast<size_t>(chunk.chunk_index);
  if (pending_have_[index]) {
    return AddResult::kDuplicate;
  }
  std::vector<SteelMember>& members = pending_members_[index];
  members.reserve(chunk.elements.size());
  for (const auto& e : chunk.elements) {
    if (!ValidMember(e, limits_)) {
      ++dropped_members_;
      continue;
    }
    SteelMember m;
    m.id = e.id;
    m.kind = e.kind;  // NOLINT(bugprone-signed-char-misuse): a small signed number
    m.start_m = V3(e.start_m);
    m.end_m = V3(e.end_m);
    m.depth_m = e.depth_m;
    m.width_m = e.width_m;
    members.push_back(m);
  }
  pending_have_[index] = 1;
  ++pending_received_;
  if (pending_received_ < pending_chunk_count_) {
    return AddResult::kStored;
  }
  Complete();
  return AddResult::kCompleted;
}

void SceneAssembler::Complete() {
  members_.clear();
  for (auto& chunk_members : pending_members_) {
    members_.insert(members_.end(), chunk_members.begin(), chunk_members.end());
  }
  std::stable_sort(members_.begin(), members_.end(),
                   [](const SteelMember& a, const SteelMember& b) { return a.id < b.id; });
  site_ = SiteFromHeader(pending_header_, members_);
  scene_hash_ = pending_hash_;
  ++generation_;
  pending_ = false;
  pending_members_.clear();
  pending_have_.clear();
}

SiteInfo SiteFromHeader(const crane_msgs::lcmt_scene_description& header, const std::vector<SteelMember>& members) {
  SiteInfo site;
  for (const auto& g : header.cranes) {
    CraneDrawParams p;
    p.name = g.name;
    p.d1_m = PositiveOr(g.d1_m, p.d1_m);
    p.a2_m = static_cast<float>(g.a2_m);
    p.boom_length_m = PositiveOr(g.boom_length_m, p.boom_length_m);
    p.track_length_m = PositiveOr(g.track_length_m, p.track_length_m);
    p.track_gauge_m = PositiveOr(g.track_gauge_m, p.track_gauge_m);
    for (int i = 0; i < 3; ++i) {
      p.hook_block_size_m[i] = PositiveOr(g.hook_block_size_m[i], p.hook_block_size_m[i]);
    }
    p.spreader_length_m = std::max(0.0f, static_cast<float>(g.spreader_length_m));
    p.sling_length_m = PositiveOr(g.sling_length_m, p.sling_length_m);
    site.cranes.push_back(p);
  }
  site.load_length_m = static_cast<float>(header.load_length_m);
  site.load_diameter_m = static_cast<float>(header.load_diameter_m);
  // The message gives the foundation's top centre; keep the box centre.
  site.foundation.size_m = V3(header.foundation_size_m).cwiseAbs();
  site.foundation.centre_m = V3(header.foundation_world_m) - Eigen::Vector3f(0, 0, 0.5f * site.foundation.size_m.z());
  for (int i = 0; i < header.num_saddles; ++i) {
    BoxSite saddle;
    saddle.centre_m = V3(header.saddle_center_world_m[i].data());
    saddle.size_m = V3(header.saddle_size_m[i].data()).cwiseAbs();
    site.saddles.push_back(saddle);
  }
  for (const SteelMember& m : members) {
    const float r = 0.5f * std::hypot(m.depth_m, m.width_m);
    site.steel_bounds.Extend(m.start_m.cwiseMin(m.end_m) - Eigen::Vector3f::Constant(r));
    site.steel_bounds.Extend(m.start_m.cwiseMax(m.end_m) + Eigen::Vector3f::Constant(r));
  }
  site.site_bounds.Extend(site.steel_bounds);
  if (site.foundation.size_m.norm() > 0.0f) {
    site.site_bounds.Extend(site.foundation.centre_m - 0.5f * site.foundation.size_m);
    site.site_bounds.Extend(site.foundation.centre_m + 0.5f * site.foundation.size_m);
  }
  for (const BoxSite& s : site.saddles) {
    site.site_bounds.Extend(s.centre_m - 0.5f * s.size_m);
    site.site_bounds.Extend(s.centre_m + 0.5f * s.size_m);
  }
  for (size_t i = 0; i < header.cranes.size(); ++i) {
    const Eigen::Vector3f base = V3(header.cranes[i].base_world_m);
    const float reach = 0.5f * site.cranes[i].track_length_m;
    site.site_bounds.Extend(base - Eigen::Vector3f(reach, reach, 0.0f));
    site.site_bounds.Extend(base + Eigen::Vector3f(reach, reach, 0.0f));
  }
  if (site.site_bounds.empty()) {
    site.site_bounds.Extend(Eigen::Vector3f(-50, -50, 0));
    site.site_bounds.Extend(Eigen::Vector3f(50, 50, 10));
  }
  site.centre_m = site.site_bounds.centre();
  site.radius_m = std::max(10.0f, 0.5f * (site.site_bounds.max_m - site.site_bounds.min_m).norm());
  return site;
}

std::vector<std::vector<int>> PartitionMembers(const std::vector<SteelMember>& members, int capacity) {
  capacity = std::max(1, capacity);
  std::vector<Eigen::Vector3f> centres(members.size());
  for (size_t i = 0; i < members.size(); ++i) {
    centres[i] = 0.5f * (members[i].start_m + members[i].end_m);
  }
  std::vector<int> order(members.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::vector<int>> groups;
  // Explicit stack of [begin, end) ranges of `order` instead of recursion.
  std::vector<std::pair<size_t, size_t>> stack;
  if (!order.empty()) {
    stack.emplace_back(0, order.size());
  }
  while (!stack.empty()) {
    const auto [begin, end] = stack.back();
    stack.pop_back();
    if (end - begin <= static_cast<size_t>(capacity)) {
      groups.emplace_back(order.begin() + static_cast<long>(begin), order.begin() + static_cast<long>(end));
      continue;
    }
    Aabb3f box;
    for (size_t i = begin; i < end; ++i) {
      box.Extend(centres[static_cast<size_t>(order[i])]);
    }
    int axis = 0;
    (box.max_m - box.min_m).maxCoeff(&axis);
    const size_t mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + static_cast<long>(begin), order.begin() + static_cast<long>(mid),
                     order.begin() + static_cast<long>(end), [&](int a, int b) {
                       return centres[static_cast<size_t>(a)][axis] < centres[static_cast<size_t>(b)][axis];
                     });
    stack.emplace_back(mid, end);
    stack.emplace_back(begin, mid);
  }
  return groups;
}

Rgb SteelColour(int kind) {
  switch (kind) {
    case 0:
      return palette::kColumn;
    case 2:
      return palette::kBrace;
    default:
      return palette::kBeam;
  }
}

uint32_t SteelLineRgba(const SteelMember& member) {
  const float section_m = member.depth_m + member.width_m;
  const float width_share = section_m > 0.0f ? member.width_m / section_m : 0.5f;
  const uint32_t rgb = PackRgba(SteelColour(member.kind)) & 0x00FFFFFFu;
  return rgb | (static_cast<uint32_t>(std::lround(std::clamp(width_share, 0.0f, 1.0f) * 255.0f)) << 24);
}

namespace {

void BuildGrid(const SiteInfo& site, StaticSceneMesh* mesh) {
  const float cx = site.centre_m.x(), cy = site.centre_m.y();
  // 10 m grid over the site and a margin around it.
  constexpr float kGridStep_m = 10.0f;
  const float half = std::ceil(1.3f * site.radius_m / kGridStep_m) * kGridStep_m;
  const float gx = std::round(cx / kGridStep_m) * kGridStep_m;
  const float gy = std::round(cy / kGridStep_m) * kGridStep_m;
  for (float d = -half; d <= half + 0.01f; d += kGridStep_m) {
    AppendLine(Eigen::Vector3f(gx - half, gy + d, 0), Eigen::Vector3f(gx + half, gy + d, 0), palette::kGridLine,
               &mesh->grid);
    AppendLine(Eigen::Vector3f(gx + d, gy - half, 0), Eigen::Vector3f(gx + d, gy + half, 0), palette::kGridLine,
               &mesh->grid);
  }
}

}  // namespace

int AutoChunkMembers(int option, size_t members) {
  if (option > 0) return option;
  return static_cast<int>(std::clamp<size_t>(members / 64, 32, kMaxAutoChunkMembers));
}

void BuildStaticSceneMesh(const SiteInfo& site, const std::vector<SteelMember>& members, int members_per_chunk,
                          StaticSceneMesh* mesh) {
  *mesh = StaticSceneMesh();
  mesh->ibeam.vertices.reserve(members.size() * 72);
  mesh->ibeam.indices.reserve(members.size() * kIBeamTriangles * 3);
  mesh->box.vertices.reserve(members.size() * 24);
  mesh->box.indices.reserve(members.size() * kBoxTriangles * 3);
  mesh->line.vertices.reserve(members.size() * 2);
  for (const std::vector<int>& group : PartitionMembers(members, members_per_chunk)) {
    SteelChunk chunk;
    chunk.ibeam_first_index = static_cast<uint32_t>(mesh->ibeam.indices.size());
    chunk.box_first_index = static_cast<uint32_t>(mesh->box.indices.size());
    chunk.line_first_vertex = static_cast<uint32_t>(mesh->line.vertices.size());
    for (int index : group) {
      const SteelMember& m = members[static_cast<size_t>(index)];
      const Rgb colour = SteelColour(m.kind);
      AppendIBeam(m.start_m, m.end_m, m.depth_m, m.width_m, colour, &mesh->ibeam);
      AppendMemberBox(m.start_m, m.end_m, m.depth_m, m.width_m, colour, &mesh->box);
      const uint32_t line_rgba = SteelLineRgba(m);
      mesh->line.vertices.push_back(Vertex{{m.start_m.x(), m.start_m.y(), m.start_m.z()}, line_rgba});
      mesh->line.vertices.push_back(Vertex{{m.end_m.x(), m.end_m.y(), m.end_m.z()}, line_rgba});
      chunk.max_section_m = std::max({chunk.max_section_m, m.depth_m, m.width_m});
      const float r = 0.5f * std::hypot(m.depth_m, m.width_m);
      chunk.bounds.Extend(m.start_m.cwiseMin(m.end_m) - Eigen::Vector3f::Constant(r));
      chunk.bounds.Extend(m.start_m.cwiseMax(m.end_m) + Eigen::Vector3f::Constant(r));
    }
    chunk.ibeam_index_count = static_cast<uint32_t>(mesh->ibeam.indices.size()) - chunk.ibeam_first_index;
    chunk.box_index_count = static_cast<uint32_t>(mesh->box.indices.size()) - chunk.box_first_index;
    chunk.line_vertex_count = static_cast<uint32_t>(mesh->line.vertices.size()) - chunk.line_first_vertex;
    chunk.member_count = static_cast<int>(group.size());
    mesh->chunks.push_back(chunk);
  }
  if (site.foundation.size_m.minCoeff() > 0.0f) {
    AppendAlignedBox(site.foundation.centre_m - 0.5f * site.foundation.size_m,
                     site.foundation.centre_m + 0.5f * site.foundation.size_m, palette::kFoundation, &mesh->site);
  }
  for (const BoxSite& s : site.saddles) {
    if (s.size_m.minCoeff() <= 0.0f) {
      continue;
    }
    AppendAlignedBox(s.centre_m - 0.5f * s.size_m, s.centre_m + 0.5f * s.size_m, palette::kSaddle, &mesh->site);
  }
  BuildGrid(site, mesh);
}

}  // namespace rig::render
