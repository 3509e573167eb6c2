// BVH writer (docs/export.md). Each bone becomes a joint at its start point; its rotation
// channels turn what hangs below it (its own segment, its children). A leaf bone's end is an
// End Site. The body transform is folded in: scale into the offsets, the rest into the root.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <glm/mat3x3.hpp>

#include "export_detail.hpp"

namespace sinew {
namespace {

// Intrinsic Z, then X, then Y: R = Rz(z) Rx(x) Ry(y), the channel order written below (the
// order of the CMU and most motion-capture files). Radians, as (z, x, y).
Vec3 euler_zxy(const Quat& q) {
  const glm::dmat3 m = glm::mat3_cast(q);  // m[column][row]
  const double sx = std::clamp(m[1][2], -1.0, 1.0);
  const double x = std::asin(sx);
  if (std::abs(sx) < 1.0 - 1e-12) return Vec3(std::atan2(-m[1][0], m[1][1]), x, std::atan2(-m[0][2], m[2][2]));
  // Gimbal lock (x = +-90 degrees): only z +- y is defined; put it all in z.
  return Vec3(std::atan2(m[0][1], m[0][0]), x, 0.0);
}

// Degrees, moved by whole turns to lie nearest the previous frame's, so curves do not jump.
double unwrap(double degrees, double prev) {
  return degrees - 360.0 * std::round((degrees - prev) / 360.0);
}

// Of the two ZXY angle triples of one rotation, (z, x, y) and (z + 180, 180 - x, y + 180), the
// one nearest the previous frame's (after unwrapping), degrees: a hinge bending past 90 degrees
// about x keeps a smooth x curve instead of flipping z and y by 180.
Vec3 nearest_euler(const Vec3& e, const Vec3& prev) {
  const Vec3 flipped(e.x + 180.0, 180.0 - e.y, e.z + 180.0);
  Vec3 best(0.0);
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Vec3& c : {e, flipped}) {
    const Vec3 u(unwrap(c.x, prev.x), unwrap(c.y, prev.y), unwrap(c.z, prev.z));
    const double d = glm::length(u - prev);
    if (d < best_distance) best = u, best_distance = d;
  }
  return best;
}

void offset(std::string& out, const std::string& indent, const Vec3& v) {
  char line[160];
  std::snprintf(line, sizeof line, "%sOFFSET %.9g %.9g %.9g\n", indent.c_str(), v.x, v.y, v.z);
  out += line;
}

// Whether bone b's rotation channels are written: the root's and every joint's with a degree of
// freedom always; a rigid joint's (no degree of freedom) only when it turns off the rest pose in
// some frame (by more than 1e-9 radians: a ragdoll's may), else it has none (CHANNELS 0).
bool joint_rotates(const Recording& rec, int b) {
  const Rig& rig = *rec.rig;
  if (rig.bone_parent[b] < 0 || rig.bone_dof_count[b] > 0) return true;
  for (int f = 0; f < rec.frame_count(); ++f) {
    const Quat q = detail::local_rotation(rec, f, b);
    if (glm::length(Vec3(q.x, q.y, q.z)) > 0.5e-9) return true;
  }
  return false;
}

// moves: (bones) whether the joint's position is keyed (the root always; a child whose joint
// gave in physics, see detail::joint_moves); rotates: whether its rotation is (joint_rotates).
void hierarchy(const Recording& rec, const std::vector<char>& moves, const std::vector<char>& rotates, int b,
               int depth, std::string& out) {
  const Rig& rig = *rec.rig;
  const std::string in(2 * depth, ' ');
  const int p = rig.bone_parent[b];
  out += in + (p < 0 ? "ROOT " : "JOINT ") + rig.bone_id[b] + "\n" + in + "{\n";
  // The root's position is all in its channels (OFFSET 0), which readers agree on whether they
  // add the channels to the offset or replace it. A keyed child joint's channels hold its whole
  // local position, equal to OFFSET at rest, as Blender's importer and MotionBuilder read them.
  offset(out, in + "  ", p < 0 ? Vec3(0.0) : rec.body.scale * (rig.bone_rest_start[b] - rig.bone_rest_start[p]));
  const char* position = moves[b] ? " Xposition Yposition Zposition" : "";
  const char* rotation = rotates[b] ? " Zrotation Xrotation Yrotation" : "";
  out += in + "  CHANNELS " + std::to_string((moves[b] ? 3 : 0) + (rotates[b] ? 3 : 0)) + position + rotation + "\n";
  bool leaf = true;
  for (int c = b + 1; c < rig.bone_count(); ++c) {
    if (rig.bone_parent[c] == b) {
      leaf = false;
      hierarchy(rec, moves, rotates, c, depth + 1, out);
    }
  }
  if (leaf) {
    out += in + "  End Site\n" + in + "  {\n";
    offset(out, in + "    ", rec.body.scale * (rig.bone_rest_end[b] - rig.bone_rest_start[b]));
    out += in + "  }\n";
  }
  out += in + "}\n";
}

}  // namespace

