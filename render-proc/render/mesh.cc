#include "render/mesh.h"

#include <algorithm>
#include <cmath>

namespace rig::render {
namespace {

// Direction toward the sun, world frame: from the south-west and high, so that the default
// orbit view (from the -x -y side) looks at lit faces.
const Eigen::Vector3f kSunDirection = Eigen::Vector3f(-0.4f, -0.6f, 0.7f).normalized();

uint8_t ToByte(float value) { return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f)); }

uint32_t PackScaled(const Rgb& colour, float scale) {
  return static_cast<uint32_t>(ToByte(colour.r * scale)) | (static_cast<uint32_t>(ToByte(colour.g * scale)) << 8) |
         (static_cast<uint32_t>(ToByte(colour.b * scale)) << 16) | (0xFFu << 24);
}

Vertex MakeVertex(const Eigen::Vector3f& p, uint32_t rgba) { return Vertex{{p.x(), p.y(), p.z()}, rgba}; }

// Flange and web thickness as fractions of the section depth (close to HEA/UB proportions),
// with floors so that small sections still read as an I at close range.
constexpr float kFlangeFraction = 0.08f;
constexpr float kWebFraction = 0.05f;
constexpr float kMinFlange_m = 0.012f;
constexpr float kMinWeb_m = 0.008f;

// Ellipsoidal head: depth = diameter / 4 (2:1 head); rings per head.
constexpr int kHeadStacks = 6;

}  // namespace

Eigen::Vector3f SunDirection() { return kSunDirection; }

uint32_t ShadeRgba(const Rgb& colour, const Eigen::Vector3f& normal_world) {
  const float diffuse = std::max(0.0f, normal_world.dot(kSunDirection));
  const float hemisphere = 0.5f + 0.5f * normal_world.z();
  const float intensity = kLightAmbientBase + kLightAmbientSky * hemisphere + kLightDiffuse * diffuse;
  return PackScaled(colour, intensity);
}

uint32_t PackRgba(const Rgb& colour) { return PackScaled(colour, 1.0f); }

void AppendBox(const Eigen::Vector3f& centre_m, const Eigen::Matrix3f& axes, const Eigen::Vector3f& half_extent_m,
               const Rgb& colour, MeshBuffer* mesh) {
  // Face i: outward normal n = sign * axis[k]; tangents t1, t2 with t1 x t2 = n, so that the
  // corner order (-,-) (+,-) (+,+) (-,+) is counter-clockwise seen from outside.
  static constexpr int kFaces[6][4] = {
      // axis k, sign, tangent axis a, tangent axis b   (t1 = sign>0 ? a : b, t2 = other)
      {0, 1, 1, 2}, {0, -1, 1, 2}, {1, 1, 2, 0}, {1, -1, 2, 0}, {2, 1, 0, 1}, {2, -1, 0, 1}};
  for (const auto& face : kFaces) {
    const int k = face[0];
    const float sign = static_cast<float>(face[1]);
    const int ta = sign > 0 ? face[2] : face[3];
    const int tb = sign > 0 ? face[3] : face[2];
    const Eigen::Vector3f normal = sign * axes.col(k);
    const Eigen::Vector3f t1 = axes.col(ta) * half_extent_m[ta];
    const Eigen::Vector3f t2 = axes.col(tb) * half_extent_m[tb];
    const Eigen::Vector3f face_centre = centre_m + normal * half_extent_m[k];
    const uint32_t rgba = ShadeRgba(colour, normal);
    const uint32_t base = static_cast<uint32_t>(mesh->vertices.size());
    mesh->vertices.push_back(MakeVertex(face_centre - t1 - t2, rgba));
    mesh->vertices.push_back(MakeVertex(face_centre + t1 - t2, rgba));
    mesh->vertices.push_back(MakeVertex(face_centre + t1 + t2, rgba));
    mesh->vertices.push_back(MakeVertex(face_centre - t1 + t2, rgba));
    const uint32_t quad[6] = {base, base + 1, base + 2, base, base + 2, base + 3};
    mesh->indices.insert(mesh->indices.end(), quad, quad + 6);
  }
}

