// The articulated solver apart from its step: capsules, build, pose and prescribed motion, forward
// kinematics, M and its L^T D L factors and solves, Jacobians, impulses and the momenta (the step
// by stage is articulation_step.cpp).
#include "articulation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "sinew/physics/world.hpp"
#include "sinew/core/solver.hpp"
#include "static_contacts.hpp"

namespace sinew {

Result<std::vector<double>> capsule_radii(const Rig& r, std::span<const double> given, double scale) {
  const int n = r.bone_count();
  std::vector<double> own(n, 0.0), radius(n, 0.0);
  for (int m = 0; m < r.muscle_count(); ++m) {
    own[r.muscle_bone[m]] = std::max(own[r.muscle_bone[m]], r.muscle_radius[m]);
  }
  for (int b = 0; b < n; ++b) {
    if (b < static_cast<int>(given.size()) && given[b] > 0.0) {
      radius[b] = given[b] * scale;
    } else {
      double rad = r.bone_radius[b];
      if (!(rad > 0.0)) rad = own[b];
      if (!(rad > 0.0)) {
        const int p = r.bone_parent[b];
        if (p >= 0) rad = own[p];
        for (int c = b + 1; c < n; ++c) {
          if (r.bone_parent[c] == b) rad = std::max(rad, own[c]);
        }
      }
      if (!(rad > 0.0)) rad = 0.05;
      radius[b] = rad * scale;
    }
    if (!std::isfinite(radius[b])) return Diagnostic{"", {}, "bone radius must be finite"};
  }
  return radius;
}

std::vector<BoneBody> capsule_bodies(const Rig& r, double scale, std::span<const double> radii,
                                     double density) {
  std::vector<BoneBody> out(r.bone_count());
  for (int b = 0; b < r.bone_count(); ++b) {
    const double L = r.bone_length[b] * scale, rad = radii[b];
    const double m = density * kPi * rad * rad * (L + 4.0 / 3.0 * rad);
    out[b].mass = m;
    out[b].radius = rad;
    out[b].inertia = Vec3(0.5 * m * rad * rad, m * (3.0 * rad * rad + L * L) / 12.0,
                          m * (3.0 * rad * rad + L * L) / 12.0);
  }
  return out;
}

namespace {

// Each tendon's slot (its degree of freedom less the root's six): the joints in the order their
// first tendon is declared (by_bone: bone by bone), a joint's degrees of freedom together in the
// joint's order. Empty when that order puts a joint before a joint above it, whose degrees of
// freedom the factorisation needs first.
std::vector<int> joint_slots(const Rig& rig, bool by_bone) {
  const int n = rig.bone_count();
  std::vector<int> slot(rig.tendon_count(), -1), last(n, -1);  // last: a bone's chain's slot
  int next = 0;
  auto place = [&](int b) {
    const int first = rig.bone_dof_start[b];
    for (int i = 0; i < rig.bone_dof_count[b]; ++i) slot[rig.bone_dofs[first + i]] = next++;
  };
  if (by_bone) {
    for (int b = 0; b < n; ++b) place(b);
  } else {
    for (int t = 0; t < rig.tendon_count(); ++t) {
      if (slot[t] < 0) place(rig.tendon_end[t]);
    }
  }
  for (int b = 0; b < n; ++b) {
    const int p = rig.bone_parent[b];
    const int above = p < 0 ? -1 : last[p];
    last[b] = above;
    if (rig.bone_dof_count[b] == 0) continue;
    const int first = slot[rig.bone_dofs[rig.bone_dof_start[b]]];
    if (first <= above) return {};
    last[b] = first + rig.bone_dof_count[b] - 1;
  }
  return slot;
}

// The tree of degrees of freedom from the slots: each bone's joint's first and count, its chain
// (the last degree of freedom moving it), and each degree of freedom's parent and bone.
void joint_tree(const Rig& rig, const std::vector<int>& slot, std::vector<int>& first,
                std::vector<int>& count, std::vector<int>& chain, std::vector<int>& lambda,
                std::vector<int>& dof_bone) {
  const int n = rig.bone_count();
  first.assign(n, -1);
  count.assign(n, 0);
  chain.assign(n, 5);
  for (int b = 1; b < n; ++b) {
    chain[b] = chain[rig.bone_parent[b]];
    count[b] = rig.bone_dof_count[b];
    if (count[b] == 0) continue;
    first[b] = 6 + slot[rig.bone_dofs[rig.bone_dof_start[b]]];
    for (int i = 0; i < count[b]; ++i) {
      const int k = first[b] + i;
      lambda[k] = i == 0 ? chain[b] : k - 1;
      dof_bone[k] = b;
    }
    chain[b] = first[b] + count[b] - 1;
  }
}

}  // namespace

Result<Articulation> Articulation::build(const Rig& rig, double scale,
                                         std::span<const BoneBody> bodies) {
  const int n = rig.bone_count();
  if (n == 0) return Diagnostic{"", {}, "an articulation needs at least one bone"};
  if (static_cast<int>(bodies.size()) != n) {
    return Diagnostic{"", {}, "an articulation needs one body a bone"};
  }
  if (!(scale > 0.0 && std::isfinite(scale))) {
    return Diagnostic{"", {}, "an articulation's scale must be positive and finite"};
  }
  for (int b = 1; b < n; ++b) {
    if (rig.bone_parent[b] < 0) {
      return Diagnostic{"", {}, "bone '" + rig.bone_id[b] +
                                    "' is a second root: an articulation has one root, bone 0; "
                                    "give it a parent"};
    }
  }
  for (int b = 0; b < n; ++b) {
    const BoneBody& body = bodies[b];
    if (!(body.mass > 0.0 && body.inertia.x > 0.0 && body.inertia.y > 0.0 &&
          body.inertia.z > 0.0 && body.radius >= 0.0 && std::isfinite(body.mass) &&
          std::isfinite(body.inertia.x + body.inertia.y + body.inertia.z + body.radius))) {
      return Diagnostic{"", {}, "bone '" + rig.bone_id[b] +
                                    "' needs a positive, finite mass and inertia"};
    }
  }
  Articulation a;
  const int tendons = rig.tendon_count();
  a.parent_ = rig.bone_parent;
  a.weld_.assign(n, Quat(1, 0, 0, 0));
  a.weld_axis_.assign(n, Quat(0, 0, 0, 0));
  a.axis_.resize(tendons);
  a.lo_.resize(tendons);
  a.hi_.resize(tendons);
  a.slot_ = joint_slots(rig, false);
  if (a.slot_.empty() && tendons > 0) a.slot_ = joint_slots(rig, true);
  a.lambda_.assign(6 + tendons, -1);
  for (int k = 1; k < 6; ++k) a.lambda_[k] = k - 1;
  a.dof_bone_.assign(6 + tendons, -1);
  for (int b = 0; b < n; ++b) {
    a.mass_.push_back(bodies[b].mass);
    a.inertia_.push_back(bodies[b].inertia);
    a.radius_.push_back(bodies[b].radius);
    a.half_.push_back(0.5 * rig.bone_length[b] * scale);
    const int p = rig.bone_parent[b];
    if (p >= 0) a.weld_[b] = glm::conjugate(rig.bone_rest_frame[p]) * rig.bone_rest_frame[b];
  }
  joint_tree(rig, a.slot_, a.dof_, a.dofs_, a.chain_, a.lambda_, a.dof_bone_);
  // Each degree of freedom's joint ancestors, listed, so that the loops over a chain read them
  // side by side rather than one after another from lambda_.
  a.anc_start_.assign(6 + tendons + 1, 0);
  for (int k = 0; k < 6 + tendons; ++k) {
    a.anc_start_[k] = static_cast<int>(a.anc_.size());
    for (int i = k >= 6 ? a.lambda_[k] : -1; i >= 6; i = a.lambda_[i]) a.anc_.push_back(i);
  }
  a.anc_start_[6 + tendons] = static_cast<int>(a.anc_.size());
  for (int b = 1; b < n; ++b) {
    for (int i = 0; i < a.dofs_[b]; ++i) {
      const int t = rig.bone_dofs[rig.bone_dof_start[b] + i], s = a.dof_[b] - 6 + i;
      a.axis_[s] = glm::conjugate(rig.bone_rest_frame[b]) * rig.tendon_axis[t];
      a.lo_[s] = min_flexion(rig, t);
      a.hi_[s] = max_flexion(rig, t);
    }
    if (a.dofs_[b] == 1) {
      const Vec3& axis = a.axis_[a.dof_[b] - 6];
      a.weld_axis_[b] = a.weld_[b] * Quat(0.0, axis.x, axis.y, axis.z);
    }
  }
  a.build_balls(rig);
  for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
    a.cone_slot_.push_back(a.dof_[rig.cone_bone[c]] - 6);
    a.cone_.push_back(rig.cone_angle[c]);
  }
  const int dofs = 6 + tendons;
  a.theta_.assign(tendons, 0.0);
  for (Ball& ball : a.balls_) a.ball_from_turns(ball);
  a.u_.assign(dofs, 0.0);
  a.x_.assign(n, Vec3(0.0));
  a.v_ = a.w_ = a.acc_ = a.alpha_ = a.joint_ = a.x_;
  a.axis_world_.assign(dofs, Vec3(0.0));
  a.q_.assign(n, Quat(1, 0, 0, 0));
  a.rot_.assign(n, glm::dmat3(1.0));
  a.inertia_world_ = a.rot_;
  a.shape_matrix();
  a.bias_.assign(dofs, 0.0);
  a.inv_diag_.assign(dofs, 0.0);
  a.scratch_.assign(dofs, 0.0);
  // Room for 64 rows (about twenty points of contact), so that steps seldom allocate.
  Work& a_work = *a.work_;
  const std::size_t room = 64;
  for (auto* v : {&a_work.row_diag_, &a_work.row_inv_diag_, &a_work.row_target_, &a_work.row_lambda_, &a_work.row_mu_, &a_work.row_speed_}) {
    v->reserve(room);
  }
  for (auto* v : {&a_work.row_normal_, &a_work.row_chain_, &a_work.row_chain2_, &a_work.row_body_, &a_work.row_support_size_}) {
    v->reserve(room);
  }
  for (auto* v : {&a_work.row_body_dir_, &a_work.row_body_arm_, &a_work.row_body_dv_, &a_work.row_body_dw_}) v->reserve(room);
  for (auto* v : {&a_work.row_j_, &a_work.row_y_, &a_work.row_yd_}) v->reserve(room * dofs);
  a_work.row_support_.reserve(room * dofs);
  a_work.row_key_.reserve(room);
  a_work.delassus_.reserve(room * room);
  a.warm_.reserve(room);
  a.warm_next_.reserve(room);
  a.prescribed_.assign(dofs, 0);
  a.prescribed_u_.assign(dofs, 0.0);
  a.prescribed_theta_.assign(tendons, 0.0);
  a.prescribed_turn_.assign(tendons, 0);
  a.stiff_.assign(tendons, 0);
  // The rest pose, standing where the rig's model units put it.
  a.root_x_ = 0.5 * (rig.bone_rest_start[0] + rig.bone_rest_end[0]) * scale;
  a.root_q_ = rig.bone_rest_frame[0];
  a.kinematics();
  return a;
}

