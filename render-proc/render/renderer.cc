#include "render/renderer.h"

#include <algorithm>
#include <cstdint>

#include "render/gl.h"
#include "render/palette.h"

namespace rig::render {
namespace {

// Lighting is baked into the vertex colour (mesh.h), so the pixel work is one interpolated
// colour: llvmpipe shades every pixel on the CPU. Fog is per vertex for the same reason.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_projection;
uniform vec3 u_eye_m;
uniform vec3 u_fog;         // start m, 1 / (end - start) 1/m, max fraction
uniform vec3 u_fog_colour;
out vec3 v_colour;
void main() {
  gl_Position = u_view_projection * vec4(a_position_m, 1.0);
  float fog = clamp((distance(a_position_m, u_eye_m) - u_fog.x) * u_fog.y, 0.0, u_fog.z);
  v_colour = mix(a_colour.rgb, u_fog_colour, fog);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(v_colour, 1.0); }
)";

// One triangle covering the screen at the far plane; drawn last with depth test LEQUAL, so only
// pixels that nothing else covered are shaded. The eye ray is linear in screen space in the
// form (far point * w - eye * w), so it interpolates exactly without a perspective divide.
const char* kSkyVertexShader = R"(#version 330 core
uniform mat4 u_inverse_view_projection;
uniform vec3 u_eye_m;
out vec3 v_ray;
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  vec4 far_point = u_inverse_view_projection * vec4(corner, 1.0, 1.0);
  v_ray = far_point.xyz - u_eye_m * far_point.w;
  gl_Position = vec4(corner, 1.0, 1.0);
}
)";

const char* kSkyFragmentShader = R"(#version 330 core
in vec3 v_ray;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
out vec4 o_colour;
void main() {
  float elevation = clamp(normalize(v_ray).z, 0.0, 1.0);
  o_colour = vec4(mix(u_horizon, u_zenith, sqrt(elevation)), 1.0);
}
)";

bool Compile(GLenum type, const char* source, GLuint* shader, std::string* error) {
  *shader = glCreateShader(type);
  glShaderSource(*shader, 1, &source, nullptr);
  glCompileShader(*shader);
  GLint ok = 0;
  glGetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
  if (ok) return true;
  char log[2048] = {0};
  glGetShaderInfoLog(*shader, sizeof(log) - 1, nullptr, log);
  *error = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
           " shader did not compile: " + log;
  return false;
}

bool Link(const char* vs_source, const char* fs_source, GLuint* program, std::string* error) {
  GLuint vs = 0, fs = 0;
  if (!Compile(GL_VERTEX_SHADER, vs_source, &vs, error) ||
      !Compile(GL_FRAGMENT_SHADER, fs_source, &fs, error)) {
    return false;
  }
  *program = glCreateProgram();
  glAttachShader(*program, vs);
  glAttachShader(*program, fs);
  glLinkProgram(*program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(*program, GL_LINK_STATUS, &ok);
  if (ok) return true;
  char log[2048] = {0};
  glGetProgramInfoLog(*program, sizeof(log) - 1, nullptr, log);
  *error = std::string("shader program did not link: ") + log;
  return false;
}

const void* ByteOffset(size_t bytes) { return reinterpret_cast<const void*>(bytes); }

}  // namespace

Renderer::Renderer(RendererSettings settings) : settings_(settings) {}

Renderer::~Renderer() {
  for (GpuMesh* m : {&ibeam_, &box_, &site_, &ground_, &grid_, &dynamic_, &highlight_, &lines_}) {
    if (m->vao) glDeleteVertexArrays(1, &m->vao);
    if (m->vbo) glDeleteBuffers(1, &m->vbo);
    if (m->ibo) glDeleteBuffers(1, &m->ibo);
  }
  if (sky_vao_) glDeleteVertexArrays(1, &sky_vao_);
  if (program_) glDeleteProgram(program_);
  if (sky_program_) glDeleteProgram(sky_program_);
}

bool Renderer::Initialize(std::string* error) {
  if (!Link(kVertexShader, kFragmentShader, &program_, error)) return false;
  if (!Link(kSkyVertexShader, kSkyFragmentShader, &sky_program_, error)) return false;
  u_view_projection_ = glGetUniformLocation(program_, "u_view_projection");
  u_eye_ = glGetUniformLocation(program_, "u_eye_m");
  u_fog_ = glGetUniformLocation(program_, "u_fog");
  u_fog_colour_ = glGetUniformLocation(program_, "u_fog_colour");
  u_sky_inverse_ = glGetUniformLocation(sky_program_, "u_inverse_view_projection");
  u_sky_eye_ = glGetUniformLocation(sky_program_, "u_eye_m");
  u_sky_zenith_ = glGetUniformLocation(sky_program_, "u_zenith");
  u_sky_horizon_ = glGetUniformLocation(sky_program_, "u_horizon");
  for (GpuMesh* m : {&ibeam_, &box_, &site_, &ground_, &dynamic_, &highlight_}) CreateMesh(m, true);
  for (GpuMesh* m : {&grid_, &lines_}) CreateMesh(m, false);
  glGenVertexArrays(1, &sky_vao_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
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
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                        ByteOffset(offsetof(Vertex, rgba)));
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
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(Vertex)),
               data.vertices.data(), usage);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(data.indices.size() * sizeof(uint32_t)),
               data.indices.data(), usage);
  mesh->index_count = static_cast<int>(data.indices.size());
  glBindVertexArray(0);
}

