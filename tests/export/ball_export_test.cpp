// Ball joints in the exports (issue 20): a rig whose joints carry bends, swings, twists and cones
// (data/ball_arm.xml) playing a clip that moves every degree of freedom. The BVH's rotation
// channels, composed as Rz·Rx·Ry, give back every joint's rotation relative to its parent in
// every frame, and its hierarchy rebuilds every bone; a rigid joint carries no rotation channels.
// The glTF's rotation channels, read by tinygltf, give back the same rotations.
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "sinew/io/export.hpp"
#include "sinew/io/xml.hpp"

namespace sinew {
namespace {

const std::string kData = SINEW_EXPORT_DATA;

// BVH numbers carry 9 significant digits: each of a joint's three angles (under 1000 degrees, as
// checked) within 5e-7 degrees = 8.7e-9 radians, so its quaternion (half the angles) within
// 3 x 8.7e-9 / 2 = 1.3e-8.
constexpr double kBvhRotationTol = 1.5e-8;
constexpr double kBvhPositionTol = 1e-7;  // world units, over a chain of six 9-digit offsets
// glTF stores single-precision floats: a unit quaternion's components within 1e-6.
constexpr double kGltfRotationTol = 1e-6;

double quat_distance(const Quat& a, const Quat& b) {  // q and -q are one rotation
  return std::min(glm::length(glm::dvec4(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z)),
                  glm::length(glm::dvec4(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z)));
}

// The joint's rotation relative to its parent bone in frame f, as docs/export.md states it (a
// root's, the body rotation times its own), computed from the recording here, not by the writer.
Quat local(const Recording& rec, int f, int b) {
  const Rig& rig = *rec.rig;
  const std::size_t at = static_cast<std::size_t>(f) * rig.bone_count();
  const int p = rig.bone_parent[b];
  return p < 0 ? rec.body.rotation * rec.rotation[at + b] : glm::conjugate(rec.rotation[at + p]) * rec.rotation[at + b];
}

struct Played {
  Recording rec;
  double largest_turn = 0.0;  // radians: the most any joint turned from its parent in any frame
};

Played play(const BodyTransform& body) {
  Result<Skeleton> sk = load_skeleton(kData + "/ball_arm.xml");
  EXPECT_TRUE(sk.ok());
  auto clip = load_clip(kData + "/ball_arm_reach.xml", sk->rig());
  EXPECT_TRUE(clip.ok());
  EXPECT_TRUE(sk->play(clip.value()).ok());
  EXPECT_TRUE(sk->set_body_transform(body).ok());
  Played out{Recording(sk->shared_rig(), 30.0)};
  for (int i = 0; i <= 30; ++i) {
    sk->advance_to(i / 30.0);
    out.rec.add(sk.value());
    for (int b = 1; b < sk->rig().bone_count(); ++b) {
      const Quat q = local_rotation(sk->rig(), sk->state(), b);
      out.largest_turn = std::max(out.largest_turn, 2 * std::acos(std::min(1.0, std::abs(q.w))));
    }
  }
  return out;
}

// A BVH file read back: each joint's name, parent, offset and channel names, and the frames.
struct Bvh {
  std::vector<std::string> name;
  std::vector<int> parent;
  std::vector<Vec3> offset;
  std::vector<std::vector<std::string>> channels;
  std::vector<std::vector<double>> frames;
};

Bvh parse_bvh(const std::string& text) {
  Bvh out;
  std::istringstream in(text);
  std::string word;
  std::vector<int> open;  // the joints whose braces are open
  bool end_site = false;
  while (in >> word && word != "MOTION") {
    if (word == "ROOT" || word == "JOINT") {
      std::string n;
      in >> n;
      out.name.push_back(n);
      out.parent.push_back(open.empty() ? -1 : open.back());
      out.offset.emplace_back(0.0);
      out.channels.emplace_back();
    } else if (word == "End") {
      in >> word;  // Site
      end_site = true;
    } else if (word == "{") {
      if (!end_site) open.push_back(static_cast<int>(out.name.size()) - 1);
    } else if (word == "}") {
      if (end_site) {
        end_site = false;
      } else {
        open.pop_back();
      }
    } else if (word == "OFFSET") {
      Vec3 v;
      in >> v.x >> v.y >> v.z;
      if (!end_site) out.offset.back() = v;
    } else if (word == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int i = 0; i < n; ++i) {
        in >> word;
        out.channels.back().push_back(word);
      }
    }
  }
  int frames = 0;
  double frame_time = 0.0;
  in >> word >> frames >> word >> word >> frame_time;  // Frames: N / Frame Time: T
  std::size_t values = 0;
  for (const auto& c : out.channels) values += c.size();
  for (int f = 0; f < frames; ++f) {
    std::vector<double> row(values);
    for (double& v : row) in >> v;
    out.frames.push_back(row);
  }
  EXPECT_TRUE(static_cast<bool>(in)) << "the BVH has fewer numbers than its channels ask for";
  return out;
}

TEST(BallExport, BvhRotationsRoundTripEveryFrame) {
  const BodyTransform body{Vec3(0.3, 0.1, -0.5), axis_angle(glm::normalize(Vec3(0.2, 1, 0.1)), 0.9), 1.2};
  const Played p = play(body);
  const Recording& rec = p.rec;
  const Rig& rig = *rec.rig;
  EXPECT_GT(p.largest_turn, 1.0);  // the clip turns some joint by more than 57 degrees
  Result<std::string> text = export_bvh(rec);
  ASSERT_TRUE(text.ok());
  const Bvh bvh = parse_bvh(text.value());
  ASSERT_EQ(bvh.name.size(), static_cast<std::size_t>(rig.bone_count()));
  ASSERT_EQ(bvh.frames.size(), static_cast<std::size_t>(rec.frame_count()));
  std::map<std::string, int> bone;
  for (int b = 0; b < rig.bone_count(); ++b) bone[rig.bone_id[b]] = b;
  // Channels per joint: the root's position and rotation, a rotation for each joint with a degree
  // of freedom, none for the rigid head.
  const std::vector<std::string> rot = {"Zrotation", "Xrotation", "Yrotation"};
  std::vector<std::string> six = {"Xposition", "Yposition", "Zposition"};
  six.insert(six.end(), rot.begin(), rot.end());
  for (std::size_t j = 0; j < bvh.name.size(); ++j) {
    const int b = bone.at(bvh.name[j]);
    const auto& want = rig.bone_parent[b] < 0 ? six : rig.bone_dof_count[b] > 0 ? rot : std::vector<std::string>{};
    EXPECT_EQ(bvh.channels[j], want) << bvh.name[j];
    if (bvh.parent[j] >= 0) {
      EXPECT_EQ(rig.bone_id[rig.bone_parent[b]], bvh.name[bvh.parent[j]]);
    }
  }
  EXPECT_TRUE(bvh.channels[bone.at("head")].empty());
  double worst_rotation = 0.0, worst_position = 0.0;
  for (int f = 0; f < rec.frame_count(); ++f) {
    std::size_t at = 0;
    std::vector<Quat> world(bvh.name.size());
    std::vector<Vec3> head(bvh.name.size());
    for (std::size_t j = 0; j < bvh.name.size(); ++j) {
      const int b = bone.at(bvh.name[j]);
      Vec3 position = bvh.offset[j];
      Quat q(1, 0, 0, 0);
      for (const std::string& c : bvh.channels[j]) {
        const double v = bvh.frames[f][at++];
        EXPECT_LT(std::abs(v), 1000.0);
        const char axis = c[0];
        if (c.find("position") != std::string::npos) {
          position[axis - 'X'] = v;
        } else {  // intrinsic, in channel order: R = Rz · Rx · Ry
          q = q * axis_angle(Vec3(axis == 'X', axis == 'Y', axis == 'Z'), v * kDegToRad);
        }
      }
      worst_rotation = std::max(worst_rotation, quat_distance(q, local(rec, f, b)));
      EXPECT_LT(quat_distance(q, local(rec, f, b)), kBvhRotationTol) << bvh.name[j] << " frame " << f;
      const int pj = bvh.parent[j];
      world[j] = pj < 0 ? q : world[pj] * q;
      head[j] = pj < 0 ? position : head[pj] + world[pj] * position;
      const Vec3 want = rec.body.point(rec.start[static_cast<std::size_t>(f) * rig.bone_count() + b]);
      worst_position = std::max(worst_position, glm::length(head[j] - want));
      EXPECT_LT(glm::length(head[j] - want), kBvhPositionTol) << bvh.name[j] << " frame " << f;
    }
    EXPECT_EQ(at, bvh.frames[f].size());
  }
  std::printf("BVH: %d frames, worst rotation %.2e (quaternion), worst joint position %.2e\n", rec.frame_count(),
              worst_rotation, worst_position);
}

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

TEST(BallExport, GltfRotationChannelsCarryEveryDegreeOfFreedom) {
  const Played p = play(BodyTransform{Vec3(0.0), axis_angle(Vec3(0, 1, 0), -0.7), 0.9});
  const Recording& rec = p.rec;
  const Rig& rig = *rec.rig;
  Result<std::string> glb = export_gltf(rec, GltfContainer::glb);
  ASSERT_TRUE(glb.ok());
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const std::string& bytes = glb.value();
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned>(bytes.size())))
      << err;
  ASSERT_EQ(m.animations.size(), 1u);
  std::vector<int> seen(rig.bone_count(), 0);
  double worst = 0.0;
  for (const tinygltf::AnimationChannel& ch : m.animations[0].channels) {
    if (ch.target_path != "rotation" || ch.target_node >= rig.bone_count()) continue;
    const int b = ch.target_node;
    EXPECT_EQ(m.nodes[b].name, rig.bone_id[b]);
    ++seen[b];
    const std::vector<float> q = floats(m, m.animations[0].samplers.at(ch.sampler).output, 4);
    ASSERT_EQ(q.size(), 4u * rec.frame_count());
    for (int f = 0; f < rec.frame_count(); ++f) {
      const Quat got(q[4 * f + 3], q[4 * f], q[4 * f + 1], q[4 * f + 2]);  // glTF: x, y, z, w
      worst = std::max(worst, quat_distance(got, local(rec, f, b)));
      EXPECT_LT(quat_distance(got, local(rec, f, b)), kGltfRotationTol) << rig.bone_id[b] << " frame " << f;
    }
  }
  for (int b = 0; b < rig.bone_count(); ++b) EXPECT_EQ(seen[b], 1) << rig.bone_id[b];
  // sinew's own data: each tendon's kind, each bone's joint and cone.
  const auto& extras = m.extras.Get("sinew");
  const auto& tendons = extras.Get("tendons");
  ASSERT_EQ(static_cast<int>(tendons.ArrayLen()), rig.tendon_count());
  for (int t = 0; t < rig.tendon_count(); ++t) {
    const char* kind = rig.tendon_kind[t] == DofKind::bend ? "bend" : rig.tendon_kind[t] == DofKind::swing ? "swing" : "twist";
    EXPECT_EQ(tendons.Get(t).Get("kind").Get<std::string>(), kind);
  }
  const int upper_arm = rig.bone_index.find("upper_arm");
  const auto& joint = m.nodes[upper_arm].extras.Get("sinew");
  ASSERT_EQ(joint.Get("joint").ArrayLen(), 3u);
  EXPECT_EQ(joint.Get("joint").Get(2).Get<std::string>(), "shoulder_rotation");
  EXPECT_NEAR(joint.Get("cone").GetNumberAsDouble(), 120.0, 1e-9);
  std::printf("glTF: worst rotation %.2e (quaternion)\n", worst);
}

}  // namespace
}  // namespace sinew
