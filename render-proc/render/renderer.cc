#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/gl.h"
#include "render/palette.h"

namespace rig::render {
namespace {

// Lighting is baked into the vertex colour (mesh.h), so the pixel work is one colour: llvmpipe
// shades every pixel on the CPU. Fog is per vertex for the same reason. The source is compiled
// twice: with INTERPOLATION "flat" for the flat-shaded boxes (steel, site), whose faces have one
// colour anyway and so need no per-pixel interpolation, and "smooth" for everything else.
const char* kVertexShader = R"(
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_projection;
uniform vec3 u_origin_m;    // added to every position (the sky dome follows the eye)
uniform vec3 u_eye_m;
uniform vec3 u_fog;         // start m, 1 / (end - start) 1/m, max fraction
uniform vec3 u_fog_colour;
INTERPOLATION out vec3 v_colour;
void main() {
  vec3 position = a_position_m + u_origin_m;
  gl_Position = u_view_projection * vec4(position, 1.0);
  float fog = clamp((distance(position, u_eye_m) - u_fog.x) * u_fog.y, 0.0, u_fog.z);
  v_colour = mix(a_colour.rgb, u_fog_colour, fog);
}
)";

const char* kFragmentShader = R"(
INTERPOLATION in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(v_colour, 1.0); }
)";

// Far steel as one line per member. A pre-lit colour cannot stand for a box, whose look depends
// on the side it is seen from (the lit top from above, the dark underside from below), so the
// line is lit here, once per member: the shade of each long face of the member's box (its
// frame as ComputeMemberFrame builds it, its light as ShadeRgba's), weighted by the area that
// face shows toward the eye. The vertex colour is the member's unlit colour, alpha the width's
// share of the section (SteelLineRgba): the faces facing the depth direction span the width.
const char* kSteelLineVertexShader = R"(
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec4 a_colour;
out vec3 g_position_m;
out vec4 g_colour;
void main() {
  g_position_m = a_position_m;
  g_colour = a_colour;
}
)";

