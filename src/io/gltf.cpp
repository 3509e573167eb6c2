// glTF 2.0 writer (docs/export.md): bones as a node hierarchy and a skin, muscles as scaled
// unit spheres under their bones, one sampled animation. The JSON is built with nlohmann-json.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "export_detail.hpp"
#include "sinew/io/json_check.hpp"
#include "sinew/version.hpp"

namespace sinew {
namespace {

using json = nlohmann::ordered_json;

// glTF enumerations (glTF 2.0 specification, section 5).
constexpr int kFloat = 5126, kUnsignedShort = 5123;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The renderer's muscle colours (src/render/renderer.cpp), linear RGB like glTF's base colour.
const Vec3 kRelaxed(0.80, 0.52, 0.46), kContracted(0.78, 0.06, 0.05);

// The unit sphere's tessellation: enough that a bulging muscle looks round.
constexpr int kRings = 16, kSegments = 32;

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) |
                            (i + 1 < bytes.size() ? std::uint32_t{bytes[i + 1]} << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint32_t{bytes[i + 2]} : 0);
    out += digits[(n >> 18) & 63];
    out += digits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

json vec(const Vec3& v) { return {v.x, v.y, v.z}; }
// glTF quaternions are (x, y, z, w).
json quat(const Quat& q) { return {q.x, q.y, q.z, q.w}; }

// The binary buffer, its views and accessors, built together so offsets stay consistent.
class Buffers {
 public:
  // Starts a buffer view; accessors added until the next view() go into it.
  void view(int target = 0) {
    pad();
    json v = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", 0}};
    if (target != 0) v["target"] = target;
    views_.push_back(v);
    view_start_ = bytes_.size();
  }
  // Adds float data of count elements of type ("SCALAR", "VEC3", ...): returns the accessor.
  int floats(const std::vector<float>& data, int components, const char* type, bool min_max) {
    // A value that is not finite in single precision (NaN, or past 3.4e38) is not written.
    for (std::size_t i = 0; i < data.size() && !non_finite_; ++i) {
      if (!std::isfinite(data[i])) non_finite_ = accessors_.size();
    }
    pad();
    json a = {{"bufferView", views_.size() - 1}, {"byteOffset", bytes_.size() - view_start_},
              {"componentType", kFloat}, {"count", data.size() / components}, {"type", type}};
    if (min_max) {
      json lo = json::array(), hi = json::array();
      for (int c = 0; c < components; ++c) {
        float l = std::numeric_limits<float>::infinity(), h = -l;
        for (std::size_t i = c; i < data.size(); i += components) l = std::min(l, data[i]), h = std::max(h, data[i]);
        lo.push_back(l);
        hi.push_back(h);
      }
      a["min"] = lo;
      a["max"] = hi;
    }
    append(data.data(), data.size() * sizeof(float));
    return add(std::move(a));
  }
  int indices(const std::vector<std::uint16_t>& data) {
    json a = {{"bufferView", views_.size() - 1}, {"byteOffset", bytes_.size() - view_start_},
              {"componentType", kUnsignedShort}, {"count", data.size()}, {"type", "SCALAR"}};
    append(data.data(), data.size() * sizeof(std::uint16_t));
    return add(std::move(a));
  }
  // Closes the last view and pads the buffer to 4 bytes, as GLB chunks need.
  std::vector<std::uint8_t>& finish() {
    pad();
    return bytes_;
  }
  // The first accessor holding a value that is not finite in single precision, if any.
  std::optional<std::size_t> non_finite() const { return non_finite_; }
  json& views() { return views_; }
  json& accessors() { return accessors_; }

 private:
  void append(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
    views_.back()["byteLength"] = bytes_.size() - view_start_;
  }
  void pad() { bytes_.resize((bytes_.size() + 3) / 4 * 4, 0); }
  int add(json a) {
    accessors_.push_back(std::move(a));
    return static_cast<int>(accessors_.size()) - 1;
  }

