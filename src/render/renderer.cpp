#include "sinew/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace sinew {
namespace {

// Instanced ellipsoids: a unit sphere scaled by radii, turned by a quaternion, moved to centre.
const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;     // unit sphere: also its normal
layout(location = 1) in vec3 center;
layout(location = 2) in vec4 rotation;     // quaternion (x, y, z, w)
layout(location = 3) in vec3 radii;
layout(location = 4) in vec3 color;
uniform mat4 view_projection;
out vec3 world_normal;
out vec3 base_color;
vec3 turn(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
void main() {
  vec3 world = center + turn(rotation, radii * position);
  world_normal = turn(rotation, position / radii);  // inverse transpose of the scaling
  base_color = color;
  gl_Position = view_projection * vec4(world, 1.0);
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 world_normal;
in vec3 base_color;
uniform vec3 key_direction;
uniform vec3 fill_direction;
out vec4 frag;
void main() {
  vec3 n = normalize(world_normal);
  float key = max(dot(n, key_direction), 0.0);
  float fill = max(dot(n, fill_direction), 0.0);
  float sky = 0.5 + 0.5 * n.y;  // hemispheric ambient
  vec3 lit = base_color * (0.25 + 0.15 * sky + 0.75 * key + 0.25 * fill);
  frag = vec4(pow(lit, vec3(1.0 / 2.2)), 1.0);
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 view_projection;
out vec3 line_color;
void main() {
  line_color = color;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

const char* kLineFragment = R"(#version 330 core
in vec3 line_color;
out vec4 frag;
void main() { frag = vec4(pow(line_color, vec3(1.0 / 2.2)), 1.0); }
)";

// Soft ground shadows, one blob a shape: a quad on the ground covering the ellipse the shape
// casts along the shadow light, darkening by how deep inside that ellipse a point lies. Blobs
// combine by GL_MIN, so where they overlap the ground is as dark as the darkest, not darker.
const char* kShadowVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;       // the quad, (-1..1)^2
layout(location = 1) in vec2 center;       // of the cast ellipse, ground (x, z)
layout(location = 2) in vec3 inverse_cov;  // (a, b, c) of [[a, b], [b, c]]
layout(location = 3) in vec2 extent;       // quad half-size, ground units
layout(location = 4) in vec2 look;         // softness (edge width / radius), strength
uniform mat4 view_projection;
uniform float ground;
out vec2 offset;
flat out vec3 inv;
flat out vec2 soft_strength;
void main() {
  offset = corner * extent;
  inv = inverse_cov;
  soft_strength = look;
  gl_Position = view_projection * vec4(center.x + offset.x, ground, center.y + offset.y, 1.0);
}
)";

const char* kShadowFragment = R"(#version 330 core
in vec2 offset;
flat in vec3 inv;
flat in vec2 soft_strength;
uniform vec3 ground_color;
out vec4 frag;
void main() {
  float d = sqrt(max(offset.x * (inv.x * offset.x + inv.y * offset.y) +
                     offset.y * (inv.y * offset.x + inv.z * offset.y), 0.0));
  float s = 1.0 - smoothstep(1.0 - soft_strength.x, 1.0 + soft_strength.x, d);
  frag = vec4(pow(ground_color * (1.0 - soft_strength.y * s), vec3(1.0 / 2.2)), 1.0);
}
)";

struct Blob {
  float center[2];
  float inverse_cov[3];
  float extent[2];
  float look[2];
};

struct Instance {
  float center[3];
  float rotation[4];  // x, y, z, w
  float radii[3];
  float color[3];
};

struct LineVertex {
  float position[3];
  float color[3];
};

GLuint compile(GLenum kind, const char* source, std::string& log) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
    log += buf;
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment, std::string& log) {
  const GLuint v = compile(GL_VERTEX_SHADER, vertex, log);
  const GLuint f = compile(GL_FRAGMENT_SHADER, fragment, log);
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetProgramInfoLog(p, sizeof buf, nullptr, buf);
    log += buf;
  }
  return p;
}