const char* kSteelLineGeometryShader = R"(
layout(lines) in;
layout(line_strip, max_vertices = 2) out;
in vec3 g_position_m[];
in vec4 g_colour[];
uniform mat4 u_view_projection;
uniform vec3 u_eye_m;
uniform vec3 u_fog;
uniform vec3 u_fog_colour;
uniform vec3 u_sun;
uniform vec3 u_light;  // ambient base, ambient sky, diffuse
flat out vec3 v_colour;
float Shade(vec3 n) { return u_light.x + u_light.y * (0.5 + 0.5 * n.z) + u_light.z * max(0.0, dot(n, u_sun)); }
void main() {
  vec3 axis = g_position_m[1] - g_position_m[0];
  vec3 u = length(axis) > 1e-6 ? normalize(axis) : vec3(0.0, 0.0, 1.0);
  vec3 reference = abs(u.z) > 0.906 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 0.0, 1.0);
  vec3 depth_dir = normalize(reference - dot(reference, u) * u);
  vec3 width_dir = cross(u, depth_dir);
  vec3 middle = 0.5 * (g_position_m[0] + g_position_m[1]);
  vec3 to_eye = u_eye_m - middle;
  to_eye = length(to_eye) > 1e-6 ? normalize(to_eye) : vec3(0.0, 0.0, 1.0);
  float cos_depth = dot(to_eye, depth_dir), cos_width = dot(to_eye, width_dir);
  float area_depth_face = g_colour[0].a * abs(cos_depth);
  float area_width_face = (1.0 - g_colour[0].a) * abs(cos_width);
  float area = area_depth_face + area_width_face;
  float intensity = area > 1e-6
      ? (area_depth_face * Shade(sign(cos_depth) * depth_dir) + area_width_face * Shade(sign(cos_width) * width_dir)) / area
      : Shade(depth_dir);
  float fog = clamp((distance(middle, u_eye_m) - u_fog.x) * u_fog.y, 0.0, u_fog.z);
  vec3 colour = mix(min(g_colour[0].rgb * intensity, vec3(1.0)), u_fog_colour, fog);
  for (int i = 0; i < 2; ++i) {
    v_colour = colour;
    gl_Position = u_view_projection * vec4(g_position_m[i], 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
)";

// Sky dome around the eye: rings of constant elevation, colour from the horizon to the zenith.
// Radius 10 m: it is drawn first without depth, so only its direction matters, and so close it
// gets no fog.
constexpr float kSkyRadius_m = 10.0f;
void BuildSkyDome(MeshBuffer* mesh) {
  constexpr int kSlices = 24;
  // From the horizon up; below it is ground (which reaches the horizon, see BuildGroundRings).
  const float elevations_deg[] = {0.0f, 6.0f, 15.0f, 30.0f, 50.0f, 72.0f};
  constexpr int kRings = sizeof(elevations_deg) / sizeof(elevations_deg[0]);
  for (int r = 0; r < kRings; ++r) {
    const float e = elevations_deg[r] * static_cast<float>(M_PI) / 180.0f;
    const float t = std::sqrt(std::max(0.0f, std::sin(e)));
    const uint32_t rgba = PackRgba(palette::Mix(palette::kSkyHorizon, palette::kSkyZenith, t));
    for (int j = 0; j < kSlices; ++j) {
      const float a = 2.0f * static_cast<float>(M_PI) * j / kSlices;
      mesh->vertices.push_back(Vertex{{kSkyRadius_m * std::cos(e) * std::cos(a),
                                       kSkyRadius_m * std::cos(e) * std::sin(a), kSkyRadius_m * std::sin(e)},
                                      rgba});
    }
  }
  const uint32_t pole = static_cast<uint32_t>(mesh->vertices.size());
  mesh->vertices.push_back(Vertex{{0.0f, 0.0f, kSkyRadius_m}, PackRgba(palette::kSkyZenith)});
  for (int r = 0; r + 1 < kRings; ++r) {
    for (int j = 0; j < kSlices; ++j) {
      const uint32_t a = static_cast<uint32_t>(r * kSlices + j);
      const uint32_t b = static_cast<uint32_t>(r * kSlices + (j + 1) % kSlices);
      mesh->indices.insert(mesh->indices.end(), {a, b, b + kSlices, a, b + kSlices, a + kSlices});
    }
  }
  for (int j = 0; j < kSlices; ++j) {
    const uint32_t a = static_cast<uint32_t>((kRings - 1) * kSlices + j);
    const uint32_t b = static_cast<uint32_t>((kRings - 1) * kSlices + (j + 1) % kSlices);
    mesh->indices.insert(mesh->indices.end(), {a, b, pole});
  }
}

// The ground: rings around the eye's foot point out to "infinity" (1000 km, drawn with depth
// clamping so that the far plane does not cut it). Only the part beyond the fog start is drawn;
// nearer ground is the clear colour, the same colour unfogged. On llvmpipe this saves shading
// the half of the screen that is near ground. kGroundRings_m[k] starts at index ring_first[k].
constexpr float kGroundRings_m[] = {0.0f,   25.0f,  50.0f,   75.0f,   100.0f,  125.0f,  150.0f,
                                    175.0f, 200.0f, 225.0f,  250.0f,  275.0f,  300.0f,  400.0f,
                                    550.0f, 800.0f, 1200.0f, 1800.0f, 2700.0f, 4000.0f, 1.0e6f};
constexpr int kGroundRingCount = sizeof(kGroundRings_m) / sizeof(kGroundRings_m[0]);

void BuildGroundRings(MeshBuffer* mesh, std::vector<uint32_t>* ring_first) {
  constexpr int kSlices = 32;
  const uint32_t rgba = ShadeRgba(palette::kGround, Eigen::Vector3f::UnitZ());
  mesh->vertices.push_back(Vertex{{0.0f, 0.0f, 0.0f}, rgba});  // ring 0: the centre point
  for (int r = 1; r < kGroundRingCount; ++r) {
    for (int j = 0; j < kSlices; ++j) {
      const float a = 2.0f * static_cast<float>(M_PI) * j / kSlices;
      mesh->vertices.push_back(Vertex{{kGroundRings_m[r] * std::cos(a), kGroundRings_m[r] * std::sin(a), 0.0f}, rgba});
    }
  }
  auto ring_vertex = [](int r, int j) {
    return r == 0 ? 0u : static_cast<uint32_t>(1 + (r - 1) * kSlices + (j % kSlices));
  };
  ring_first->clear();
  for (int r = 0; r + 1 < kGroundRingCount; ++r) {
    ring_first->push_back(static_cast<uint32_t>(mesh->indices.size()));
    for (int j = 0; j < kSlices; ++j) {
      const uint32_t a = ring_vertex(r, j), b = ring_vertex(r, j + 1);
      const uint32_t c = ring_vertex(r + 1, j + 1), d = ring_vertex(r + 1, j);
      if (r == 0) {
        mesh->indices.insert(mesh->indices.end(), {a, d, c});  // counter-clockwise from above
      } else {
        mesh->indices.insert(mesh->indices.end(), {a, d, c, a, c, b});
      }
    }
  }
}

bool Compile(GLenum type, const char* source, GLuint* shader, std::string* error) {
  *shader = glCreateShader(type);
  glShaderSource(*shader, 1, &source, nullptr);
  glCompileShader(*shader);
  GLint ok = 0;
  glGetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
  if (ok) {
    return true;
  }
  char log[2048] = {0};
  glGetShaderInfoLog(*shader, sizeof(log) - 1, nullptr, log);
  const char* stage = type == GL_VERTEX_SHADER ? "vertex" : type == GL_GEOMETRY_SHADER ? "geometry" : "fragment";
  *error = std::string(stage) + " shader did not compile: " + log;
  return false;
}

// Compiles and links the given stages (geometry may be null) with the prefix "#version 330
// core" and INTERPOLATION defined.
bool Link(const char* interpolation, const char* vertex, const char* geometry, const char* fragment, GLuint* program,
          std::string* error) {
  const std::string prefix = std::string("#version 330 core\n#define INTERPOLATION ") + interpolation + "\n";
  struct Stage {
    GLenum type;
    const char* source;
    GLuint shader = 0;
  };
  Stage stages[] = {{GL_VERTEX_SHADER, vertex}, {GL_GEOMETRY_SHADER, geometry}, {GL_FRAGMENT_SHADER, fragment}};
  bool compiled = true;
  for (Stage& stage : stages) {
    if (stage.source != nullptr && compiled) {
      compiled = Compile(stage.type, (prefix + stage.source).c_str(), &stage.shader, error);
    }
  }
  if (compiled) {
    *program = glCreateProgram();
    for (const Stage& stage : stages) {
      if (stage.shader != 0) glAttachShader(*program, stage.shader);
    }
    glLinkProgram(*program);
  }
  for (const Stage& stage : stages) {
    if (stage.shader != 0) glDeleteShader(stage.shader);
  }
  if (!compiled) {
    return false;
  }
  GLint ok = 0;
  glGetProgramiv(*program, GL_LINK_STATUS, &ok);
  if (ok) {
    return true;
  }
  char log[2048] = {0};
  glGetProgramInfoLog(*program, sizeof(log) - 1, nullptr, log);
  *error = std::string("shader program did not link: ") + log;
  return false;
}

// GL takes buffer offsets as pointers.
const void* ByteOffset(size_t bytes) { return reinterpret_cast<const void*>(bytes); }  // NOLINT

Rgb UnpackRgb(uint32_t rgba) {
  return Rgb{(rgba & 0xFF) / 255.0f, ((rgba >> 8) & 0xFF) / 255.0f, ((rgba >> 16) & 0xFF) / 255.0f};
}

}  // namespace