void Articulation::set_pose(const Vec3& root_center, const Quat& root_rotation,
                            std::span<const double> flexion) {
  SINEW_ASSERT(static_cast<int>(flexion.size()) == tendon_count());
  root_x_ = root_center;
  root_q_ = glm::normalize(root_rotation);
  for (int t = 0; t < tendon_count(); ++t) theta_[slot_[t]] = flexion[t];
  for (Ball& ball : balls_) ball_from_turns(ball);
  factored_ = false;
  kinematics();
}

void Articulation::set_velocity(const Vec3& root_velocity, const Vec3& root_spin,
                                std::span<const double> rates) {
  SINEW_ASSERT(static_cast<int>(rates.size()) == tendon_count());
  for (int k = 0; k < 3; ++k) {
    u_[k] = fixed_root_ ? 0.0 : root_velocity[k];
    u_[3 + k] = fixed_root_ ? 0.0 : root_spin[k];
  }
  SINEW_ASSERT(rates.empty() || rates.data() != u_.data() + 6);  // (by tendon, not dof order)
  for (int t = 0; t < tendon_count(); ++t) u_[6 + slot_[t]] = rates[t];
  for (const Ball& ball : balls_) {  // its spin, from the turns' rates along their axes
    const int k = dof_[ball.bone];
    const Vec3 spin = u_[k] * ball.carried[0] + u_[k + 1] * ball.carried[1] + u_[k + 2] * ball.carried[2];
    for (int i = 0; i < 3; ++i) u_[k + i] = spin[i];
  }
  kinematics();
}

