// The glTF export read back by an independent reader (tinygltf): composing its node transforms
// and animation gives the skeleton's own bone end points and muscle ellipsoids.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "sinew/io/export.hpp"
#include "sinew/io/xml.hpp"
#include "sinew/version.hpp"

namespace sinew {
namespace {

constexpr double kTol = 1e-4;  // world units: float storage of metre-scale values

struct Case {
  const char* model;
  const char* clip;  // "" for a pose held by --set-like commands
  double start, end, fps;
};

// What the skeleton itself says at each frame, to compare with what the reader rebuilds.
struct Truth {
  std::vector<std::vector<BoneSegment>> bones;
  std::vector<std::vector<Ellipsoid>> muscles;
};

Recording record(const Case& c, const BodyTransform& body, Truth& truth) {
  Result<Skeleton> loaded = load_skeleton(std::string(SINEW_MODELS_DIR) + "/" + c.model);
  EXPECT_TRUE(loaded.ok());
  Skeleton sk = std::move(loaded).value();
  EXPECT_TRUE(sk.set_body_transform(body).ok());
  if (*c.clip != '\0') {
    Result<std::shared_ptr<const Clip>> clip = load_clip(std::string(SINEW_MODELS_DIR) + "/clips/" + c.clip, sk.rig());
    EXPECT_TRUE(clip.ok());
    EXPECT_TRUE(sk.play(clip.value()).ok());
  } else {
    EXPECT_TRUE(sk.contract(0, 1.0).ok());  // the first muscle pulls, so the pose differs from rest
  }
  Recording rec(sk.shared_rig(), c.fps);
  const int frames = static_cast<int>(std::floor((c.end - c.start) * c.fps + 1e-9)) + 1;
  for (int i = 0; i < frames; ++i) {
    sk.advance_to(c.start + i / c.fps);
    rec.add(sk);
    truth.bones.emplace_back(sk.bones().begin(), sk.bones().end());
    truth.muscles.emplace_back(sk.muscles().begin(), sk.muscles().end());
  }
  return rec;
}

// Reads count elements of n floats from an accessor.
std::vector<float> floats(const tinygltf::Model& m, int accessor, int n) {
  const tinygltf::Accessor& a = m.accessors.at(accessor);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const std::size_t stride = v.byteStride != 0 ? v.byteStride : n * sizeof(float);
  const unsigned char* base = m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset;
  std::vector<float> out(a.count * n);
  for (std::size_t i = 0; i < a.count; ++i) std::memcpy(&out[i * n], base + i * stride, n * sizeof(float));
  return out;
}

// Node-local TRS with the animation sampled at key k (the export's keys are its frames).
struct Trs {
  Vec3 t{0.0}, s{1.0};
  Quat r{1, 0, 0, 0};
  glm::dmat4 matrix() const {
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  }
};

std::vector<glm::dmat4> world_at(const tinygltf::Model& m, int k) {
  std::vector<Trs> local(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const tinygltf::Node& n = m.nodes[i];
    EXPECT_TRUE(n.matrix.empty());
    if (!n.translation.empty()) local[i].t = Vec3(n.translation[0], n.translation[1], n.translation[2]);
    if (!n.scale.empty()) local[i].s = Vec3(n.scale[0], n.scale[1], n.scale[2]);
    if (!n.rotation.empty()) local[i].r = Quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
  }
  EXPECT_EQ(m.animations.size(), 1u);
  for (const tinygltf::AnimationChannel& ch : m.animations[0].channels) {
    const tinygltf::AnimationSampler& s = m.animations[0].samplers.at(ch.sampler);
    EXPECT_EQ(s.interpolation, "LINEAR");
    Trs& l = local.at(ch.target_node);
    if (ch.target_path == "rotation") {
      const std::vector<float> q = floats(m, s.output, 4);
      l.r = Quat(q[4 * k + 3], q[4 * k], q[4 * k + 1], q[4 * k + 2]);
    } else {
      const std::vector<float> v = floats(m, s.output, 3);
      (ch.target_path == "translation" ? l.t : l.s) = Vec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
    }
  }
  // Walk the scene from its roots, so the reader's hierarchy (not the rig's) composes.
  std::vector<glm::dmat4> world(m.nodes.size(), glm::dmat4(0.0));
  std::vector<std::pair<int, glm::dmat4>> stack;
  for (int r : m.scenes.at(m.defaultScene).nodes) stack.emplace_back(r, glm::dmat4(1.0));
  while (!stack.empty()) {
    const auto [n, parent] = stack.back();
    stack.pop_back();
    world[n] = parent * local[n].matrix();
    for (int c : m.nodes[n].children) stack.emplace_back(c, world[n]);
  }
  return world;
}

Vec3 apply(const glm::dmat4& m, const Vec3& p) { return Vec3(m * glm::dvec4(p, 1.0)); }

void expect_near(const Vec3& a, const Vec3& b, const std::string& what) {
  EXPECT_LT(glm::length(a - b), kTol) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                      << b.x << ", " << b.y << ", " << b.z << ")";
}

void check(const Case& c, const BodyTransform& body, GltfContainer container) {
  SCOPED_TRACE(std::string(c.model) + " " + c.clip + (container == GltfContainer::glb ? " glb" : " gltf"));
  Truth truth;
  const Recording rec = record(c, body, truth);
  const Rig& rig = *rec.rig;
  Result<std::string> bytes = export_gltf(rec, container);
  ASSERT_TRUE(bytes.ok());
  tinygltf::TinyGLTF reader;
  tinygltf::Model m;
  std::string err, warn;
  const std::string& b = bytes.value();
  const bool ok = container == GltfContainer::glb
                      ? reader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(b.data()),
                                                    static_cast<unsigned>(b.size()))
                      : reader.LoadASCIIFromString(&m, &err, &warn, b.data(), static_cast<unsigned>(b.size()), "");
  ASSERT_TRUE(ok) << err;
  EXPECT_EQ(err, "");
  EXPECT_EQ(warn, "");
  EXPECT_EQ(m.asset.generator, "sinew " SINEW_VERSION_STRING);  // the one version
  ASSERT_EQ(m.nodes.size(), static_cast<std::size_t>(rig.bone_count() + rig.muscle_count()));
  // Names are IDs; find nodes by name, not by the exporter's order.
  const auto node = [&](const std::string& name) {
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      if (m.nodes[i].name == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no node named " << name;
    return 0;
  };
  const int frames = rec.frame_count();
  for (int k : {0, frames / 3, (2 * frames) / 3, frames - 1}) {
    const std::vector<glm::dmat4> world = world_at(m, k);
    for (int bone = 0; bone < rig.bone_count(); ++bone) {
      const tinygltf::Node& n = m.nodes[node(rig.bone_id[bone])];
      const tinygltf::Value& tail = n.extras.Get("sinew").Get("tail");
      const Vec3 local_end(tail.Get(0).GetNumberAsDouble(), tail.Get(1).GetNumberAsDouble(), tail.Get(2).GetNumberAsDouble());
      const glm::dmat4& w = world[node(rig.bone_id[bone])];
      expect_near(apply(w, Vec3(0.0)), truth.bones[k][bone].start, rig.bone_id[bone] + " start, frame " + std::to_string(k));
      expect_near(apply(w, local_end), truth.bones[k][bone].end, rig.bone_id[bone] + " end, frame " + std::to_string(k));
    }
    for (int mu = 0; mu < rig.muscle_count(); ++mu) {
      const Ellipsoid& e = truth.muscles[k][mu];
      const glm::dmat4& w = world[node(rig.muscle_id[mu])];
      EXPECT_EQ(m.nodes[node(rig.muscle_id[mu])].mesh, 0);
      expect_near(apply(w, Vec3(0.0)), e.center, rig.muscle_id[mu] + " centre");
      // The unit sphere's axes map to the ellipsoid's semi-axes.
      for (int i = 0; i < 3; ++i) {
        Vec3 unit(0.0);
        unit[i] = 1.0;
        Vec3 semi(0.0);
        semi[i] = e.radii[i];
        expect_near(apply(w, unit) - apply(w, Vec3(0.0)), e.rotation * semi, rig.muscle_id[mu] + " axis " + std::to_string(i));
        EXPECT_NEAR(glm::length(Vec3(w[i])), e.radii[i], kTol) << rig.muscle_id[mu] << " radius " << i;
      }
    }
  }
  // The shared sphere: positions on the unit sphere, normals equal to them.
  ASSERT_EQ(m.meshes.size(), 1u);
  const tinygltf::Primitive& p = m.meshes[0].primitives.at(0);
  const std::vector<float> pos = floats(m, p.attributes.at("POSITION"), 3);
  const std::vector<float> nor = floats(m, p.attributes.at("NORMAL"), 3);
  ASSERT_EQ(pos.size(), nor.size());
  for (std::size_t i = 0; i < pos.size(); i += 3) {
    EXPECT_NEAR(std::hypot(pos[i], pos[i + 1], pos[i + 2]), 1.0, 1e-6);
    EXPECT_EQ(pos[i], nor[i]);
  }
}

Quat tilted() { return axis_angle(glm::normalize(Vec3(1, 2, -0.5)), 0.7); }

TEST(GltfExport, HumanWaveReadBackByTinygltf) {
  const Case c{"human.xml", "wave.xml", 0.0, 2.0, 30.0};
  check(c, BodyTransform{}, GltfContainer::glb);
  check(c, BodyTransform{Vec3(1.5, -0.25, 3.0), tilted(), 1.7}, GltfContainer::gltf);
}

TEST(GltfExport, DogWalkFromLaterStart) {
  const Case c{"dog.xml", "dog_walk.xml", 0.4, 1.6, 24.0};
  check(c, BodyTransform{Vec3(0.0, 0.0, -2.0), tilted(), 0.5}, GltfContainer::glb);
  check(c, BodyTransform{}, GltfContainer::gltf);
}

TEST(GltfExport, ArmContracted) {
  const Case c{"arm.xml", "", 0.0, 0.5, 60.0};
  check(c, BodyTransform{}, GltfContainer::glb);
  check(c, BodyTransform{Vec3(0.1, 0.2, 0.3), tilted(), 2.0}, GltfContainer::gltf);
}

TEST(GltfExport, EmptyRecordingIsAnError) {
  Result<std::shared_ptr<const Rig>> rig = compile_skeleton_xml(
      R"(<skeleton name="one" version="1"><bone id="b" start="0 0 0" end="1 0 0"/></skeleton>)", "<test>");
  ASSERT_TRUE(rig.ok());
  const Recording rec(rig.value(), 30.0);
  EXPECT_FALSE(export_gltf(rec, GltfContainer::glb).ok());
  EXPECT_FALSE(export_bvh(rec).ok());
}

TEST(BvhExport, SeveralRootsAreRefused) {
  Result<Skeleton> sk = parse_skeleton(R"(<skeleton name="two" version="1">
    <bone id="a" start="0 0 0" end="1 0 0"/><bone id="b" start="0 1 0" end="1 1 0"/></skeleton>)");
  ASSERT_TRUE(sk.ok());
  Recording rec(sk->shared_rig(), 30.0);
  rec.add(sk.value());
  Result<std::string> bvh = export_bvh(rec);
  ASSERT_FALSE(bvh.ok());
  EXPECT_NE(bvh.errors().front().message.find("2 root bones"), std::string::npos);
  EXPECT_TRUE(export_gltf(rec, GltfContainer::glb).ok());  // glTF takes several roots
}

// The CLI, run as a user runs it: what it prints to standard output, and whether it exited 0.
bool run(const std::string& args, std::string* out = nullptr) {
  std::FILE* p = ::popen((std::string(SINEW_EXE) + " " + args).c_str(), "r");
  if (p == nullptr) return false;
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  if (out != nullptr) *out = std::move(text);
  return ::pclose(p) == 0;
}

// A scene exported by `sinew export SCENE.xml` and read back by tinygltf gives, at each sampled
// frame, the bone end points and muscle ellipsoids that `sinew simulate SCENE.xml --time T`
// prints for that frame's time: the root flies and turns, and joints give a little.
void check_scene(const std::string& scene, const std::string& character, double fps, double end,
                 GltfContainer container) {
  SCOPED_TRACE(scene + " " + character + (container == GltfContainer::glb ? " glb" : " gltf"));
  const std::string path = std::string(SINEW_MODELS_DIR) + "/scenes/" + scene + ".xml";
  const std::string out = testing::TempDir() + "/scene_" + scene + (container == GltfContainer::glb ? ".glb" : ".gltf");
  char range[96];
  std::snprintf(range, sizeof range, " --fps %.17g --end %.17g", fps, end);
  ASSERT_TRUE(run("export " + path + " --character " + character + range + " -o " + out));
  std::ifstream in(out, std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  tinygltf::TinyGLTF reader;
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = container == GltfContainer::glb
                      ? reader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(b.data()),
                                                    static_cast<unsigned>(b.size()))
                      : reader.LoadASCIIFromString(&m, &err, &warn, b.data(), static_cast<unsigned>(b.size()), "");
  ASSERT_TRUE(ok) << err;
  EXPECT_EQ(warn, "");
  const auto node = [&](const std::string& name) {
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      if (m.nodes[i].name == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no node named " << name;
    return 0;
  };
  const int frames = static_cast<int>(m.accessors.at(m.animations.at(0).samplers.at(0).input).count);
  ASSERT_GT(frames, 10);
  double moved = 0.0;
  Vec3 first(0.0);
  // The frame at 0.1 s too: the ragdoll has just been let go and its joints give most (0.4 mm
  // in the cliff, past the tolerance: without the joints' translation channels it fails).
  for (int k : {0, static_cast<int>(std::lround(0.1 * fps)), frames / 3, (2 * frames) / 3, frames - 1}) {
    char t[32];
    std::snprintf(t, sizeof t, "%.17g", k / fps);
    std::string text;
    ASSERT_TRUE(run("simulate " + path + " --time " + t, &text));
    const nlohmann::json state = nlohmann::json::parse(text);
    const nlohmann::json* ch = nullptr;
    for (const nlohmann::json& c : state["characters"]) {
      if (c["id"] == character) ch = &c;
    }
    ASSERT_NE(ch, nullptr);
    const auto v3 = [](const nlohmann::json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); };
    const std::vector<glm::dmat4> world = world_at(m, k);
    for (const nlohmann::json& bone : (*ch)["bones"]) {
      const std::string id = bone["id"];
      const int n = node(id);
      const tinygltf::Value& tail = m.nodes[n].extras.Get("sinew").Get("tail");
      const Vec3 local_end(tail.Get(0).GetNumberAsDouble(), tail.Get(1).GetNumberAsDouble(), tail.Get(2).GetNumberAsDouble());
      expect_near(apply(world[n], Vec3(0.0)), v3(bone["start"]), id + " start at " + t + " s");
      expect_near(apply(world[n], local_end), v3(bone["end"]), id + " end at " + t + " s");
    }
    const Vec3 root = v3((*ch)["bones"][0]["start"]);
    if (k == 0) first = root;
    moved = std::max(moved, glm::length(root - first));
    for (const nlohmann::json& mu : (*ch)["muscles"]) {
      const std::string id = mu["id"];
      const glm::dmat4& w = world[node(id)];
      expect_near(apply(w, Vec3(0.0)), v3(mu["center"]), id + " centre at " + t + " s");
      const Vec3 radii = v3(mu["radii"]);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::length(Vec3(w[i])), radii[i], kTol) << id << " radius " << i;
    }
  }
  // The character must really move, or matching end points would prove little.
  EXPECT_GT(moved, 0.2) << "the root moved only " << moved;
}

// Each simulated second costs seconds under the sanitizers: short ranges, one file a test.
TEST(GltfExport, CliffSceneGlbMatchesSimulate) { check_scene("cliff", "victim", 30.0, 1.5, GltfContainer::glb); }
TEST(GltfExport, CliffSceneGltfMatchesSimulate) { check_scene("cliff", "victim", 24.0, 1.25, GltfContainer::gltf); }
TEST(GltfExport, StairsSceneMatchesSimulate) { check_scene("stairs", "faller", 25.0, 1.5, GltfContainer::glb); }

}  // namespace
}  // namespace sinew
