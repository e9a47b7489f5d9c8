// Assembling the chunked scene_description into one scene, and turning its static parts into
// chunked meshes for the GPU.
//
// physics-proc sends the steel in chunks of at most 1500 elements, all chunks once per second,
// and a renderer may join at any moment: SceneAssembler collects the chunks of one scene_hash
// until every chunk_index has arrived, then publishes the scene (a new generation) and ignores
// repeats. A chunk of another hash starts a new collection; the old scene stays on screen until
// the new one is complete.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_scene_description.hpp"
#include "render/mesh.h"
#include "render/site.h"

namespace rig::render {

struct SteelMember {
  int id = 0;
  int kind = 0;  // 0 column, 1 beam, 2 brace
  Eigen::Vector3f start_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f end_m = Eigen::Vector3f::Zero();
  float depth_m = 0.4f;
  float width_m = 0.3f;
};

// Bounds on what a scene may claim; anything beyond is a corrupt or hostile packet.
struct SceneLimits {
  int max_chunks = 4096;
  int max_total_elements = 2000000;
  int max_cranes = 8;
  int max_saddles = 32;
  float max_coordinate_m = 1.0e5f;
  float max_section_m = 10.0f;   // depth and width
  float max_member_m = 1000.0f;  // member length
};

class SceneAssembler {
 public:
  enum class AddResult { kRejected, kDuplicate, kStored, kCompleted };

  explicit SceneAssembler(SceneLimits limits = SceneLimits());

  // Files one decoded chunk. kRejected (with *why) for a header that breaks the limits or
  // disagrees with the other chunks of its hash; invalid members inside an accepted chunk are
  // dropped and counted in dropped_members().
  AddResult Add(const crane_msgs::lcmt_scene_description& chunk, std::string* why);

  bool complete() const { return generation_ > 0; }
  // Increments every time a scene completes; the renderer rebuilds its buffers when it changes.
  int generation() const { return generation_; }
  int64_t scene_hash() const { return scene_hash_; }
  const SiteInfo& site() const { return site_; }
  const std::vector<SteelMember>& members() const { return members_; }  // sorted by id
  int64_t dropped_members() const { return dropped_members_; }

 private:
  void Complete();

  SceneLimits limits_;
  // The collection in progress.
  int64_t pending_hash_ = 0;
  bool pending_ = false;
  int pending_chunk_count_ = 0;
  int pending_total_ = 0;
  int pending_received_ = 0;
  std::vector<char> pending_have_;
  std::vector<std::vector<SteelMember>> pending_members_;
  crane_msgs::lcmt_scene_description pending_header_;  // chunk carrying the site, elements cleared
  // The completed scene.
  int generation_ = 0;
  int64_t scene_hash_ = 0;
  SiteInfo site_;
  std::vector<SteelMember> members_;
  int64_t dropped_members_ = 0;
};

// Site information (cranes, load, saddles, foundation, bounds) from a chunk's header fields.
// Values are assumed validated by SceneAssembler.
SiteInfo SiteFromHeader(const crane_msgs::lcmt_scene_description& header, const std::vector<SteelMember>& members);

// Spatial partition of the members for culling and level of detail: recursive median splits
// along the longest axis of the member centres until each group holds at most `capacity`.
// Returns groups of indices into `members`.
std::vector<std::vector<int>> PartitionMembers(const std::vector<SteelMember>& members, int capacity);

struct SteelChunk {
  Aabb3f bounds;                   // every member's full section
  uint32_t ibeam_first_index = 0;  // into StaticSceneMesh::ibeam.indices
  uint32_t ibeam_index_count = 0;
  uint32_t box_first_index = 0;  // into StaticSceneMesh::box.indices
  uint32_t box_index_count = 0;
  uint32_t line_first_vertex = 0;  // into StaticSceneMesh::line.vertices
  uint32_t line_vertex_count = 0;
  int member_count = 0;
  float max_section_m = 0.0f;  // largest depth or width of its members
};

// Everything static that the GPU keeps: steel at three levels of detail, chunk by chunk; the
// foundation and saddles; the grid on the ground (the ground itself is the renderer's).
struct StaticSceneMesh {
  MeshBuffer ibeam;  // near: 36 triangles per member
  MeshBuffer box;    // far: 12 triangles per member
  LineBuffer line;   // thinner than a few pixels: one line along the member axis (SteelLineRgba)
  MeshBuffer site;   // foundation, saddles
  LineBuffer grid;
  std::vector<SteelChunk> chunks;
};

constexpr int kMaxAutoChunkMembers = 200;  // AutoChunkMembers' upper bound

// The most members per culling chunk (PartitionMembers' capacity): `option` if > 0, else a 64th
// of the members, 32 to 200; the median splits then give 64 to 128 chunks. Finer chunks cull
// closer to the view and give near steel its detail without the far steel of the same chunk;
// each costs a draw call per pass. The shipped 2682 members: capacity 41, 122 chunks of 20-41
// (the cab-tail view at sim 40 s then draws 23,868 triangles a frame, not 38,196 as with 16 of
// at most 200).
int AutoChunkMembers(int option, size_t members);

void BuildStaticSceneMesh(const SiteInfo& site, const std::vector<SteelMember>& members, int members_per_chunk,
                          StaticSceneMesh* mesh);

// Colour of a steel member by kind.
Rgb SteelColour(int kind);

// Vertex colour of a member drawn as a single line: RGB its unlit colour, alpha the share of its
// section that is width, width / (depth + width). The renderer's steel line shader lights the
// line for the view as the box it stands for would look (renderer.cc kSteelLineGeometryShader).
uint32_t SteelLineRgba(const SteelMember& member);

}  // namespace rig::render