void Articulation::set_velocities(std::span<const double> u) {
  SINEW_ASSERT(static_cast<int>(u.size()) == dof_count());
  std::copy(u.begin(), u.end(), u_.begin());
  if (fixed_root_) std::fill(u_.begin(), u_.begin() + 6, 0.0);
  kinematics();
}

void Articulation::prescribe_root(bool on, const Vec3& center, const Quat& rotation) {
  factored_ = factored_ && prescribed_[0] == (on ? 1 : 0);
  std::fill(prescribed_.begin(), prescribed_.begin() + 6, on ? 1 : 0);
  prescribed_x_ = center;
  prescribed_q_ = glm::normalize(rotation);
}

void Articulation::prescribe(int tendon, bool on, double flexion) {
  const int s = slot_[tendon];
  prescribed_turn_[s] = on ? 1 : 0;
  prescribed_theta_[s] = flexion;
  // A ball is prescribed whole while any of its turns is: the others held where they are.
  const int first = ball_slot_[s] < 0 ? s : s - ball_slot_[s] % 3, count = ball_slot_[s] < 0 ? 1 : 3;
  bool any = false;
  for (int i = first; i < first + count; ++i) any = any || prescribed_turn_[i];
  for (int i = first; i < first + count; ++i) {
    factored_ = factored_ && prescribed_[6 + i] == (any ? 1 : 0);
    prescribed_[6 + i] = any ? 1 : 0;
  }
}

