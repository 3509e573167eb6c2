// The articulated step's last stage: momentum kept. Semi-implicit Euler in joint space errs in
// the bodies' momentum and angular momentum by the step times their velocities' change (the
// positions move under velocities whose velocity products were taken where the step began), so
// that a hard hit, or a limb stopped at its limit, can change a body's momentum by a percent in
// a few steps. Internal forces (muscles, limits, contacts of a body with itself) cannot change
// either; so after the new positions the root's velocity is corrected, a rigid change of the
// whole body's motion, until both are what the forces from outside gave them (docs/format.md,
// "Momentum kept").
#include "articulation.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace sinew {

void Articulation::momentum_before() {
  momentum0_ = momentum();
  com0_ = center_of_mass();
  angular0_ = angular_momentum(com0_);
  root0_ = root_x_;
}

void Articulation::keep_momentum(double h, const Vec3& gravity) {
  double mass = 0.0;
  for (int b = 0; b < bone_count(); ++b) mass += mass_[b];
  // What acted from outside, as impulses at the step's start: gravity (at the centre of mass,
  // no moment about it), and the rows' and the root drive's on the root's degrees of freedom (a
  // force at the root's centre and a torque).
  Vec3 force(0.0), torque(0.0);
  for (int k = 0; k < 3; ++k) {
    force[k] = outside_[k] + drive_rhs_[k] - drive_diag_[k] * u_[k];
    torque[k] = outside_[3 + k] + drive_rhs_[3 + k] - drive_diag_[3 + k] * u_[3 + k];
  }
  // The momentum, and the angular momentum about the centre of mass (where it was, then where
  // it is: free, it is the same about the moving centre).
  const Vec3 c = center_of_mass();
  const Vec3 dp = momentum0_ + h * mass * gravity + force - momentum();
  const Vec3 dl = angular0_ + torque + glm::cross(root0_ - com0_, force) - angular_momentum(c);
  // A rigid change of every bone's motion, the centre's velocity by dp / mass and the spin by
  // dw, changes the angular momentum about the centre by I dw, I the body's inertia about it.
  glm::dmat3 inertia(0.0);
  for (int b = 0; b < bone_count(); ++b) {
    const Vec3 r = x_[b] - c;
    inertia += inertia_world_[b] + mass_[b] * (glm::dot(r, r) * glm::dmat3(1.0) - glm::outerProduct(r, r));
  }
  const Vec3 dw = glm::inverse(inertia) * dl;
  const Vec3 dv = dp / mass - glm::cross(dw, c - root_x_);
  for (int k = 0; k < 3; ++k) u_[k] += dv[k], u_[3 + k] += dw[k];
  spin_and_speed();
}

void Articulation::spin_and_speed() {
  for (int b = 0; b < bone_count(); ++b) {
    const int p = parent_[b];
    if (p < 0) {
      v_[b] = Vec3(u_[0], u_[1], u_[2]);
      w_[b] = Vec3(u_[3], u_[4], u_[5]);
      acc_[b] = alpha_[b] = Vec3(0.0);
      continue;
    }
    const Vec3 rp = half_[p] * rot_[p][0], wp = w_[p];
    Vec3 w = wp, alpha = alpha_[p];
    if (dofs_[b] == 3) {  // as ball_kinematics()
      Vec3 rel(0.0);
      for (int i = 0; i < 3; ++i) rel += u_[dof_[b] + i] * axis_world_[dof_[b] + i];
      alpha += glm::cross(w, rel);
      w += rel;
    } else if (dofs_[b] > 1) {  // as turn_joint()
      for (int k = dof_[b]; k < dof_[b] + dofs_[b]; ++k) {
        const Vec3 rate = u_[k] * axis_world_[k];
        alpha += glm::cross(w, rate);
        w += rate;
      }
    } else if (dof_[b] >= 0) {
      const Vec3 rate = u_[dof_[b]] * axis_world_[dof_[b]];
      w += rate;
      alpha += glm::cross(wp, rate);
    }
    carry_motion(b, rp, half_[b] * rot_[b][0], w, alpha);
  }
}

}  // namespace sinew
