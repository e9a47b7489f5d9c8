// Draws one frame: static steel from chunked GPU buffers (frustum culled per chunk, I-beams
// near the camera and plain boxes further away, chunks front to back), the site, the dynamic
// geometry of the cranes and the load, highlights, lines, the ground and a sky gradient.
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
};

struct RenderStats {
  int chunks_total = 0;
  int chunks_drawn = 0;   // passed the frustum test
  int chunks_ibeam = 0;   // of those, drawn as I-beams
  int64_t triangles = 0;  // submitted this frame, all passes
};

struct RendererSettings {
  // Chunks whose bounds come closer to the eye than this are drawn as I-beams. At 75 m and
  // 1280x720 with a 55 deg view a 0.4 m section spans ~5 px, so the I is still visible;
  // beyond, the flange recess is a pixel or less and a box looks the same.
  float ibeam_distance_m = 75.0f;
  float fog_start_m = 300.0f;
  float fog_end_m = 2500.0f;
  float fog_max = 0.65f;
};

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
    int index_count = 0;   // triangles * 3, or line vertices for line meshes
  };
  void CreateMesh(GpuMesh* mesh, bool indexed);
  void UploadMesh(GpuMesh* mesh, const MeshBuffer& data, unsigned usage);
  void UploadLines(GpuMesh* mesh, const LineBuffer& data, unsigned usage);

  RendererSettings settings_;
  unsigned program_ = 0;
  int u_view_projection_ = -1, u_eye_ = -1, u_fog_ = -1, u_fog_colour_ = -1;
  unsigned sky_program_ = 0;
  int u_sky_inverse_ = -1, u_sky_eye_ = -1, u_sky_zenith_ = -1, u_sky_horizon_ = -1;
  unsigned sky_vao_ = 0;
  GpuMesh ibeam_, box_, site_, ground_, grid_;
  GpuMesh dynamic_, highlight_, lines_;
  std::vector<SteelChunk> chunks_;
  struct Visible {
    float distance_m;
    int chunk;
  };
  std::vector<Visible> visible_;  // reused every frame
};

}  // namespace rig::render