SteelDetail ChooseSteelDetail(float distance_m, float max_section_m, float pixels_per_m_at_1m,
                              const RendererSettings& settings) {
  const float section_px_times_distance = max_section_m * pixels_per_m_at_1m;
  if (distance_m < settings.ibeam_distance_m && section_px_times_distance >= settings.ibeam_above_px * distance_m) {
    return SteelDetail::kIBeam;
  }
  if (settings.line_below_px > 0.0f && section_px_times_distance < settings.line_below_px * distance_m) {
    return SteelDetail::kLine;
  }
  return SteelDetail::kBox;
}

float SteelLineWidthPx(float distance_m, float max_section_m, float pixels_per_m_at_1m, float max_width_px) {
  const float section_px = max_section_m * pixels_per_m_at_1m / std::max(distance_m, 1.0f);
  return std::clamp(std::round(section_px), 1.0f, std::max(1.0f, max_width_px));
}

Renderer::Renderer(RendererSettings settings) : settings_(settings) {}

Renderer::~Renderer() {
  for (GpuMesh* m : {&sky_, &ibeam_, &box_, &line_steel_, &site_, &ground_, &grid_, &dynamic_, &highlight_, &lines_}) {
    if (m->vao) {
      glDeleteVertexArrays(1, &m->vao);
    }
    if (m->vbo) {
      glDeleteBuffers(1, &m->vbo);
    }
    if (m->ibo) {
      glDeleteBuffers(1, &m->ibo);
    }
  }
  for (Program* p : {&smooth_, &flat_, &steel_lines_}) {
    if (p->id) {
      glDeleteProgram(p->id);
    }
  }
}