void AppendAlignedBox(const Eigen::Vector3f& min_m, const Eigen::Vector3f& max_m, const Rgb& colour, MeshBuffer* mesh) {
  AppendBox(0.5f * (min_m + max_m), Eigen::Matrix3f::Identity(), 0.5f * (max_m - min_m), colour, mesh);
}

bool ComputeMemberFrame(const Eigen::Vector3f& start_m, const Eigen::Vector3f& end_m, MemberFrame* frame) {
  const Eigen::Vector3f axis = end_m - start_m;
  const float length = axis.norm();
  if (!(length > 1e-6f)) {
    return false;
  }
  const Eigen::Vector3f u = axis / length;
  // cos 25 deg = 0.906: steeper than that is a column (or a steep brace) and gets its web
  // along world x; projecting z onto a near-vertical axis would be ill-conditioned.
  const Eigen::Vector3f reference = std::abs(u.z()) > 0.906f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitZ();
  Eigen::Vector3f depth_dir = reference - reference.dot(u) * u;
  depth_dir.normalize();
  const Eigen::Vector3f width_dir = u.cross(depth_dir);
  frame->centre_m = 0.5f * (start_m + end_m);
  frame->axes.col(0) = u;
  frame->axes.col(1) = depth_dir;
  frame->axes.col(2) = width_dir;
  frame->length_m = length;
  return true;
}

void AppendMemberBox(const Eigen::Vector3f& start_m, const Eigen::Vector3f& end_m, float depth_m, float width_m,
                     const Rgb& colour, MeshBuffer* mesh, float inflate_m) {
  MemberFrame frame;
  if (!ComputeMemberFrame(start_m, end_m, &frame)) {
    return;
  }
  AppendBox(frame.centre_m, frame.axes,
            Eigen::Vector3f(0.5f * frame.length_m + inflate_m, 0.5f * depth_m + inflate_m, 0.5f * width_m + inflate_m),
            colour, mesh);
}

void AppendIBeam(const Eigen::Vector3f& start_m, const Eigen::Vector3f& end_m, float depth_m, float width_m,
                 const Rgb& colour, MeshBuffer* mesh, float inflate_m) {
  MemberFrame frame;
  if (!ComputeMemberFrame(start_m, end_m, &frame)) {
    return;
  }
  const float flange = std::max(kMinFlange_m, kFlangeFraction * depth_m) + inflate_m;
  const float web = std::max(kMinWeb_m, kWebFraction * depth_m) + 2.0f * inflate_m;
  const float half_length = 0.5f * frame.length_m + inflate_m;
  const float half_depth = 0.5f * depth_m + inflate_m;
  const float half_width = 0.5f * width_m + inflate_m;
  const Eigen::Vector3f depth_dir = frame.axes.col(1);
  const Eigen::Vector3f flange_half(half_length, 0.5f * flange, half_width);
  const float flange_offset = half_depth - 0.5f * flange;
  AppendBox(frame.centre_m + depth_dir * flange_offset, frame.axes, flange_half, colour, mesh);
  AppendBox(frame.centre_m - depth_dir * flange_offset, frame.axes, flange_half, colour, mesh);
  const float web_half_depth = std::max(0.0f, half_depth - flange);
  AppendBox(frame.centre_m, frame.axes, Eigen::Vector3f(half_length, web_half_depth, 0.5f * web), colour, mesh);
}

int VesselTriangleCount(int slices) {
  // Two pole fans plus (2 * kHeadStacks - 1) bands of quads.
  return 2 * slices + (2 * kHeadStacks - 1) * slices * 2;
}

