// The articulated solver's joints of several degrees of freedom: a chain of turns' kinematics
// (two), and the balls (three): their kinematics, their rotation and flexions one from the other,
// and the turns' rates, inertias and rows that the drives, limits and cones act through
// (docs/format.md, "The articulated solver").
#include "articulation.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace sinew {

void Articulation::build_balls(const Rig& rig) {
  // Each joint of three degrees of freedom, its turns in the joint's order (bends and swings,
  // the twist last: ball_joint()'s slots).
  ball_slot_.assign(rig.tendon_count(), -1);
  for (int b = 1; b < bone_count(); ++b) {
    if (dofs_[b] != 3) continue;
    Ball ball;
    ball.bone = b;
    ball_joint(rig, b, ball.joint);
    ball.rest = rig.bone_rest_frame[b];
    for (int i = 0; i < 3; ++i) {
      SINEW_ASSERT(ball.joint.tendon[i] == rig.bone_dofs[rig.bone_dof_start[b] + i]);
      ball_slot_[dof_[b] - 6 + i] = 3 * static_cast<int>(balls_.size()) + i;
    }
    balls_.push_back(ball);
  }
}

void Articulation::turn_joint(int b, Vec3& w, Vec3& alpha) {
  // Turn by turn, each about its axis in the frame the earlier ones leave: that frame spins at w
  // so far, which turns the axis (the bias term w x rate).
  Quat q = q_[parent_[b]] * weld_[b];
  for (int k = dof_[b]; k < dof_[b] + dofs_[b]; ++k) {
    const Vec3& local = axis_[k - 6];
    const Vec3 a = q * local;
    const Vec3 rate = u_[k] * a;
    axis_world_[k] = a;
    alpha += glm::cross(w, rate);
    w += rate;
    const double half = 0.5 * theta_[k - 6];
    q = q * Quat(std::cos(half), std::sin(half) * local);
  }
  q_[b] = q;  // (unit to rounding, as a hinge's: each step composes it afresh from the root's)
  rot_[b] = glm::mat3_cast(q);
}

void Articulation::ball_kinematics(int b, Vec3& w, Vec3& alpha) {
  // Its three velocities are the relative spin along its rest frame's axes as the parent carries
  // them, F = q_parent x weld: fixed in the parent, they turn with the parent's spin alone.
  const Ball& ball = balls_[ball_slot_[dof_[b] - 6] / 3];
  const Quat frame = q_[parent_[b]] * weld_[b];
  const glm::dmat3 axes = glm::mat3_cast(frame);
  Vec3 rel(0.0);
  for (int i = 0; i < 3; ++i) {
    axis_world_[dof_[b] + i] = axes[i];
    rel += u_[dof_[b] + i] * axes[i];
  }
  alpha += glm::cross(w, rel);
  w += rel;
  q_[b] = frame * ball.q;
  rot_[b] = glm::mat3_cast(q_[b]);
}

Quat Articulation::local_turn(const Ball& ball, const TurnQuats& turns) {
  return glm::normalize(glm::conjugate(ball.rest) * compose(turns) * ball.rest);
}

void Articulation::ball_from_turns(Ball& ball) {
  const int first = dof_[ball.bone] - 6;
  const TurnQuats turns = turn_quats(ball.joint, {theta_[first], theta_[first + 1], theta_[first + 2]});
  ball.q = local_turn(ball, turns);
  const std::array<Vec3, 3> c = carried_axes(ball.joint, turns), g = turn_gradients(c);
  for (int i = 0; i < 3; ++i) {
    ball.carried[i] = glm::conjugate(ball.rest) * c[i];
    ball.gradient[i] = glm::conjugate(ball.rest) * g[i];
  }
}

void Articulation::turns_from_ball(Ball& ball) {
  const int first = dof_[ball.bone] - 6;
  const Turns before{theta_[first], theta_[first + 1], theta_[first + 2]};
  const Turns f = decompose(ball.joint, ball.rest * ball.q * glm::conjugate(ball.rest), &before);
  for (int i = 0; i < 3; ++i) theta_[first + i] = f[i];
  ball_from_turns(ball);  // (its axes and gradients, and q renormalised to the turns)
}

double Articulation::turn_rate(int s, const double* u) const {
  if (ball_slot_[s] < 0) return u[6 + s];
  const Ball& ball = balls_[ball_slot_[s] / 3];
  const int k = dof_[ball.bone];
  return glm::dot(ball.gradient[ball_slot_[s] % 3], Vec3(u[k], u[k + 1], u[k + 2]));
}

double Articulation::turn_inertia(int s) const {
  if (ball_slot_[s] < 0) return m_.row(6 + s)[0];
  const Ball& ball = balls_[ball_slot_[s] / 3];
  const int k = dof_[ball.bone];
  const Vec3& c = ball.carried[ball_slot_[s] % 3];
  double e = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      e += c[i] * ball_block(k, std::max(i, j), std::min(i, j)) * c[j];  // (M's lower triangle)
    }
  }
  return e;
}

void Articulation::add_turn_row(int s, double value, double* row) const {
  if (ball_slot_[s] < 0) {
    row[6 + s] += value;
    return;
  }
  const Ball& ball = balls_[ball_slot_[s] / 3];
  const Vec3& g = ball.gradient[ball_slot_[s] % 3];
  for (int i = 0; i < 3; ++i) row[dof_[ball.bone] + i] += value * g[i];
}

void Articulation::add_turn_stiffness(int s, double value) {
  if (ball_slot_[s] < 0) {
    m_.row(6 + s)[0] += value;
    return;
  }
  const Ball& ball = balls_[ball_slot_[s] / 3];
  const Vec3& g = ball.gradient[ball_slot_[s] % 3];
  const int k = dof_[ball.bone];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) ball_block(k, i, j) += value * g[i] * g[j];
  }
}

Vec3 Articulation::dof_axis(int tendon) const {
  const int s = slot_[tendon];
  if (ball_slot_[s] < 0) return axis_world_[6 + s];
  const Ball& ball = balls_[ball_slot_[s] / 3];
  return (q_[parent_[ball.bone]] * weld_[ball.bone]) * ball.carried[ball_slot_[s] % 3];
}

Quat Articulation::prescribed_ball(const Ball& ball) const {
  const int first = dof_[ball.bone] - 6;
  Turns f{};
  for (int i = 0; i < 3; ++i) {
    f[i] = prescribed_turn_[first + i] ? prescribed_theta_[first + i] : theta_[first + i];
  }
  return local_turn(ball, turn_quats(ball.joint, f));
}

void Articulation::set_joint_spin(int bone, const Vec3& spin) {
  if (dofs_[bone] != 3) return;
  const Vec3 local = glm::conjugate(q_[parent_[bone]] * weld_[bone]) * spin;
  for (int i = 0; i < 3; ++i) u_[dof_[bone] + i] = local[i];
  kinematics();
}

}  // namespace sinew