bool Renderer::LinkProgram(const char* interpolation, const char* vertex, const char* geometry, Program* program,
                           std::string* error) {
  if (!Link(interpolation, vertex, geometry, kFragmentShader, &program->id, error)) {
    return false;
  }
  program->view_projection = glGetUniformLocation(program->id, "u_view_projection");
  program->origin = glGetUniformLocation(program->id, "u_origin_m");
  program->eye = glGetUniformLocation(program->id, "u_eye_m");
  program->fog = glGetUniformLocation(program->id, "u_fog");
  program->fog_colour = glGetUniformLocation(program->id, "u_fog_colour");
  program->sun = glGetUniformLocation(program->id, "u_sun");
  program->light = glGetUniformLocation(program->id, "u_light");
  return true;
}

bool Renderer::Initialize(std::string* error) {
  if (!LinkProgram("smooth", kVertexShader, nullptr, &smooth_, error) ||
      !LinkProgram("flat", kVertexShader, nullptr, &flat_, error) ||
      !LinkProgram("flat", kSteelLineVertexShader, kSteelLineGeometryShader, &steel_lines_, error)) {
    return false;
  }
  for (GpuMesh* m : {&sky_, &ibeam_, &box_, &site_, &ground_, &dynamic_, &highlight_}) {
    CreateMesh(m, true);
  }
  for (GpuMesh* m : {&line_steel_, &grid_, &lines_}) {
    CreateMesh(m, false);
  }
  MeshBuffer sky;
  BuildSkyDome(&sky);
  UploadMesh(&sky_, sky, GL_STATIC_DRAW);
  MeshBuffer ground;
  BuildGroundRings(&ground, &ground_ring_first_);
  UploadMesh(&ground_, ground, GL_STATIC_DRAW);
  // Wide lines for far steel where the driver has them; a forward-compatible context refuses
  // widths over 1, and then far steel is drawn one pixel wide.
  GLint context_flags = 0;
  glGetIntegerv(GL_CONTEXT_FLAGS, &context_flags);
  GLfloat line_range_px[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, line_range_px);
  max_line_width_px_ =
      (context_flags & GL_CONTEXT_FLAG_FORWARD_COMPATIBLE_BIT) ? 1.0f : std::max(1.0f, line_range_px[1]);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  const GLenum gl_error = glGetError();
  if (gl_error != GL_NO_ERROR) {
    *error = "OpenGL error " + std::to_string(gl_error) + " while creating the renderer";
    return false;
  }
  return true;
}

void Renderer::CreateMesh(GpuMesh* mesh, bool indexed) {
  glGenVertexArrays(1, &mesh->vao);
  glBindVertexArray(mesh->vao);
  glGenBuffers(1, &mesh->vbo);
  glBindBuffer(GL_ARRAY_BUFFER, mesh->vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), ByteOffset(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), ByteOffset(offsetof(Vertex, rgba)));
  if (indexed) {
    glGenBuffers(1, &mesh->ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh->ibo);  // recorded in the VAO
  }
  glBindVertexArray(0);
}

void Renderer::UploadMesh(GpuMesh* mesh, const MeshBuffer& data, unsigned usage) {
  // glBufferData with the full size every time: for the per-frame buffers this orphans the old
  // storage, so llvmpipe need not wait for the previous frame's draws to finish with it.
  // (Rejected: glBufferSubData into a fixed buffer, which synchronises with the rasteriser.)
  glBindVertexArray(mesh->vao);
  glBindBuffer(GL_ARRAY_BUFFER, mesh->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(Vertex)), data.vertices.data(),
               usage);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(uint32_t)),
               data.indices.data(), usage);
  mesh->index_count = static_cast<int>(data.indices.size());
  glBindVertexArray(0);
}

void Renderer::UploadLines(GpuMesh* mesh, const LineBuffer& data, unsigned usage) {
  glBindBuffer(GL_ARRAY_BUFFER, mesh->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(Vertex)), data.vertices.data(),
               usage);
  mesh->index_count = static_cast<int>(data.vertices.size());
}