// A unit sphere as an indexed triangle list, `rings` by `segments`.
void sphere(int rings, int segments, std::vector<float>& vertices, std::vector<unsigned>& indices) {
  for (int r = 0; r <= rings; ++r) {
    const double theta = kPi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      // The poles lie on local x, the axis along the bone.
      vertices.push_back(static_cast<float>(std::cos(theta)));
      vertices.push_back(static_cast<float>(std::sin(theta) * std::cos(phi)));
      vertices.push_back(static_cast<float>(std::sin(theta) * std::sin(phi)));
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const unsigned a = static_cast<unsigned>(r * (segments + 1) + s), b = a + static_cast<unsigned>(segments + 1);
      indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
}

void set(float* out, const Vec3& v) {
  out[0] = static_cast<float>(v.x), out[1] = static_cast<float>(v.y), out[2] = static_cast<float>(v.z);
}

// Muscle colour from a relaxed tone to a contracted red, by activation.
Vec3 muscle_color(double a) {
  const Vec3 relaxed(0.80, 0.52, 0.46), contracted(0.78, 0.06, 0.05);
  return relaxed + std::clamp(a, 0.0, 1.0) * (contracted - relaxed);
}

// The shadow one ellipsoid casts on the ground y = ground along light (pointing up, towards
// the light), faded and softened the higher it floats; r is the scene's size.
Blob cast_blob(const Vec3& center, const Quat& rotation, const Vec3& radii, const Vec3& light, double ground,
               double r) {
  // Projection along the light onto the ground, as a linear map of (x, y, z) to ground (x, z).
  const double kx = -light.x / light.y, kz = -light.z / light.y;
  const glm::dmat3 rs = glm::mat3_cast(rotation) * glm::dmat3(glm::scale(glm::dmat4(1.0), radii));
  double m[2][3];
  for (int j = 0; j < 3; ++j) {
    m[0][j] = rs[j][0] + kx * rs[j][1];
    m[1][j] = rs[j][2] + kz * rs[j][1];
  }
  const double eps = 1e-6 * r * r;  // keeps a shape seen edge-on from the light invertible
  const double a = m[0][0] * m[0][0] + m[0][1] * m[0][1] + m[0][2] * m[0][2] + eps;
  const double b = m[0][0] * m[1][0] + m[0][1] * m[1][1] + m[0][2] * m[1][2];
  const double c = m[1][0] * m[1][0] + m[1][1] * m[1][1] + m[1][2] * m[1][2] + eps;
  const double det = a * c - b * b;
  // How high the shape's lowest point floats above the ground, in scene sizes.
  const double half_height = std::sqrt(rs[0][1] * rs[0][1] + rs[1][1] * rs[1][1] + rs[2][1] * rs[2][1]);
  const double h = std::clamp((center.y - half_height - ground) / (2 * r), 0.0, 1.0);
  const double soft = 0.3 + 0.4 * h;
  const double lift = center.y - ground;
  Blob blob;
  blob.center[0] = static_cast<float>(center.x + kx * lift);
  blob.center[1] = static_cast<float>(center.z + kz * lift);
  blob.inverse_cov[0] = static_cast<float>(c / det);
  blob.inverse_cov[1] = static_cast<float>(-b / det);
  blob.inverse_cov[2] = static_cast<float>(a / det);
  blob.extent[0] = static_cast<float>(std::sqrt(a) * (1 + soft));
  blob.extent[1] = static_cast<float>(std::sqrt(c) * (1 + soft));
  blob.look[0] = static_cast<float>(soft);
  blob.look[1] = static_cast<float>(0.5 * (1 - h));
  return blob;
}

// The lines to draw: tendons, the caller's guides, and a ground grid (at height ground, spaced for
// a character of radius r) under the character.
void collect_lines(const DrawList& list, const RenderOptions& options, double r, double ground,
                   std::vector<LineVertex>& lines) {
  lines.clear();
  const auto line = [&lines](const Vec3& a, const Vec3& b, const Vec3& c) {
    LineVertex va, vb;
    set(va.position, a), set(va.color, c), set(vb.position, b), set(vb.color, c);
    lines.push_back(va);
    lines.push_back(vb);
  };
  if (options.layers.tendons) {
    for (const DrawSegment& t : list.tendons) line(t.a, t.b, Vec3(0.95, 0.80, 0.20));
  }
  for (const DrawSegment& s : options.guides) line(s.a, s.b, options.guide_color);
  if (options.layers.grid && !list.bounds.empty()) {
    const double step = std::pow(10.0, std::floor(std::log10(r))) / 2;
    const int n = 12;
    const double cx = std::round(list.bounds.center().x / step) * step, cz = std::round(list.bounds.center().z / step) * step;
    for (int i = -n; i <= n; ++i) {
      const Vec3 c = i == 0 ? Vec3(0.55) : Vec3(0.75);
      line(Vec3(cx + i * step, ground, cz - n * step), Vec3(cx + i * step, ground, cz + n * step), c);
      line(Vec3(cx - n * step, ground, cz + i * step), Vec3(cx + n * step, ground, cz + i * step), c);
    }
  }
}

}  // namespace