void Articulation::set_fixed_root(bool fixed) {
  fixed_root_ = fixed;
  factored_ = false;
  if (fixed) std::fill(u_.begin(), u_.begin() + 6, 0.0);
  kinematics();
}

void Articulation::carry_motion(int b, const Vec3& rp, const Vec3& rc, const Vec3& w, const Vec3& alpha) {
  const int p = parent_[b];
  const Vec3 wp = w_[p];
  const Vec3 wp_rp = glm::cross(wp, rp), w_rc = glm::cross(w, rc);
  v_[b] = v_[p] + wp_rp + w_rc;
  acc_[b] = acc_[p] + glm::cross(alpha_[p], rp) + glm::cross(wp, wp_rp) + glm::cross(alpha, rc) +
            glm::cross(w, w_rc);
  w_[b] = w;
  alpha_[b] = alpha;
}

void Articulation::kinematics() {
  // One forward loop: each bone from its parent. Bias accelerations are those the velocities
  // alone cause (u' = 0): the spin of a moving hinge axis, and centripetal terms.
  for (int b = 0; b < bone_count(); ++b) {
    const int p = parent_[b];
    if (p < 0) {
      q_[b] = root_q_;
      rot_[b] = glm::mat3_cast(root_q_);
      x_[b] = root_x_;
      v_[b] = Vec3(u_[0], u_[1], u_[2]);
      w_[b] = Vec3(u_[3], u_[4], u_[5]);
      acc_[b] = alpha_[b] = Vec3(0.0);
      joint_[b] = start(b);
    } else {
      const Vec3 rp = half_[p] * rot_[p][0], o = x_[p] + rp;  // from the parent's centre to its end
      const Vec3 wp = w_[p];
      Vec3 w = wp, alpha = alpha_[p];
      if (dofs_[b] == 3) {
        ball_kinematics(b, w, alpha);
      } else if (dofs_[b] > 1) {
        turn_joint(b, w, alpha);
      } else {
        Quat q;
        if (dof_[b] >= 0) {  // weld x (cos + sin axis) of half the flexion, in one product
          const double half = 0.5 * theta_[dof_[b] - 6];
          q = q_[p] * (std::cos(half) * weld_[b] + std::sin(half) * weld_axis_[b]);
        } else {
          q = q_[p] * weld_[b];
        }
        q_[b] = q;
        rot_[b] = glm::mat3_cast(q);
        if (dof_[b] >= 0) {
          const Vec3 a = rot_[b] * axis_[dof_[b] - 6];  // (the hinge's turn leaves it where it is)
          const Vec3 rate = u_[dof_[b]] * a;
          axis_world_[dof_[b]] = a;
          w += rate;
          alpha += glm::cross(wp, rate);
        }
      }
      const Vec3 rc = half_[b] * rot_[b][0];  // from the joint to the bone's centre
      x_[b] = o + rc;
      joint_[b] = o;
      carry_motion(b, rp, rc, w, alpha);
    }
    // R diag(I) R^T, symmetric: the columns of R scaled by I, times R^T.
    const glm::dmat3& R = rot_[b];
    const Vec3 s0 = inertia_[b].x * R[0], s1 = inertia_[b].y * R[1], s2 = inertia_[b].z * R[2];
    glm::dmat3& out = inertia_world_[b];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j <= i; ++j) out[i][j] = out[j][i] = s0[i] * R[0][j] + s1[i] * R[1][j] + s2[i] * R[2][j];
    }
  }
}