void Renderer::UploadLines(GpuMesh* mesh, const LineBuffer& data, unsigned usage) {
  glBindBuffer(GL_ARRAY_BUFFER, mesh->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(Vertex)),
               data.vertices.data(), usage);
  mesh->index_count = static_cast<int>(data.vertices.size());
}

void Renderer::UploadStatic(const StaticSceneMesh& mesh) {
  UploadMesh(&ibeam_, mesh.ibeam, GL_STATIC_DRAW);
  UploadMesh(&box_, mesh.box, GL_STATIC_DRAW);
  UploadMesh(&site_, mesh.site, GL_STATIC_DRAW);
  UploadMesh(&ground_, mesh.ground, GL_STATIC_DRAW);
  UploadLines(&grid_, mesh.grid, GL_STATIC_DRAW);
  chunks_ = mesh.chunks;
  visible_.reserve(chunks_.size());
}

void Renderer::Draw(const FrameView& view, const DynamicGeometry& dynamic, RenderStats* stats) {
  RenderStats local;
  const Eigen::Matrix4f view_projection = view.projection * view.view;
  const Rgb& horizon = palette::kSkyHorizon;
  glClearColor(horizon.r, horizon.g, horizon.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);

  glUseProgram(program_);
  glUniformMatrix4fv(u_view_projection_, 1, GL_FALSE, view_projection.data());
  glUniform3f(u_eye_, view.eye_m.x(), view.eye_m.y(), view.eye_m.z());
  const float fog_span = std::max(1.0f, settings_.fog_end_m - settings_.fog_start_m);
  glUniform3f(u_fog_, settings_.fog_start_m, 1.0f / fog_span, settings_.fog_max);
  glUniform3f(u_fog_colour_, horizon.r, horizon.g, horizon.b);

  // Steel: cull, then draw front to back so that the depth test rejects hidden pixels before
  // they are shaded.
  const Frustum frustum = Frustum::FromViewProjection(view_projection);
  visible_.clear();
  for (size_t i = 0; i < chunks_.size(); ++i) {
    if (!frustum.IntersectsAabb(chunks_[i].bounds)) continue;
    visible_.push_back({DistanceToAabb(chunks_[i].bounds, view.eye_m), static_cast<int>(i)});
  }
  std::sort(visible_.begin(), visible_.end(),
            [](const Visible& a, const Visible& b) { return a.distance_m < b.distance_m; });
  local.chunks_total = static_cast<int>(chunks_.size());
  local.chunks_drawn = static_cast<int>(visible_.size());
  // Two passes so each VAO is bound once.
  glBindVertexArray(ibeam_.vao);
  for (const Visible& v : visible_) {
    if (v.distance_m >= settings_.ibeam_distance_m) break;  // sorted: the rest are far
    const SteelChunk& c = chunks_[static_cast<size_t>(v.chunk)];
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(c.ibeam_index_count), GL_UNSIGNED_INT,
                   ByteOffset(c.ibeam_first_index * sizeof(uint32_t)));
    local.triangles += c.ibeam_index_count / 3;
    ++local.chunks_ibeam;
  }
  glBindVertexArray(box_.vao);
  for (const Visible& v : visible_) {
    if (v.distance_m < settings_.ibeam_distance_m) continue;
    const SteelChunk& c = chunks_[static_cast<size_t>(v.chunk)];
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(c.box_index_count), GL_UNSIGNED_INT,
                   ByteOffset(c.box_first_index * sizeof(uint32_t)));
    local.triangles += c.box_index_count / 3;
  }

  auto draw_triangles = [&](const GpuMesh& mesh) {
    if (mesh.index_count == 0) return;
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    local.triangles += mesh.index_count / 3;
  };
  auto draw_lines = [&](const GpuMesh& mesh) {
    if (mesh.index_count == 0) return;
    glBindVertexArray(mesh.vao);
    glDrawArrays(GL_LINES, 0, mesh.index_count);
  };

  UploadMesh(&dynamic_, dynamic.triangles, GL_STREAM_DRAW);
  UploadMesh(&highlight_, dynamic.highlight, GL_STREAM_DRAW);
  glBindVertexArray(lines_.vao);
  UploadLines(&lines_, dynamic.lines, GL_STREAM_DRAW);

  draw_triangles(dynamic_);
  draw_triangles(site_);
  if (highlight_.index_count > 0) {
    // Highlights are drawn over the geometry they mark: pulled toward the camera in depth.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
    draw_triangles(highlight_);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  draw_lines(lines_);
  draw_lines(grid_);
  // Ground last among the opaque passes (most of it is hidden behind what stands on it),
  // pushed back in depth so that the grid lines on it win.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 2.0f);
  draw_triangles(ground_);
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Sky where nothing was drawn.
  glUseProgram(sky_program_);
  const Eigen::Matrix4f inverse = view_projection.inverse();
  glUniformMatrix4fv(u_sky_inverse_, 1, GL_FALSE, inverse.data());
  glUniform3f(u_sky_eye_, view.eye_m.x(), view.eye_m.y(), view.eye_m.z());
  glUniform3f(u_sky_zenith_, palette::kSkyZenith.r, palette::kSkyZenith.g, palette::kSkyZenith.b);
  glUniform3f(u_sky_horizon_, horizon.r, horizon.g, horizon.b);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(sky_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glBindVertexArray(0);
  if (stats) *stats = local;
}

}  // namespace rig::render