struct Renderer::Gl {
  GLuint shadow_program = 0, shadow_vao = 0, quad_vbo = 0, blob_vbo = 0;
  std::vector<Blob> blobs;          // reused every frame
  GLuint mesh_program = 0, line_program = 0;
  GLuint mesh_vao = 0, sphere_vbo = 0, sphere_ibo = 0, instance_vbo = 0;
  GLuint line_vao = 0, line_vbo = 0;
  GLsizei sphere_indices = 0;
  std::vector<Instance> instances;  // reused every frame
  std::vector<LineVertex> lines;    // reused every frame

  ~Gl() {
    glDeleteBuffers(1, &quad_vbo);
    glDeleteBuffers(1, &blob_vbo);
    glDeleteVertexArrays(1, &shadow_vao);
    glDeleteProgram(shadow_program);
    glDeleteBuffers(1, &sphere_vbo);
    glDeleteBuffers(1, &sphere_ibo);
    glDeleteBuffers(1, &instance_vbo);
    glDeleteBuffers(1, &line_vbo);
    glDeleteVertexArrays(1, &mesh_vao);
    glDeleteVertexArrays(1, &line_vao);
    glDeleteProgram(mesh_program);
    glDeleteProgram(line_program);
  }
};

Result<std::unique_ptr<Renderer>> Renderer::create() {
  std::unique_ptr<Renderer> r(new Renderer());
  r->gl_ = std::make_unique<Gl>();
  Gl& g = *r->gl_;
  std::string log;
  g.mesh_program = link(kMeshVertex, kMeshFragment, log);
  g.line_program = link(kLineVertex, kLineFragment, log);
  g.shadow_program = link(kShadowVertex, kShadowFragment, log);
  if (!log.empty()) return Diagnostic{"", {}, "the renderer's shaders do not build here: " + log};

  std::vector<float> vertices;
  std::vector<unsigned> indices;
  sphere(16, 24, vertices, indices);
  g.sphere_indices = static_cast<GLsizei>(indices.size());
  glGenVertexArrays(1, &g.mesh_vao);
  glBindVertexArray(g.mesh_vao);
  glGenBuffers(1, &g.sphere_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.sphere_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glGenBuffers(1, &g.sphere_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.sphere_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned)), indices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.instance_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo);
  const GLsizei stride = sizeof(Instance);
  const auto field = [&](GLuint loc, GLint n, std::size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
    glVertexAttribDivisor(loc, 1);
  };
  field(1, 3, offsetof(Instance, center));
  field(2, 4, offsetof(Instance, rotation));
  field(3, 3, offsetof(Instance, radii));
  field(4, 3, offsetof(Instance, color));

  glGenVertexArrays(1, &g.line_vao);
  glBindVertexArray(g.line_vao);
  glGenBuffers(1, &g.line_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.line_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, color)));

  glGenVertexArrays(1, &g.shadow_vao);
  glBindVertexArray(g.shadow_vao);
  const float quad[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glGenBuffers(1, &g.quad_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.quad_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glGenBuffers(1, &g.blob_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.blob_vbo);
  const auto blob_field = [&](GLuint loc, GLint n, std::size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, sizeof(Blob), reinterpret_cast<const void*>(offset));
    glVertexAttribDivisor(loc, 1);
  };
  blob_field(1, 2, offsetof(Blob, center));
  blob_field(2, 3, offsetof(Blob, inverse_cov));
  blob_field(3, 2, offsetof(Blob, extent));
  blob_field(4, 2, offsetof(Blob, look));
  glBindVertexArray(0);
  if (glGetError() != GL_NO_ERROR) return Diagnostic{"", {}, "the renderer's buffers could not be made"};
  return r;
}

Renderer::~Renderer() = default;

