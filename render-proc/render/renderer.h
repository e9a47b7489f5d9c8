// Draws one frame: a sky dome and the ground, then static steel from chunked GPU buffers
// (frustum culled per chunk; I-beams near the camera, one line per member as wide as its section
// looks where that is under a few pixels, plain boxes for thick steel far away; chunks front to
// back), the site, the dynamic geometry of the cranes and the load, highlights and lines.
// Needs a current OpenGL 3.3 core context; all calls on that context's thread.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/crane_mesh.h"
#include "render/scene_cache.h"

namespace rig::render {

struct FrameView {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye_m = Eigen::Vector3f::Zero();
  int viewport_height_px = 720;
};

struct RenderStats {
  int chunks_total = 0;
  int chunks_drawn = 0;   // passed the frustum test
  int chunks_ibeam = 0;   // of those, drawn as I-beams
  int chunks_line = 0;    // of those, drawn as lines
  int64_t triangles = 0;  // submitted this frame, all passes
};

struct RendererSettings {
  // Chunks are drawn as I-beams where their bounds come closer to the eye than ibeam_distance_m
  // and their thickest section would span at least ibeam_above_px pixels on screen; else as
  // boxes. Below ~5 px the flange recess is a pixel or two and a box looks the same, and every
  // I-beam costs three times a box's triangles (llvmpipe pays per triangle). The pixel rule
  // follows the window: at 1280x720 with a 55 deg view a 0.4 m section spans 5 px at 55 m, in
  // a station's 640x540 window at 41 m.
  float ibeam_distance_m = 75.0f;
  float ibeam_above_px = 5.0f;
  // Chunks whose thickest section would cover fewer pixels than this on screen are drawn as one
  // line per member, as wide as that section looks at the chunk's centre (rounded, at least
  // 1 px: SteelLineWidthPx; every member of a chunk gets the chunk's thickest section). A box
  // that thin shows one or two faces a few pixels across, and llvmpipe pays per triangle and per
  // tile touched, not per pixel, for such slivers: a box's six visible triangles run the member's
  // length, a wide line is one quad. 0 = never (boxes to the horizon).
  float line_below_px = 5.0f;
  // Distance fog toward the horizon colour; it reaches 1 before the far plane, so the ground
  // (which reaches the horizon) fades into the sky without a seam.
  float fog_start_m = 300.0f;
  float fog_end_m = 3500.0f;
  float fog_max = 1.0f;
};

// How a steel chunk is drawn: I-beams near, boxes farther, one line per member where even a box
// would be a sliver. distance_m: from the eye to the chunk's bounds; max_section_m: its thickest
// member's section; pixels_per_m_at_1m: pixels a metre spans at 1 m (0.5 * P11 * viewport
// height), so that a section s at distance d spans s * pixels_per_m_at_1m / d pixels.
enum class SteelDetail : int { kIBeam, kBox, kLine };
SteelDetail ChooseSteelDetail(float distance_m, float max_section_m, float pixels_per_m_at_1m,
                              const RendererSettings& settings);
// The width (px) of a chunk's lines: its thickest section's span at distance_m, rounded, from 1
// to max_width_px (the driver's widest line).
float SteelLineWidthPx(float distance_m, float max_section_m, float pixels_per_m_at_1m, float max_width_px);

class Renderer {
 public:
  explicit Renderer(RendererSettings settings = RendererSettings());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Compiles the shaders and creates the buffers. False with *error (shader log) on failure.
  bool Initialize(std::string* error);
  // Replaces the static scene on the GPU. The CPU mesh may be freed afterwards.
  void UploadStatic(const StaticSceneMesh& mesh);
  // Draws into the bound framebuffer (viewport already set).
  void Draw(const FrameView& view, const DynamicGeometry& dynamic, RenderStats* stats);

  const RendererSettings& settings() const { return settings_; }

 private:
  struct GpuMesh {
    unsigned vao = 0, vbo = 0, ibo = 0;
    int index_count = 0;  // triangles * 3, or line vertices for line meshes
  };
  void CreateMesh(GpuMesh* mesh, bool indexed);
  void UploadMesh(GpuMesh* mesh, const MeshBuffer& data, unsigned usage);
  void UploadLines(GpuMesh* mesh, const LineBuffer& data, unsigned usage);

  RendererSettings settings_;
  struct Program {
    unsigned id = 0;
    int view_projection = -1, origin = -1, eye = -1, fog = -1, fog_colour = -1;
    int sun = -1, light = -1;  // the steel line program only
  };
  bool LinkProgram(const char* interpolation, const char* vertex, const char* geometry, Program* program,
                   std::string* error);
  // Binds the program and sets the per-frame uniforms (origin 0).
  void UseProgram(const Program& program, const FrameView& view, const Eigen::Matrix4f& view_projection);

  Program smooth_, flat_, steel_lines_;
  GpuMesh sky_;
  GpuMesh ibeam_, box_, line_steel_, site_, ground_, grid_;
  GpuMesh dynamic_, highlight_, lines_;
  std::vector<uint32_t> ground_ring_first_;  // first index of each ground ring's triangles
  std::vector<SteelChunk> chunks_;
  using Detail = SteelDetail;
  struct Visible {
    float distance_m;
    int chunk;
    Detail detail;
    float line_width_px;  // as a line: SteelLineWidthPx
  };
  std::vector<Visible> visible_;  // reused every frame
  float max_line_width_px_ = 1.0f;  // GL_ALIASED_LINE_WIDTH_RANGE's upper end
};

}  // namespace rig::render