  std::vector<std::uint8_t> bytes_;
  std::size_t view_start_ = 0;
  std::optional<std::size_t> non_finite_;
  json views_ = json::array(), accessors_ = json::array();
};

void push(std::vector<float>& out, const Vec3& v) {
  out.insert(out.end(), {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
}

// Unit quaternion in float, sign chosen to follow prev (so linear interpolation takes the short
// way between samples).
void push(std::vector<float>& out, Quat q, Quat& prev) {
  if (glm::dot(q, prev) < 0) q = -q;
  prev = q;
  const glm::vec4 f = glm::normalize(glm::vec4(static_cast<float>(q.x), static_cast<float>(q.y),
                                               static_cast<float>(q.z), static_cast<float>(q.w)));
  out.insert(out.end(), {f.x, f.y, f.z, f.w});
}

// A unit sphere: positions, which are also the normals, and counter-clockwise triangles. The poles
// lie on +-x, the ends of a muscle's ellipsoid, where the tessellation's seams show least.
void sphere(std::vector<float>& positions, std::vector<std::uint16_t>& indices) {
  for (int i = 0; i <= kRings; ++i) {
    const double th = kPi * i / kRings;
    for (int j = 0; j <= kSegments; ++j) {
      const double ph = 2 * kPi * j / kSegments;
      push(positions, Vec3(std::cos(th), std::sin(th) * std::sin(ph), std::sin(th) * std::cos(ph)));
    }
  }
  const auto at = [](int i, int j) { return static_cast<std::uint16_t>(i * (kSegments + 1) + j); };
  for (int i = 0; i < kRings; ++i) {
    for (int j = 0; j < kSegments; ++j) {
      // Rings 0 and kRings are the poles: one triangle per segment there, not a degenerate quad.
      if (i > 0) indices.insert(indices.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
      if (i + 1 < kRings) indices.insert(indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
    }
  }
}

// The node-local transform of bone b at rest: a root carries the body transform, a child sits at
// its parent's end in its parent's (unrotated) frame.
Vec3 rest_translation(const Recording& rec, int b) {
  const Rig& rig = *rec.rig;
  const int p = rig.bone_parent[b];
  return p < 0 ? detail::root_position(rec, 0, b) : rig.bone_rest_start[b] - rig.bone_rest_start[p];
}

// Bone b's world matrix at rest.
glm::dmat4 rest_world(const Recording& rec, int b) {
  const Rig& rig = *rec.rig;
  if (rig.bone_parent[b] < 0) {
    return glm::translate(glm::dmat4(1.0), detail::root_position(rec, 0, b)) * glm::mat4_cast(rec.body.rotation) *
           glm::scale(glm::dmat4(1.0), Vec3(rec.body.scale));
  }
  return rest_world(rec, rig.bone_parent[b]) * glm::translate(glm::dmat4(1.0), rest_translation(rec, b));
}

double muscle_radius(const Rig& rig, int m, double activation) {
  return rig.muscle_radius[m] * (1.0 + rig.muscle_bulge[m] * activation);
}

// The muscle's centre in its bone's node: the bone's middle, moved half the radius to the
// muscle's side (solver.cpp's muscle_ellipsoid), so it moves as the muscle bulges.
Vec3 muscle_translation(const Rig& rig, int m, double activation) {
  const int b = rig.muscle_bone[m];
  return 0.5 * (rig.bone_rest_end[b] - rig.bone_rest_start[b]) +
         rig.bone_rest_frame[b] * (0.5 * muscle_radius(rig, m, activation) * rig.muscle_side[m]);
}

Vec3 muscle_scale(const Rig& rig, int m, double activation) {
  const double r = muscle_radius(rig, m, activation);
  return Vec3(0.5 * rig.bone_length[rig.muscle_bone[m]], r, r);
}

json sinew_extras(const Recording& rec) {
  const Rig& rig = *rec.rig;
  json tendons = json::array();
  for (int t = 0; t < rig.tendon_count(); ++t) {
    json muscles = json::array();
    for (int i = 0; i < rig.tendon_muscle_count[t]; ++i) {
      muscles.push_back(rig.muscle_id[rig.tendon_muscles[rig.tendon_muscle_start[t] + i]]);
    }
    const DofKind kind = rig.tendon_kind[t];
    // A swing's or twist's "lengths" are turns (rig.hpp), written in degrees like its angles.
    const double unit = kind == DofKind::bend ? 1.0 : kRadToDeg;
    tendons.push_back({{"id", rig.tendon_id[t]},
                       {"kind", kind == DofKind::bend ? "bend" : kind == DofKind::swing ? "swing" : "twist"},
                       {"start", rig.bone_id[rig.tendon_start[t]]},
                       {"end", rig.bone_id[rig.tendon_end[t]]},
                       {"axis", vec(rig.tendon_axis[t])},
                       {"origin", rig.tendon_origin[t]},
                       {"insertion", rig.tendon_insertion[t]},
                       {"rest_angle", rig.tendon_rest_angle[t] * kRadToDeg},
                       {"min_angle", rig.tendon_min_angle[t] * kRadToDeg},
                       {"max_angle", rig.tendon_max_angle[t] * kRadToDeg},
                       {"rest_length", unit * rig.tendon_rest_length[t]},
                       {"min_length", unit * rig.tendon_min_length[t]},
                       {"max_length", unit * rig.tendon_max_length[t]},
                       {"muscles", muscles}});
  }
  const BodyTransform& body = rec.body;
  return {{"skeleton", rig.name},
          {"units", "model units of the skeleton (metres for the bundled models), times the body scale"},
          {"body", {{"translation", vec(body.translation)}, {"rotation", quat(body.rotation)}, {"scale", body.scale}}},
          {"tendons", tendons}};
}

// The one material, the muscles': relaxed colour, the contracted one in its extras.
json muscle_materials() {
  return json::array({{{"name", "muscle"},
                       {"pbrMetallicRoughness",
                        {{"baseColorFactor", {kRelaxed.x, kRelaxed.y, kRelaxed.z, 1.0}},
                         {"metallicFactor", 0.0},
                         {"roughnessFactor", 0.6}}},
                       {"extras", {{"sinew", {{"contracted_color", vec(kContracted)}}}}}}});
}

// The nodes: bones 0..bones-1 (node index = bone index), each root's index added to roots, then
// the muscles, each a child of its bone.
json make_nodes(const Recording& rec, json& roots) {
  const Rig& rig = *rec.rig;
  const int bones = rig.bone_count(), muscles = rig.muscle_count();
  json nodes = json::array();
  for (int b = 0; b < bones; ++b) {
    const int p = rig.bone_parent[b];
    json n = {{"name", rig.bone_id[b]}, {"translation", vec(rest_translation(rec, b))}};
    if (p < 0) {
      n["rotation"] = quat(glm::normalize(rec.body.rotation));
      n["scale"] = vec(Vec3(rec.body.scale));
      roots.push_back(b);
    }
    const int t = rig.bone_tendon[b];
    json joint = json::array();
    for (int k = 0; k < rig.bone_dof_count[b]; ++k) joint.push_back(rig.tendon_id[rig.bone_dofs[rig.bone_dof_start[b] + k]]);
    json cone = nullptr;
    for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
      if (rig.cone_bone[c] == b) cone = rig.cone_angle[c] * kRadToDeg;
    }
    n["extras"] = {{"sinew", {{"kind", "bone"},
                              {"length", rig.bone_length[b]},
                              {"tail", vec(rig.bone_rest_end[b] - rig.bone_rest_start[b])},
                              {"tendon", t < 0 ? json(nullptr) : json(rig.tendon_id[t])},
                              {"joint", joint},
                              {"cone", cone}}}};
    nodes.push_back(std::move(n));
  }
  for (int m = 0; m < muscles; ++m) {
    const int b = rig.muscle_bone[m];
    json n = {{"name", rig.muscle_id[m]},
              {"mesh", 0},
              {"translation", vec(muscle_translation(rig, m, 0.0))},
              {"rotation", quat(glm::normalize(rig.bone_rest_frame[b]))},
              {"scale", vec(muscle_scale(rig, m, 0.0))}};
    n["extras"] = {{"sinew", {{"kind", "muscle"},
                              {"bone", rig.bone_id[b]},
                              {"tendon", rig.tendon_id[rig.muscle_tendon[m]]},
                              {"action", rig.muscle_sign[m] > 0 ? "flex" : "extend"},
                              {"radius", rig.muscle_radius[m]},
                              {"bulge", rig.muscle_bulge[m]},
                              {"activation_time", rig.muscle_activation_time[m]},
                              {"deactivation_time", rig.muscle_deactivation_time[m]}}}};
    nodes.push_back(std::move(n));
  }
  for (int b = 0; b < bones; ++b) {
    json children = json::array();
    for (int c = b + 1; c < bones; ++c) {
      if (rig.bone_parent[c] == b) children.push_back(c);
    }
    for (int m = 0; m < muscles; ++m) {
      if (rig.muscle_bone[m] == b) children.push_back(bones + m);
    }
    if (!children.empty()) nodes[b]["children"] = children;
  }
  return nodes;
}

// GLB (glTF 2.0 specification, section 4.4): a 12-byte header, a JSON chunk padded with spaces
// and a BIN chunk padded with zeros, each chunk 4-byte aligned.
Result<std::string> pack_glb(std::string text, const std::vector<std::uint8_t>& bytes) {
  text.resize((text.size() + 3) / 4 * 4, ' ');
  std::string glb;
  const auto u32 = [&glb](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) glb += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  const std::size_t total = 12 + 8 + text.size() + 8 + bytes.size();
  if (total > 0xFFFFFFFFu) return Diagnostic{"", {}, "too large for a .glb (over 4 GiB): export fewer frames"};
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(total));
  u32(static_cast<std::uint32_t>(text.size()));
  u32(0x4E4F534A);  // "JSON"
  glb += text;
  u32(static_cast<std::uint32_t>(bytes.size()));
  u32(0x004E4942);  // "BIN\0"
  glb.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return glb;
}

// No number that is not finite is written (sinew/io/json_check.hpp): the export fails instead,
// before any bytes.
Status all_finite(const Buffers& buf, const json& root) {
  if (const std::optional<std::size_t> bad = buf.non_finite()) {
    return Diagnostic{"", {}, "internal error (please report): glTF accessor " + std::to_string(*bad) +
                                  " holds a value that is not finite in single precision; nothing was written"};
  }
  if (const std::optional<std::string> at = first_non_finite(root)) {
    return Diagnostic{"", {}, "internal error (please report): the glTF JSON holds a non-finite number at "
                              "JSON pointer '" + *at + "'; nothing was written"};
  }
  return {};
}

}  // namespace

Result<std::string> export_gltf(const Recording& rec, GltfContainer container) {
  const Rig& rig = *rec.rig;
  const int bones = rig.bone_count(), muscles = rig.muscle_count(), frames = rec.frame_count();
  if (frames < 1) return Diagnostic{"", {}, "nothing to export: the recording has no frames"};
  if (bones + muscles > 65535 || frames > 10'000'000) {
    return Diagnostic{"", {}, "too large to export as glTF: at most 65535 bones and muscles, 1e7 frames"};
  }
  Buffers buf;
  json root;
  root["asset"] = {{"version", "2.0"}, {"generator", "sinew " SINEW_VERSION_STRING}};
  root["extras"] = {{"sinew", sinew_extras(rec)}};

  // The shared unit sphere.
  std::vector<float> positions;
  std::vector<std::uint16_t> indices;
  sphere(positions, indices);
  buf.view(kArrayBuffer);
  const int position_acc = buf.floats(positions, 3, "VEC3", true);
  buf.view(kArrayBuffer);
  const int normal_acc = buf.floats(positions, 3, "VEC3", false);
  buf.view(kElementArrayBuffer);
  const int index_acc = buf.indices(indices);
  root["materials"] = muscle_materials();
  root["meshes"] = json::array({{{"name", "muscle_ellipsoid"},
                                 {"primitives", json::array({{{"attributes", {{"POSITION", position_acc}, {"NORMAL", normal_acc}}},
                                                              {"indices", index_acc},
                                                              {"material", 0}}})}}});

  json roots = json::array();
  json nodes = make_nodes(rec, roots);

  // The skin makes the bones an armature in tools that import one (Blender); the inverse bind
  // matrices are the rest pose's.
  buf.view();
  std::vector<float> ibm;
  for (int b = 0; b < bones; ++b) {
    const glm::dmat4 inv = glm::inverse(rest_world(rec, b));
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) ibm.push_back(static_cast<float>(inv[c][r]));
    }
  }
  const int ibm_acc = buf.floats(ibm, 16, "MAT4", false);
  json joints = json::array();
  for (int b = 0; b < bones; ++b) joints.push_back(b);
  json skin = {{"name", rig.name}, {"joints", joints}, {"inverseBindMatrices", ibm_acc}};
  if (roots.size() == 1) skin["skeleton"] = roots[0];
  root["skins"] = json::array({skin});