void Renderer::UploadStatic(const StaticSceneMesh& mesh) {
  UploadMesh(&ibeam_, mesh.ibeam, GL_STATIC_DRAW);
  UploadMesh(&box_, mesh.box, GL_STATIC_DRAW);
  glBindVertexArray(line_steel_.vao);
  UploadLines(&line_steel_, mesh.line, GL_STATIC_DRAW);
  glBindVertexArray(0);
  UploadMesh(&site_, mesh.site, GL_STATIC_DRAW);
  UploadLines(&grid_, mesh.grid, GL_STATIC_DRAW);
  chunks_ = mesh.chunks;
  visible_.reserve(chunks_.size());
}

void Renderer::UseProgram(const Program& program, const FrameView& view, const Eigen::Matrix4f& view_projection) {
  glUseProgram(program.id);
  glUniformMatrix4fv(program.view_projection, 1, GL_FALSE, view_projection.data());
  glUniform3f(program.origin, 0.0f, 0.0f, 0.0f);
  glUniform3f(program.eye, view.eye_m.x(), view.eye_m.y(), view.eye_m.z());
  const float fog_span = std::max(1.0f, settings_.fog_end_m - settings_.fog_start_m);
  glUniform3f(program.fog, settings_.fog_start_m, 1.0f / fog_span, settings_.fog_max);
  const Rgb& horizon = palette::kSkyHorizon;
  glUniform3f(program.fog_colour, horizon.r, horizon.g, horizon.b);
  if (program.sun >= 0) {
    const Eigen::Vector3f sun = SunDirection();
    glUniform3f(program.sun, sun.x(), sun.y(), sun.z());
    glUniform3f(program.light, kLightAmbientBase, kLightAmbientSky, kLightDiffuse);
  }
}