void Articulation::composite(const Vec3& gravity) {
  const int n = bone_count(), dofs = dof_count();
  const Vec3 ref = root_x_;
  Work& work = *work_;
  if (work.sub_mass_.size() < static_cast<std::size_t>(n)) {  // (a shared Work: the largest tree)
    work.sub_mass_.resize(n);
    work.sub_first_.resize(n), work.sub_force_.resize(n), work.sub_torque_.resize(n);
    work.sub_inertia_.resize(n);
  }
  if (work.moment_.size() < static_cast<std::size_t>(dofs)) work.moment_.resize(dofs);
  // Each bone's own inertia and bias wrench (about ref), then summed into its parent: leaves
  // first, so each bone holds its subtree's.
  for (int b = 0; b < n; ++b) {
    const double m = mass_[b];
    const Vec3 r = x_[b] - ref, mr = m * r;
    const Vec3 f = m * (acc_[b] - gravity);
    const glm::dmat3& I = inertia_world_[b];
    work.sub_mass_[b] = m;
    work.sub_first_[b] = mr;
    // I + m (r.r 1 - r r^T), the parallel axis theorem, by its six entries
    glm::dmat3& S = work.sub_inertia_[b];
    S[0][0] = I[0][0] + (mr.y * r.y + mr.z * r.z);
    S[1][1] = I[1][1] + (mr.x * r.x + mr.z * r.z);
    S[2][2] = I[2][2] + (mr.x * r.x + mr.y * r.y);
    S[0][1] = S[1][0] = I[0][1] - mr.x * r.y;
    S[0][2] = S[2][0] = I[0][2] - mr.x * r.z;
    S[1][2] = S[2][1] = I[1][2] - mr.y * r.z;
    work.sub_force_[b] = f;
    work.sub_torque_[b] = I * alpha_[b] + glm::cross(w_[b], I * w_[b]) + glm::cross(r, f);
  }
  for (int b = n - 1; b > 0; --b) {
    const int p = parent_[b];
    work.sub_mass_[p] += work.sub_mass_[b];
    work.sub_first_[p] += work.sub_first_[b];
    work.sub_inertia_[p] += work.sub_inertia_[b];
    work.sub_force_[p] += work.sub_force_[b];
    work.sub_torque_[p] += work.sub_torque_[b];
  }
  // Bias forces: each degree of freedom's share of its subtree's wrench.
  for (int k = 0; k < 3; ++k) bias_[k] = work.sub_force_[0][k], bias_[3 + k] = work.sub_torque_[0][k];
  for (int k = 6; k < dofs; ++k) {
    const int b = dof_bone_[k];
    const Vec3 d = joint_[b] - ref;
    bias_[k] = glm::dot(axis_world_[k], work.sub_torque_[b] - glm::cross(d, work.sub_force_[b]));
  }
  // M, lower triangle, into m_'s rows (articulation.hpp). The root block: mass, first moment
  // and inertia of the whole body. A joint degree of freedom's row: the momentum (p, and L about
  // ref) of its bone's subtree turning at a unit rate about its axis, paired with each ancestor
  // degree of freedom's motion (a joint's earlier ones turn the same subtree about the same point).
  double* root = m_.row(0);  // (the root's six rows, 6 x 6)
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < k; ++j) root[6 * k + j] = 0.0;  // on the pattern, so factor() wrote it
    root[7 * k] = work.sub_mass_[0];
    Vec3 e(0.0);
    e[k] = 1.0;
    const Vec3 spin_p = glm::cross(work.sub_first_[0], e);  // L about ref of a unit root velocity
    for (int i = 0; i < 3; ++i) root[6 * (3 + i) + k] = spin_p[i];
  }
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k <= i; ++k) root[6 * (3 + i) + 3 + k] = work.sub_inertia_[0][k][i];
  }
  // (Each degree of freedom's a x d, the moment about ref of its unit turn's velocity, once.)
  for (int k = 6; k < dofs; ++k) {
    const int b = dof_bone_[k];
    work.moment_[k] = glm::cross(axis_world_[k], joint_[b] - ref);
  }
  for (int k = 6; k < dofs; ++k) {
    const int b = dof_bone_[k];
    const Vec3 a = axis_world_[k], d = joint_[b] - ref;
    const Vec3 p = glm::cross(a, work.sub_first_[b] - work.sub_mass_[b] * d);
    const Vec3 L = work.sub_inertia_[b] * a - glm::cross(work.sub_first_[b], work.moment_[k]);
    double* row = m_.row(k);
    const int depth = m_.depth[k];
    const int* up = anc_.data() + anc_start_[k];
    row[0] = glm::dot(axis_world_[k], L) - glm::dot(work.moment_[k], p);
    for (int m = 0; m < depth; ++m) row[1 + m] = glm::dot(axis_world_[up[m]], L) - glm::dot(work.moment_[up[m]], p);
    for (int i = 0; i < 3; ++i) row[1 + depth + i] = p[i], row[4 + depth + i] = L[i];
  }
  // A fixed root: its six rows and columns decouple, with unit mass, and it never moves.
  if (fixed_root_) {
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j <= k; ++j) root[6 * k + j] = k == j ? 1.0 : 0.0;
    }
    for (int k = 6; k < dofs; ++k) std::fill(m_.row(k) + 1 + m_.depth[k], m_.row(k) + 7 + m_.depth[k], 0.0);
  }
}