  // The animation: one shared time input, then one output accessor per channel.
  buf.view();
  std::vector<float> times;
  for (int f = 0; f < frames; ++f) times.push_back(static_cast<float>(rec.time[f] - rec.time[0]));
  for (int f = 1; f < frames; ++f) {
    if (!(times[f] > times[f - 1])) {
      return Diagnostic{"", {}, "frame times too close for float precision: lower --fps or --start"};
    }
  }
  const int time_acc = buf.floats(times, 1, "SCALAR", true);
  json samplers = json::array(), channels = json::array();
  const auto channel = [&](int node, const char* path, int output) {
    samplers.push_back({{"input", time_acc}, {"interpolation", "LINEAR"}, {"output", output}});
    channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  };
  for (int b = 0; b < bones; ++b) {
    std::vector<float> out;
    Quat prev(1, 0, 0, 0);
    for (int f = 0; f < frames; ++f) push(out, detail::local_rotation(rec, f, b), prev);
    channel(b, "rotation", buf.floats(out, 4, "VEC4", false));
    if (rig.bone_parent[b] < 0) {
      std::vector<float> tr;
      for (int f = 0; f < frames; ++f) push(tr, detail::root_position(rec, f, b));
      channel(b, "translation", buf.floats(tr, 3, "VEC3", false));
    } else if (detail::joint_moves(rec, b)) {
      std::vector<float> tr;
      for (int f = 0; f < frames; ++f) push(tr, detail::joint_offset(rec, f, b));
      channel(b, "translation", buf.floats(tr, 3, "VEC3", false));
    }
  }
  json activation = json::object();
  for (int m = 0; m < muscles; ++m) {
    std::vector<float> out, moved;
    json a = json::array();
    for (int f = 0; f < frames; ++f) {
      const double act = rec.activation[static_cast<std::size_t>(f) * muscles + m];
      push(out, muscle_scale(rig, m, act));
      push(moved, muscle_translation(rig, m, act));
      a.push_back(act);
    }
    activation[rig.muscle_id[m]] = std::move(a);
    channel(bones + m, "scale", buf.floats(out, 3, "VEC3", false));
    channel(bones + m, "translation", buf.floats(moved, 3, "VEC3", false));
  }
  root["animations"] = json::array(
      {{{"name", rec.clip.empty() ? std::string("pose") : rec.clip},
        {"channels", channels},
        {"samplers", samplers},
        {"extras", {{"sinew", {{"fps", rec.fps},
                               {"start", rec.time.front()},
                               {"end", rec.time.back()},
                               {"activation", activation}}}}}}});

  root["nodes"] = std::move(nodes);
  root["scenes"] = json::array({{{"name", rig.name}, {"nodes", roots}}});
  root["scene"] = 0;

  const std::vector<std::uint8_t>& bytes = buf.finish();
  root["buffers"] = json::array({{{"byteLength", bytes.size()}}});
  if (container == GltfContainer::gltf) {
    root["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bytes);
  }
  root["bufferViews"] = std::move(buf.views());
  root["accessors"] = std::move(buf.accessors());
  if (Status finite = all_finite(buf, root); !finite) return finite.errors();
  // IDs are UTF-8 by the readers' checks; replace rather than throw should one slip by.
  std::string text = root.dump(container == GltfContainer::gltf ? 1 : -1, ' ', false,
                               json::error_handler_t::replace);
  if (container == GltfContainer::gltf) return text + "\n";

  return pack_glb(std::move(text), bytes);
}

}  // namespace sinew
