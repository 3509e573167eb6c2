#include "sinew/core/solver.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace sinew {

State make_state(const Rig& rig) {
  State s;
  s.command.assign(rig.muscle_count(), 0.0);
  s.activation.assign(rig.muscle_count(), 0.0);
  s.target = rig.tendon_rest_length;
  s.flexion.assign(rig.tendon_count(), 0.0);
  s.rotation.assign(rig.bone_count(), Quat(1, 0, 0, 0));
  s.start = rig.bone_rest_start;
  s.end = rig.bone_rest_end;
  return s;
}

void step_activations(const Rig& rig, State& state, double dt) {
  SINEW_ASSERT(dt >= 0.0);
  for (int m = 0; m < rig.muscle_count(); ++m) {
    const double c = state.command[m];
    double& a = state.activation[m];
    if (a == c) continue;  // (what the step below leaves it, exactly: most muscles, most steps)
    const double tau = c > a ? rig.muscle_activation_time[m] : rig.muscle_deactivation_time[m];
    // da/dt = (c - a) / tau solved exactly over dt, so any step size is stable.
    a = tau > 0.0 ? c + (a - c) * std::exp(-dt / tau) : c;
  }
}

double tendon_target(const Rig& rig, int t, double net) {
  const double rest = rig.tendon_rest_length[t];
  if (net >= 0.0) return rest - std::min(net, 1.0) * (rest - rig.tendon_min_length[t]);
  return rest + std::min(-net, 1.0) * (rig.tendon_max_length[t] - rest);
}

void solve_tendons(const Rig& rig, State& state) {
  for (int t = 0; t < rig.tendon_count(); ++t) {
    double net = 0.0;
    const int first = rig.tendon_muscle_start[t];
    for (int k = first; k < first + rig.tendon_muscle_count[t]; ++k) {
      const int m = rig.tendon_muscles[k];
      net += rig.muscle_sign[m] * state.activation[m];
    }
    state.target[t] = tendon_target(rig, t, net);
    if (rig.tendon_kind[t] != DofKind::bend) {  // a swing's or twist's target is its flexion
      state.flexion[t] = state.target[t];
      continue;
    }
    // Relaxed (or balanced) muscles hold the rest angle exactly, not its round trip through
    // the law of cosines.
    const double wanted =
        net == 0.0 ? rig.tendon_rest_angle[t]
                   : std::clamp(angle_by_sides(rig.tendon_a[t], rig.tendon_b[t], state.target[t]),
                                rig.tendon_min_angle[t], rig.tendon_max_angle[t]);
    // The paper turns the end bone by (current - wanted) each update. Rotations are stored, not
    // applied to world points, so the current angle is exactly rest - flexion, and that turn
    // lands on flexion = rest - wanted whatever the earlier path: set it in closed form.
    state.flexion[t] = rig.tendon_rest_angle[t] - wanted;
  }
  for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
    const int first = rig.bone_dof_start[rig.cone_bone[c]];
    double& f1 = state.flexion[rig.bone_dofs[first]];
    double& f2 = state.flexion[rig.bone_dofs[first + 1]];
    const double swing = std::hypot(f1, f2), cone = rig.cone_angle[c];
    if (swing > cone) {  // onto the cone's edge, toward the rest pose
      const double k = cone / swing;
      f1 *= k;
      f2 *= k;
    }
  }
}

void update_bones(const Rig& rig, State& state) {
  for (int b = 0; b < rig.bone_count(); ++b) {
    const int p = rig.bone_parent[b];
    Quat q = p < 0 ? Quat(1, 0, 0, 0) : state.rotation[p];
    const int first = rig.bone_dof_start[b];
    for (int k = first; k < first + rig.bone_dof_count[b]; ++k) {
      const int t = rig.bone_dofs[k];
      q = glm::normalize(q * axis_angle(rig.tendon_axis[t], state.flexion[t]));
    }
    state.rotation[b] = q;
    const Vec3 start = p < 0 ? rig.bone_rest_start[b] : state.end[p];
    state.start[b] = start;
    state.end[b] = start + q * (rig.bone_rest_end[b] - rig.bone_rest_start[b]);
  }
}

void update(const Rig& rig, State& state, double dt) {
  step_activations(rig, state, dt);
  solve_tendons(rig, state);
  update_bones(rig, state);
}

TendonPoints tendon_attachments(const Rig& rig, const State& state, int t) {
  const int s = rig.tendon_start[t], e = rig.tendon_end[t];
  return {state.start[s] + rig.tendon_origin[t] * (state.end[s] - state.start[s]),
          state.start[e] + rig.tendon_insertion[t] * (state.end[e] - state.start[e])};
}

double tendon_length(const Rig& rig, const State& state, int t) {
  const TendonPoints p = tendon_attachments(rig, state, t);
  return glm::length(p.insertion - p.origin);
}

Ellipsoid muscle_ellipsoid(const Rig& rig, const State& state, const BodyTransform& body, int m) {
  const int b = rig.muscle_bone[m];
  const double r = rig.muscle_radius[m] * (1.0 + rig.muscle_bulge[m] * state.activation[m]);
  Ellipsoid e;
  const Quat frame = state.rotation[b] * rig.bone_rest_frame[b];
  // Off the bone's axis by half its radius, to its side, so a flexor and its extensor both show.
  e.center = body.point(0.5 * (state.start[b] + state.end[b]) + frame * (0.5 * r * rig.muscle_side[m]));
  e.rotation = glm::normalize(body.rotation * frame);
  e.radii = body.scale * Vec3(0.5 * rig.bone_length[b], r, r);
  return e;
}

void muscle_ellipsoids(const Rig& rig, const State& state, const BodyTransform& body,
                       std::span<Ellipsoid> out) {
  SINEW_ASSERT(out.size() == static_cast<std::size_t>(rig.muscle_count()));
  for (int m = 0; m < rig.muscle_count(); ++m) out[m] = muscle_ellipsoid(rig, state, body, m);
}

void bone_segments(const Rig& rig, const State& state, const BodyTransform& body,
                   std::span<BoneSegment> out) {
  SINEW_ASSERT(out.size() == static_cast<std::size_t>(rig.bone_count()));
  for (int b = 0; b < rig.bone_count(); ++b) out[b] = {body.point(state.start[b]), body.point(state.end[b])};
}

}  // namespace sinew