void Renderer::draw(const DrawList& list, const OrbitCamera& camera, int width, int height,
                    const RenderOptions& options) {
  Gl& g = *gl_;
  glViewport(0, 0, width, height);
  glClearColor(static_cast<float>(std::pow(options.background.x, 1 / 2.2)),
               static_cast<float>(std::pow(options.background.y, 1 / 2.2)),
               static_cast<float>(std::pow(options.background.z, 1 / 2.2)), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);

  const double r = std::max(list.bounds.radius(), 1e-3);
  const double near_plane = std::max(1e-3, camera.distance - 4 * r), far_plane = camera.distance + 8 * r;
  const glm::dmat4 proj = glm::perspective(camera.fov_y * kDegToRad, double(width) / height, near_plane, far_plane);
  const glm::dmat4 view = glm::lookAt(camera.eye(), camera.target, Vec3(0, 1, 0));
  const glm::mat4 vp(proj * view);
  // The ground is y = 0, or just under the character when it hangs below that (the paper's arm).
  const double ground = list.bounds.empty() ? 0.0 : std::min(0.0, list.bounds.lo.y);

  // Instances: muscles, then bones as thin ellipsoids, then joints as small spheres.
  g.instances.clear();
  const auto push = [&](const Vec3& c, const Quat& q, const Vec3& radii, const Vec3& color) {
    Instance in;
    set(in.center, c);
    in.rotation[0] = float(q.x), in.rotation[1] = float(q.y), in.rotation[2] = float(q.z), in.rotation[3] = float(q.w);
    set(in.radii, radii);
    set(in.color, color);
    g.instances.push_back(in);
  };
  // Bones and joints sized by the skeleton alone, not by whatever else the list holds (a scene's
  // colliders, a thrown ball far away).
  Bounds skeleton;
  for (const DrawSegment& b : list.bones) skeleton.add(b.a), skeleton.add(b.b);
  const double size = skeleton.empty() ? r : std::max(skeleton.radius(), 1e-3);
  const double bone_radius = 0.006 * size, joint_radius = 0.012 * size;
  if (options.layers.muscles) {
    for (const DrawMuscle& m : list.muscles) push(m.shape.center, m.shape.rotation, m.shape.radii, muscle_color(m.activation));
  }
  if (options.layers.bones) {
    for (const DrawSegment& b : list.bones) {
      const Vec3 d = b.b - b.a;
      const double len = glm::length(d);
      if (len <= 0) continue;
      push(0.5 * (b.a + b.b), shortest_arc(Vec3(1, 0, 0), d / len), Vec3(0.5 * len, bone_radius, bone_radius),
           Vec3(0.92, 0.90, 0.84));
    }
  }
  if (options.layers.joints) {
    for (const Vec3& j : list.joints) push(j, Quat(1, 0, 0, 0), Vec3(joint_radius), Vec3(0.25, 0.35, 0.55));
  }
  // Shadows first, on the ground under everything (no depth writes), when seen from above.
  const std::size_t casters = g.instances.size() - (options.layers.joints ? list.joints.size() : 0);
  if (options.layers.shadows && casters > 0 && camera.eye().y > ground) {
    const Vec3 light = glm::normalize(Vec3(0.5, 1.0, 0.2));  // above, towards the key light
    g.blobs.clear();
    for (std::size_t i = 0; i < casters; ++i) {
      const Instance& in = g.instances[i];
      const Blob blob = cast_blob(Vec3(in.center[0], in.center[1], in.center[2]),
                                  Quat(in.rotation[3], in.rotation[0], in.rotation[1], in.rotation[2]),
                                  Vec3(in.radii[0], in.radii[1], in.radii[2]), light, ground, r);
      if (blob.look[1] > 0.04f) g.blobs.push_back(blob);  // fainter ones only cost fill
    }
    glUseProgram(g.shadow_program);
    glUniformMatrix4fv(glGetUniformLocation(g.shadow_program, "view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniform1f(glGetUniformLocation(g.shadow_program, "ground"), static_cast<float>(ground));
    const glm::vec3 bg(options.background);
    glUniform3fv(glGetUniformLocation(g.shadow_program, "ground_color"), 1, glm::value_ptr(bg));
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_MIN);
    glBindVertexArray(g.shadow_vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.blob_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.blobs.size() * sizeof(Blob)), g.blobs.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(g.blobs.size()));
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }
  if (!g.instances.empty()) {
    glUseProgram(g.mesh_program);
    glUniformMatrix4fv(glGetUniformLocation(g.mesh_program, "view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
    const glm::vec3 key = glm::normalize(glm::vec3(0.4f, 0.8f, 0.5f)), fill = glm::normalize(glm::vec3(-0.6f, 0.3f, -0.4f));
    glUniform3fv(glGetUniformLocation(g.mesh_program, "key_direction"), 1, glm::value_ptr(key));
    glUniform3fv(glGetUniformLocation(g.mesh_program, "fill_direction"), 1, glm::value_ptr(fill));
    glBindVertexArray(g.mesh_vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.instances.size() * sizeof(Instance)), g.instances.data(), GL_STREAM_DRAW);
    glDrawElementsInstanced(GL_TRIANGLES, g.sphere_indices, GL_UNSIGNED_INT, nullptr, static_cast<GLsizei>(g.instances.size()));
  }

  // Lines: tendons, the guides and the ground grid.
  collect_lines(list, options, r, ground, g.lines);
  if (!g.lines.empty()) {
    glUseProgram(g.line_program);
    glUniformMatrix4fv(glGetUniformLocation(g.line_program, "view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
    glBindVertexArray(g.line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.line_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.lines.size() * sizeof(LineVertex)), g.lines.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(g.lines.size()));
  }
  glBindVertexArray(0);
}

}  // namespace sinew