void Articulation::point_jacobian(int bone, const Vec3& p, const Vec3& dir, double* out) const {
  const Vec3 torque = glm::cross(p - root_x_, dir);
  if (!fixed_root_) {
    for (int k = 0; k < 3; ++k) out[k] += dir[k], out[3 + k] += torque[k];
  }
  if (chain_[bone] < 6) return;
  const Vec3 arm = p - joint_[dof_bone_[chain_[bone]]];
  out[chain_[bone]] += glm::dot(axis_world_[chain_[bone]], glm::cross(arm, dir));
  for (const int j : ancestors(chain_[bone])) {
    out[j] += glm::dot(axis_world_[j], glm::cross(p - joint_[dof_bone_[j]], dir));
  }
}

void Articulation::angular_jacobian(int bone, const Vec3& torque, double* out) const {
  if (!fixed_root_) {
    for (int k = 0; k < 3; ++k) out[3 + k] += torque[k];
  }
  if (chain_[bone] < 6) return;
  out[chain_[bone]] += glm::dot(axis_world_[chain_[bone]], torque);
  for (const int j : ancestors(chain_[bone])) out[j] += glm::dot(axis_world_[j], torque);
}

void plane_contacts(const Articulation& a, std::span<const PlaneShape> planes,
                    std::vector<ArticulationContact>& out, double max_gap,
                    std::span<const double> friction) {
  const int n = a.bone_count();
  for (std::size_t pl = 0; pl < planes.size(); ++pl) {
    for (int b = 0; b < n; ++b) {
      plane_probes(ArticulationProbeBody{a, b, friction}, planes[pl], pl, [&](const StaticProbe& p) {
        const double gap = p.distance - a.radius(b);
        if (gap > max_gap) return;
        ArticulationContact k;
        k.bone = b;
        k.normal = p.normal;
        k.gap = gap;
        k.point = p.on_body - a.radius(b) * p.normal;
        k.other_point = k.point - k.gap * p.normal;
        k.friction = p.friction;
        k.key = 2 * (pl * static_cast<std::size_t>(n) + b) + p.probe;
        out.push_back(k);
      });
    }
  }
}

