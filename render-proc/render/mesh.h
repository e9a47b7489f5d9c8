// CPU-side triangle and line meshes with pre-lit vertex colours.
//
// Lighting is baked into the vertex colour when a mesh is built (one fixed sun, a hemisphere
// ambient term) so that the GPU side needs only "transform, pass colour through": on llvmpipe
// every shader instruction is paid per pixel on the CPU. (Rejected: per-pixel lighting with a
// normal attribute, which cost frame time for no visible gain on flat-shaded boxes.)
// Frames: world frame, Z up, metres. Triangles are counter-clockwise seen from outside.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace rig::render {

struct Rgb {
  float r = 1.0f;
  float g = 1.0f;
  float b = 1.0f;
};

// 16 bytes: matches the one vertex layout of renderer.cc (location 0 = position, 1 = colour).
struct Vertex {
  float position_m[3];
  uint32_t rgba;  // R in the low byte, already lit
};
static_assert(sizeof(Vertex) == 16, "vertex layout is shared with the GL attribute setup");

struct MeshBuffer {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangles, absolute indices into vertices

  void Clear() {
    vertices.clear();
    indices.clear();
  }
  size_t triangle_count() const { return indices.size() / 3; }
};

// GL_LINES: two vertices per segment.
struct LineBuffer {
  std::vector<Vertex> vertices;
  void Clear() { vertices.clear(); }
  size_t segment_count() const { return vertices.size() / 2; }
};

constexpr int kBoxTriangles = 12;
constexpr int kIBeamTriangles = 36;  // three boxes: two flanges and the web

// Unit vector toward the sun, world frame (the one light of the scene).
Eigen::Vector3f SunDirection();
// ShadeRgba's intensity: base + sky * (0.5 + 0.5 n_z) + diffuse * max(0, n . sun). The steel
// line shader (renderer.cc) lights with the same terms.
constexpr float kLightAmbientBase = 0.38f;  // every face
constexpr float kLightAmbientSky = 0.22f;   // extra for faces looking up (hemisphere term)
constexpr float kLightDiffuse = 0.55f;

// Colour of a surface with unit normal `normal_world` under the fixed sun, packed RGBA8.
uint32_t ShadeRgba(const Rgb& colour, const Eigen::Vector3f& normal_world);
// Unlit colour packed RGBA8 (lines, highlights).
uint32_t PackRgba(const Rgb& colour);

// Box with centre, right-handed orthonormal axes (columns of `axes`) and half extents along
// those axes. 24 vertices, 12 triangles.
void AppendBox(const Eigen::Vector3f& centre_m, const Eigen::Matrix3f& axes, const Eigen::Vector3f& half_extent_m,
               const Rgb& colour, MeshBuffer* mesh);

// Axis-aligned box between two corners.
void AppendAlignedBox(const Eigen::Vector3f& min_m, const Eigen::Vector3f& max_m, const Rgb& colour, MeshBuffer* mesh);

// Orientation of a structural member: columns (axis within ~25 deg of vertical) have their web
// along world x, everything else has its web in the vertical plane through the axis (beams
// stand upright). Returns false for a zero-length member.
struct MemberFrame {
  Eigen::Vector3f centre_m;
  Eigen::Matrix3f axes;  // columns: member axis, depth (web) direction, width (flange) direction
  float length_m = 0.0f;
};
bool ComputeMemberFrame(const Eigen::Vector3f& start_m, const Eigen::Vector3f& end_m, MemberFrame* frame);

// The member as one depth x width box: 12 triangles. `inflate_m` grows every side (highlights).
void AppendMemberBox(const Eigen::Vector3f& start_m, const Eigen::Vector3f& end_m, float depth_m, float width_m,
                     const Rgb& colour, MeshBuffer* mesh, float inflate_m = 0.0f);

// The member as an I-beam: two flanges and a web, 36 triangles. Flange thickness and web
// thickness follow rolled-section proportions of the depth.
void AppendIBeam(const Eigen::Vector3f& start_m, const Eigen::Vector3f& end_m, float depth_m, float width_m,
                 const Rgb& colour, MeshBuffer* mesh, float inflate_m = 0.0f);

// Pressure vessel: cylinder along the local z axis with 2:1 ellipsoidal heads, total length
// `length_m` (heads included), centred at the origin of `pose`. `slices` around the axis.
void AppendVessel(const Eigen::Vector3f& centre_m, const Eigen::Quaternionf& orientation, float length_m,
                  float diameter_m, const Rgb& colour, int slices, MeshBuffer* mesh);

// Number of triangles AppendVessel adds for `slices`.
int VesselTriangleCount(int slices);

void AppendLine(const Eigen::Vector3f& a_m, const Eigen::Vector3f& b_m, const Rgb& colour, LineBuffer* lines);

}  // namespace rig::render