void AppendVessel(const Eigen::Vector3f& centre_m, const Eigen::Quaternionf& orientation, float length_m,
                  float diameter_m, const Rgb& colour, int slices, MeshBuffer* mesh) {
  slices = std::max(slices, 3);
  const float radius = 0.5f * diameter_m;
  const float head_depth = std::min(0.25f * diameter_m, 0.5f * length_m);
  const float half_shell = std::max(0.0f, 0.5f * length_m - head_depth);
  const Eigen::Matrix3f rotation = orientation.toRotationMatrix();

  // Profile from the bottom pole to the top pole: rings at head angles phi (-90..0 deg on the
  // bottom head, 0..90 deg on the top head). The head meets the shell with a continuous
  // tangent, so the shell needs no extra rings of its own.
  constexpr int kRings = 2 * kHeadStacks;  // rings without the poles
  float ring_z[kRings], ring_r[kRings], normal_z[kRings], normal_r[kRings];
  for (int i = 0; i < kRings; ++i) {
    const bool top = i >= kHeadStacks;
    const int k = top ? i - kHeadStacks : i + 1;  // bottom: 1..S, top: 0..S-1
    const float phi = static_cast<float>(M_PI_2) *
                      (top ? static_cast<float>(k) / kHeadStacks : -1.0f + static_cast<float>(k) / kHeadStacks);
    const float c = std::cos(phi), s = std::sin(phi);
    ring_z[i] = (top ? half_shell : -half_shell) + head_depth * s;
    ring_r[i] = radius * c;
    // Ellipse (R cos phi, h sin phi): normal proportional to (h cos phi, R sin phi).
    const Eigen::Vector2f n = Eigen::Vector2f(head_depth * c, radius * s).normalized();
    normal_r[i] = n.x();
    normal_z[i] = n.y();
  }
  auto add = [&](const Eigen::Vector3f& local_p, const Eigen::Vector3f& local_n) {
    mesh->vertices.push_back(MakeVertex(centre_m + rotation * local_p, ShadeRgba(colour, rotation * local_n)));
  };
  const uint32_t bottom_pole = static_cast<uint32_t>(mesh->vertices.size());
  add(Eigen::Vector3f(0, 0, -half_shell - head_depth), -Eigen::Vector3f::UnitZ());
  const uint32_t first_ring = static_cast<uint32_t>(mesh->vertices.size());
  for (int i = 0; i < kRings; ++i) {
    for (int j = 0; j < slices; ++j) {
      const float a = 2.0f * static_cast<float>(M_PI) * j / slices;
      const float ca = std::cos(a), sa = std::sin(a);
      add(Eigen::Vector3f(ring_r[i] * ca, ring_r[i] * sa, ring_z[i]),
          Eigen::Vector3f(normal_r[i] * ca, normal_r[i] * sa, normal_z[i]));
    }
  }
  const uint32_t top_pole = static_cast<uint32_t>(mesh->vertices.size());
  add(Eigen::Vector3f(0, 0, half_shell + head_depth), Eigen::Vector3f::UnitZ());

  auto ring_vertex = [&](int ring, int j) { return first_ring + static_cast<uint32_t>(ring * slices + (j % slices)); };
  for (int j = 0; j < slices; ++j) {
    // Bottom fan seen from below (outside) is counter-clockwise with decreasing angle.
    mesh->indices.insert(mesh->indices.end(), {bottom_pole, ring_vertex(0, j + 1), ring_vertex(0, j)});
    mesh->indices.insert(mesh->indices.end(), {top_pole, ring_vertex(kRings - 1, j), ring_vertex(kRings - 1, j + 1)});
  }
  for (int i = 0; i + 1 < kRings; ++i) {
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = ring_vertex(i, j), b = ring_vertex(i, j + 1);
      const uint32_t c = ring_vertex(i + 1, j + 1), d = ring_vertex(i + 1, j);
      mesh->indices.insert(mesh->indices.end(), {a, b, c, a, c, d});
    }
  }
}

void AppendLine(const Eigen::Vector3f& a_m, const Eigen::Vector3f& b_m, const Rgb& colour, LineBuffer* lines) {
  const uint32_t rgba = PackRgba(colour);
  lines->vertices.push_back(MakeVertex(a_m, rgba));
  lines->vertices.push_back(MakeVertex(b_m, rgba));
}

}  // namespace rig::render