void Renderer::Draw(const FrameView& view, const DynamicGeometry& dynamic, RenderStats* stats) {
  RenderStats local;
  const Eigen::Matrix4f view_projection = view.projection * view.view;
  auto draw_triangles = [&](const GpuMesh& mesh) {
    if (mesh.index_count == 0) {
      return;
    }
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    local.triangles += mesh.index_count / 3;
  };
  auto draw_lines = [&](const GpuMesh& mesh) {
    if (mesh.index_count == 0) {
      return;
    }
    glBindVertexArray(mesh.vao);
    glDrawArrays(GL_LINES, 0, mesh.index_count);
  };
  // Background without depth: the clear colour is the near ground, then the sky dome around
  // the eye, the fogged ground beyond the fog start and the grid. Everything stands on the
  // ground, so from above it the ground is behind whatever is drawn later, and skipping its
  // depth test and write saves llvmpipe a depth pass over the screen. (Rejected: a full-screen
  // sky pass last with depth test LEQUAL, which ran the depth test over every tile; a ground
  // mesh under the whole view, which shaded the near ground that the clear colour gives for
  // free; banded scissored clears, which llvmpipe turns into quads.)
  const bool above_ground = view.eye_m.z() > 0.0f;
  const Rgb ground = UnpackRgb(ShadeRgba(palette::kGround, Eigen::Vector3f::UnitZ()));
  const Rgb& clear = above_ground ? ground : palette::kSkyHorizon;
  glClearColor(clear.r, clear.g, clear.b, 1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  UseProgram(smooth_, view, view_projection);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_DEPTH_CLAMP);  // the ground's outer ring lies far beyond the far plane
  glDisable(GL_CULL_FACE);   // the dome is seen from inside
  glUniform3f(smooth_.origin, view.eye_m.x(), view.eye_m.y(), view.eye_m.z());
  draw_triangles(sky_);
  glEnable(GL_CULL_FACE);
  if (above_ground) {
    // Innermost ring whose points are all nearer than the fog start: fog 0 there, the same as
    // the clear colour, so there is no seam.
    const float h = view.eye_m.z();
    const float fog_free_m = std::sqrt(std::max(0.0f, settings_.fog_start_m * settings_.fog_start_m - h * h));
    int first_ring = 0;
    while (first_ring + 1 < static_cast<int>(ground_ring_first_.size()) &&
           kGroundRings_m[first_ring + 1] <= fog_free_m) {
      ++first_ring;
    }
    const uint32_t first = ground_ring_first_[static_cast<size_t>(first_ring)];
    glUniform3f(smooth_.origin, view.eye_m.x(), view.eye_m.y(), 0.0f);
    glBindVertexArray(ground_.vao);
    glDrawElements(GL_TRIANGLES, ground_.index_count - static_cast<GLsizei>(first), GL_UNSIGNED_INT,
                   ByteOffset(first * sizeof(uint32_t)));
    local.triangles += (ground_.index_count - first) / 3;
    glUniform3f(smooth_.origin, 0.0f, 0.0f, 0.0f);
    draw_lines(grid_);
  }
  glUniform3f(smooth_.origin, 0.0f, 0.0f, 0.0f);
  glDisable(GL_DEPTH_CLAMP);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);

  // Steel: cull, pick the detail, then draw front to back so that the depth test rejects hidden
  // pixels before they are shaded.
  const Frustum frustum = Frustum::FromViewProjection(view_projection);
  // A section of s metres at distance d covers s * P11 * H / (2 d) pixels.
  const float pixels_per_m_at_1m = 0.5f * view.projection(1, 1) * view.viewport_height_px;
  visible_.clear();
  for (size_t i = 0; i < chunks_.size(); ++i) {
    const SteelChunk& c = chunks_[i];
    if (!frustum.IntersectsAabb(c.bounds)) {
      continue;
    }
    const float distance = DistanceToAabb(c.bounds, view.eye_m);
    visible_.push_back({distance, static_cast<int>(i),
                        ChooseSteelDetail(distance, c.max_section_m, pixels_per_m_at_1m, settings_),
                        SteelLineWidthPx((c.bounds.centre() - view.eye_m).norm(), c.max_section_m, pixels_per_m_at_1m,
                                         max_line_width_px_)});
  }
  std::sort(visible_.begin(), visible_.end(),
            [](const Visible& a, const Visible& b) { return a.distance_m < b.distance_m; });
  local.chunks_total = static_cast<int>(chunks_.size());
  local.chunks_drawn = static_cast<int>(visible_.size());
  UseProgram(flat_, view, view_projection);
  // One pass per detail so that each VAO is bound once; front to back within each.
  glBindVertexArray(ibeam_.vao);
  for (const Visible& v : visible_) {
    if (v.detail != Detail::kIBeam) {
      continue;
    }
    const SteelChunk& c = chunks_[static_cast<size_t>(v.chunk)];
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(c.ibeam_index_count), GL_UNSIGNED_INT,
                   ByteOffset(c.ibeam_first_index * sizeof(uint32_t)));
    local.triangles += c.ibeam_index_count / 3;
    ++local.chunks_ibeam;
  }
  glBindVertexArray(box_.vao);
  for (const Visible& v : visible_) {
    if (v.detail != Detail::kBox) {
      continue;
    }
    const SteelChunk& c = chunks_[static_cast<size_t>(v.chunk)];
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(c.box_index_count), GL_UNSIGNED_INT,
                   ByteOffset(c.box_first_index * sizeof(uint32_t)));
    local.triangles += c.box_index_count / 3;
  }
  UseProgram(steel_lines_, view, view_projection);
  glBindVertexArray(line_steel_.vao);
  for (const Visible& v : visible_) {
    if (v.detail != Detail::kLine) {
      continue;
    }
    const SteelChunk& c = chunks_[static_cast<size_t>(v.chunk)];
    glLineWidth(v.line_width_px);
    glDrawArrays(GL_LINES, static_cast<GLint>(c.line_first_vertex), static_cast<GLsizei>(c.line_vertex_count));
    ++local.chunks_line;
  }
  glLineWidth(1.0f);
  UseProgram(flat_, view, view_projection);
  draw_triangles(site_);

  // Cranes, rigging and the load: rebuilt every frame.
  UploadMesh(&dynamic_, dynamic.triangles, GL_STREAM_DRAW);
  UploadMesh(&highlight_, dynamic.highlight, GL_STREAM_DRAW);
  glBindVertexArray(lines_.vao);
  UploadLines(&lines_, dynamic.lines, GL_STREAM_DRAW);
  UseProgram(smooth_, view, view_projection);
  draw_triangles(dynamic_);
  if (highlight_.index_count > 0) {
    // Highlights are drawn over the geometry they mark: pulled toward the camera in depth.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
    draw_triangles(highlight_);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  draw_lines(lines_);
  glBindVertexArray(0);
  if (stats) {
    *stats = local;
  }
}

}  // namespace rig::render
