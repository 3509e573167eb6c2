// sinew pose MODEL.xml ...: runs the update loop and prints the pose as JSON.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "json_out.hpp"
#include "posing.hpp"
#include "sinew/core/skeleton.hpp"
#include "sinew/io/text.hpp"
#include "sinew/io/xml.hpp"

namespace sinew::cli {
namespace {

nlohmann::ordered_json vec(const Vec3& v) { return {v.x, v.y, v.z}; }

nlohmann::ordered_json pose_json(const Skeleton& sk) {
  const Rig& rig = sk.rig();
  const double s = sk.body_transform().scale;
  nlohmann::ordered_json out;
  out["skeleton"] = rig.name;
  nlohmann::ordered_json& bones = out["bones"] = nlohmann::ordered_json::array();
  for (int b = 0; b < rig.bone_count(); ++b) {
    const BoneSegment& seg = sk.bones()[b];
    const int p = rig.bone_parent[b];
    bones.push_back({{"id", rig.bone_id[b]},
                     {"parent", p < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(rig.bone_id[p])},
                     {"start", vec(seg.start)},
                     {"end", vec(seg.end)},
                     {"length", s * rig.bone_length[b]},
                     {"rotation", quat_json(json_bone_rotation(rig, sk.state(), sk.body_transform(), b))}});
  }
  nlohmann::ordered_json& tendons = out["tendons"] = nlohmann::ordered_json::array();
  for (int t = 0; t < rig.tendon_count(); ++t) tendons.push_back(tendon_json(rig, sk.state(), s, t));
  nlohmann::ordered_json& muscles = out["muscles"] = nlohmann::ordered_json::array();
  for (int m = 0; m < rig.muscle_count(); ++m) {
    const Ellipsoid& e = sk.muscles()[m];
    muscles.push_back({{"id", rig.muscle_id[m]},
                       {"bone", rig.bone_id[rig.muscle_bone[m]]},
                       {"contraction", sk.state().command[m]},
                       {"activation", sk.state().activation[m]},
                       {"center", vec(e.center)},
                       {"rotation", quat_json(e.rotation)},
                       {"radii", vec(e.radii)}});
  }
  return out;
}

// Prints an object whose members are scalars or arrays of objects, one array element a line:
// valid JSON that stays readable for skeletons with many bones.
std::string json_table(const nlohmann::ordered_json& j) {
  // Text is valid UTF-8 by the readers' checks; replace rather than throw should one slip by.
  auto dump = [](const nlohmann::ordered_json& v) {
    return v.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  };
  std::ostringstream os;
  os << "{";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    os << (first ? "" : ",") << "\n " << dump(key) << ": ";
    first = false;
    if (!value.is_array() || value.empty()) {
      os << dump(value);
      continue;
    }
    os << "[";
    for (std::size_t i = 0; i < value.size(); ++i) os << (i ? ",\n  " : "\n  ") << dump(value[i]);
    os << "\n ]";
  }
  os << "\n}\n";
  return os.str();
}

int run_pose(const PoseArgs& a) {
  const Skeleton sk = posed_skeleton(a);
  // Built whole before any of it is written, so a failure leaves no half-written JSON.
  const nlohmann::ordered_json pose = pose_json(sk);
  require_finite(pose, "the pose");
  const std::string json = json_table(pose);
  std::cout << json;
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("cannot write the pose to standard output");
  return kExitOk;
}

}  // namespace

Runner add_pose(CLI::App& app) {
  auto a = std::make_shared<PoseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pose",
      "Run the update loop and print the pose as JSON (world space; lengths in world units, "
      "angles in degrees; each bone's rotation relative to its parent, and each muscle's, as a "
      "quaternion [w, x, y, z]; each tendon's kind: bend, swing or twist). With --animation the clip plays from 0 to --time at --fps updates a "
      "second and the last update samples the clip at --time; otherwise --steps updates of --dt "
      "seconds run.");
  add_pose_options(cmd, *a);
  return [a] { return run_pose(*a); };
}

}  // namespace sinew::cli
