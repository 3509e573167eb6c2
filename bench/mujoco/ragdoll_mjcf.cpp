// Writes a sinew rig as the MJCF ragdoll that bench/mujoco/ragdoll.py times in MuJoCo beside
// sinew's own ragdoll step: the bones' capsules with sinew's radii and density (so the same
// masses), a free root, a ball joint where a joint has three degrees of freedom (as sinew's
// articulated solver holds it: a rotation, no gimbal lock), a hinge for each of a joint's one or
// two (MuJoCo turns a body by its joints in order, each axis carried by the earlier ones, as
// sinew composes a joint; each hinge its tendon's axis and flexion limits), the physics world's
// joint damping, none where a joint is welded, a ground plane with the world's friction, gravity
// along -y and a step of 1/240 s. Bones collide with the ground only, as sinew's bones do by
// default (no self-collision). MuJoCo limits a ball by one bound on its whole rotation angle: it
// is written as sqrt(swing^2 + twist^2), the swing its cone (or without one, the larger of its two
// swings' widest limits), the twist its widest; a cone over two hinges has no MuJoCo form and is
// left out (its hinges keep their own ranges).
//   sinew_ragdoll_mjcf MODEL.xml HEIGHT > ragdoll.xml   (HEIGHT: the rest pose's lift, m)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "articulation.hpp"
#include "sinew/physics/world.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/io/xml.hpp"

namespace {

void vec(const sinew::Vec3& v) { std::printf("%.6f %.6f %.6f", v.x, v.y, v.z); }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: sinew_ragdoll_mjcf MODEL.xml HEIGHT\n");
    return 2;
  }
  auto loaded = sinew::load_rig(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", sinew::format(loaded.errors().front()).c_str());
    return 1;
  }
  const sinew::Rig& r = *loaded.value();
  const double lift = std::atof(argv[2]);
  const sinew::PhysicsSettings world;
  const auto radii = sinew::capsule_radii(r, {}, 1.0);
  if (!radii) return 1;
  std::printf("<mujoco model=\"%s ragdoll\">\n", r.name.c_str());
  std::printf("  <!-- Written by sinew_ragdoll_mjcf from %s (bench/mujoco/ragdoll.py). -->\n", argv[1]);
  std::printf("  <compiler angle=\"radian\"/>\n");
  std::printf("  <option timestep=\"%.10f\" gravity=\"0 %.4f 0\"/>\n", world.step, world.gravity.y);
  std::printf("  <default><joint damping=\"%.4f\"/><geom density=\"%.1f\" friction=\"%.4f 0.005 0.0001\" "
              "contype=\"1\" conaffinity=\"0\"/></default>\n",
              world.joint_damping, world.density, world.ground_friction);
  std::printf("  <worldbody>\n");
  std::printf("    <geom type=\"plane\" size=\"0 0 1\" zaxis=\"0 1 0\" contype=\"0\" conaffinity=\"1\"/>\n");
  // Bodies nest as bones do: each at its bone's start, frames aligned with the world at rest.
  auto emit = [&](auto&& self, int b, int depth) -> void {
    const std::string pad(2 * depth, ' ');
    const int p = r.bone_parent[b];
    const sinew::Vec3 origin = p >= 0 ? r.bone_rest_start[p] : sinew::Vec3(0.0, -lift, 0.0);
    std::printf("%s<body name=\"%s\" pos=\"", pad.c_str(), r.bone_id[b].c_str());
    vec(r.bone_rest_start[b] - origin);
    std::printf("\">\n");
    if (p < 0) std::printf("%s  <freejoint/>\n", pad.c_str());
    if (r.bone_dof_count[b] == 3) {
      // The ball's bound: its widest swing (the cone, if it has one) and twist, combined.
      double swing = 0.0, twist = 0.0;
      for (int k = 0; k < 3; ++k) {
        const int t = r.bone_dofs[r.bone_dof_start[b] + k];
        const double widest = std::max(std::abs(sinew::min_flexion(r, t)), std::abs(sinew::max_flexion(r, t)));
        double& into = r.tendon_kind[t] == sinew::DofKind::twist ? twist : swing;
        into = std::max(into, widest);
      }
      for (std::size_t c = 0; c < r.cone_bone.size(); ++c) {
        if (r.cone_bone[c] == b) swing = r.cone_angle[c];
      }
      std::printf("%s  <joint name=\"%s\" type=\"ball\" limited=\"true\" range=\"0 %.6f\"/>\n", pad.c_str(),
                  r.bone_id[b].c_str(), std::min(std::hypot(swing, twist), 3.14159265358979));
    }
    for (int k = 0; k < r.bone_dof_count[b] && r.bone_dof_count[b] < 3; ++k) {
      const int t = r.bone_dofs[r.bone_dof_start[b] + k];
      std::printf("%s  <joint name=\"%s\" type=\"hinge\" axis=\"", pad.c_str(), r.tendon_id[t].c_str());
      vec(r.tendon_axis[t]);
      std::printf("\" limited=\"true\" range=\"%.6f %.6f\"/>\n", sinew::min_flexion(r, t),
                  sinew::max_flexion(r, t));
    }
    std::printf("%s  <geom type=\"capsule\" size=\"%.4f\" fromto=\"0 0 0 ", pad.c_str(), radii.value()[b]);
    vec(r.bone_rest_end[b] - r.bone_rest_start[b]);
    std::printf("\"/>\n");
    for (int c = b + 1; c < r.bone_count(); ++c) {
      if (r.bone_parent[c] == b) self(self, c, depth + 1);
    }
    std::printf("%s</body>\n", pad.c_str());
  };
  for (int b = 0; b < r.bone_count(); ++b) {
    if (r.bone_parent[b] < 0) emit(emit, b, 2);
  }
  std::printf("  </worldbody>\n</mujoco>\n");
  return 0;
}