Result<std::string> export_bvh(const Recording& rec) {
  const Rig& rig = *rec.rig;
  const int bones = rig.bone_count(), frames = rec.frame_count();
  if (frames < 1) return Diagnostic{"", {}, "nothing to export: the recording has no frames"};
  int roots = 0;
  for (int b = 0; b < bones; ++b) roots += rig.bone_parent[b] < 0 ? 1 : 0;
  if (roots != 1) {
    return Diagnostic{"", {}, "skeleton '" + rig.name + "' has " + std::to_string(roots) +
                                  " root bones and a BVH file holds one: give the others a parent, "
                                  "or export glTF"};
  }
  for (const std::string& id : rig.bone_id) {
    for (char c : id) {
      if (c == ' ' || c == '\t' || c == '{' || c == '}') {
        return Diagnostic{"", {}, "bone id '" + id + "' has a space or brace, which BVH names cannot hold"};
      }
    }
  }
  std::string out = "HIERARCHY\n";
  // Bone order is parents first, so bone 0 is the root and the depth-first order of the joints
  // written is the order of their channels in each frame.
  std::vector<char> moves(bones, 0), rotates(bones, 0);
  for (int b = 0; b < bones; ++b) {
    moves[b] = rig.bone_parent[b] < 0 || detail::joint_moves(rec, b);
    rotates[b] = joint_rotates(rec, b);
  }
  hierarchy(rec, moves, rotates, 0, 0, out);
  std::vector<int> order;
  {
    std::vector<int> stack = {0};
    while (!stack.empty()) {
      const int b = stack.back();
      stack.pop_back();
      order.push_back(b);
      for (int c = bones - 1; c > b; --c) {
        if (rig.bone_parent[c] == b) stack.push_back(c);
      }
    }
  }
  char line[96];
  std::snprintf(line, sizeof line, "MOTION\nFrames: %d\nFrame Time: %.9g\n", frames, 1.0 / rec.fps);
  out += line;
  std::vector<Vec3> prev(bones, Vec3(0.0));
  for (int f = 0; f < frames; ++f) {
    for (int b : order) {
      if (moves[b]) {
        const Vec3 at = b == 0 ? detail::root_position(rec, f, 0) : rec.body.scale * detail::joint_offset(rec, f, b);
        std::snprintf(line, sizeof line, b == 0 ? "%.9g %.9g %.9g" : " %.9g %.9g %.9g", at.x, at.y, at.z);
        out += line;
      }
      if (!rotates[b]) continue;
      const Vec3 e = nearest_euler(euler_zxy(detail::local_rotation(rec, f, b)) * kRadToDeg, prev[b]);
      prev[b] = e;
      std::snprintf(line, sizeof line, " %.9g %.9g %.9g", e.x, e.y, e.z);
      out += line;
    }
    out += "\n";
  }
  return out;
}

}  // namespace sinew