void Articulation::factor_now() {
  if (factored_) return;
  composite(Vec3(0.0));
  decouple_prescribed(nullptr);  // prescribed degrees of freedom do not respond
  factor();
  factored_ = true;
}

void Articulation::apply_impulse(int bone, const Vec3& point, const Vec3& impulse) {
  const BoneImpulse one{bone, impulse, glm::cross(point - x_[bone], impulse)};
  apply_impulses({&one, 1});
}

void Articulation::apply_impulses(std::span<const BoneImpulse> impulses) {
  const int dofs = dof_count();
  std::vector<double>& du = scratch_;
  std::fill(du.begin(), du.end(), 0.0);
  bool any = false;
  for (const BoneImpulse& i : impulses) {
    if (i.impulse == Vec3(0.0) && i.angular == Vec3(0.0)) continue;
    point_jacobian(i.bone, x_[i.bone], i.impulse, du.data());
    angular_jacobian(i.bone, i.angular, du.data());
    any = true;
  }
  if (!any) return;
  factor_now();
  for (int k = 0; k < dofs; ++k) du[k] = prescribed_[k] ? 0.0 : du[k];
  solve(du.data());
  for (int k = 0; k < dofs; ++k) u_[k] += du[k];
  kinematics();
}

FreeBody Articulation::free_body(int bone) {
  factor_now();
  FreeBody out;
  out.center = x_[bone];
  out.velocity = v_[bone];
  out.spin = w_[bone];
  out.tree = this;
  out.tree_bone = bone;
  return out;
}

void Articulation::half_solved_jacobian(int bone, const Vec3& p, const Vec3& dir, const Vec3& torque,
                                        double* out) const {
  SINEW_ASSERT(factored_);
  const int dofs = dof_count();
  std::fill(out, out + dofs, 0.0);
  point_jacobian(bone, p, dir, out);
  angular_jacobian(bone, torque, out);
  for (int k = 0; k < dofs; ++k) out[k] = prescribed_[k] ? 0.0 : out[k];
  backward(out);
}

double Articulation::kinetic_energy() const {
  double e = 0.0;
  for (int b = 0; b < bone_count(); ++b) {
    e += 0.5 * mass_[b] * glm::dot(v_[b], v_[b]) + 0.5 * glm::dot(w_[b], inertia_world_[b] * w_[b]);
  }
  return e;
}

Vec3 Articulation::momentum() const {
  Vec3 p(0.0);
  for (int b = 0; b < bone_count(); ++b) p += mass_[b] * v_[b];
  return p;
}

Vec3 Articulation::angular_momentum(const Vec3& about) const {
  Vec3 L(0.0);
  for (int b = 0; b < bone_count(); ++b) {
    L += inertia_world_[b] * w_[b] + mass_[b] * glm::cross(x_[b] - about, v_[b]);
  }
  return L;
}

Vec3 Articulation::center_of_mass() const {
  Vec3 s(0.0);
  double m = 0.0;
  for (int b = 0; b < bone_count(); ++b) s += mass_[b] * x_[b], m += mass_[b];
  return s / m;
}

}  // namespace sinew
