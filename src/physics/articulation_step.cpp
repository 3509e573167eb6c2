// Articulation::step by stage: the free step (drives, limits and prescribed motion implicit in
// M), the constraint rows of contacts and limits, their Delassus matrix, projected Gauss-Seidel
// on it, the rows' impulses, and the new positions.
#include "articulation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

namespace sinew {
namespace {

void turn(Quat& q, const Vec3& dw) {  // q advanced by the rotation vector dw
  const double angle = glm::length(dw);
  if (angle < 1e-15) return;
  q = glm::normalize(glm::angleAxis(angle, dw / angle) * q);
}

// A gap g >= 0 may close by g this step, no more; an overrun is undone by its share a step.
double gap_speed(double gap, double h, const ArticulationSettings& set) {
  return gap >= 0.0 ? -gap / h : std::min(-set.correction * gap / h, set.max_push);
}

}  // namespace

void Articulation::step(double h, const ArticulationSettings& set,
                        std::span<const JointDrive> drives,
                        std::span<const ArticulationContact> contacts, std::span<FreeBody> bodies) {
  SINEW_ASSERT(h > 0.0 && bone_count() > 0);
  SINEW_ASSERT(drives.empty() || static_cast<int>(drives.size()) == tendon_count());
  factored_ = false;  // (m_ takes this step's drives and limits)
  if (!fixed_root_) momentum_before();
  touches_fixed_ = false;
  std::fill(outside_, outside_ + 6, 0.0);
  std::fill(drive_diag_, drive_diag_ + 6, 0.0);
  std::fill(drive_rhs_, drive_rhs_ + 6, 0.0);
  const int tree_dofs = factor_trees(bodies);
  composite(set.gravity);
  free_step_rhs(h);
  drive_joints(h, drives);
  if (!fixed_root_) drive_root(h);
  lock_limits(h, set);
  const bool any_prescribed = hold_prescribed(h);
  const double largest = solve_free_step();

  // Constraint rows: contacts within their margin or closing on it, limits within theirs. Each
  // row starts from the multiplier its key had last step (warm starting), so that a few passes
  // suffice.
  int rows = 0;
  contact_rows(rows, h, set, contacts, bodies, any_prescribed, tree_dofs);
  limit_rows(rows, h, set);
  cone_rows(rows, h, set);
  half_solve_rows(rows);
  delassus(rows, largest, tree_dofs);
  row_speeds(rows, bodies);
  gauss_seidel(rows, set.iterations);
  late_limit_rows(rows, h, set, bodies, largest, tree_dofs);
  if (rows > 0) apply_rows(rows, bodies);
  keep_warm(rows);
  integrate(h);
  // Kept while nothing fixed or given takes a share (docs/format.md, "Momentum kept").
  if (!fixed_root_ && !touches_fixed_ && !any_prescribed) keep_momentum(h, set.gravity);
}

int Articulation::factor_trees(std::span<FreeBody> bodies) {
  int tree_dofs = 0;  // the largest of the free bodies' trees
  for (FreeBody& b : bodies) {
    if (!b.tree) continue;
    SINEW_ASSERT(b.tree != this);
    b.tree->factor_now();
    tree_dofs = std::max(tree_dofs, b.tree->dof_count());
  }
  return tree_dofs;
}

void Articulation::free_step_rhs(double h) {
  // The right-hand side M u + h (tau - C); the implicit drives then go on the diagonal.
  const int dofs = dof_count();
  std::vector<double>& rhs = bias_;  // reused in place: C is needed only here
  std::vector<double>& m_u = scratch_;  // M u, from M's lower triangle
  std::fill(m_u.begin(), m_u.end(), 0.0);
  for (int k = 0; k < std::min(dofs, 6); ++k) {  // over the tree's pattern (m_'s rows)
    const double* row = m_.row(k);
    double mk = m_u[k];  // (only k's descendants, which come after it, add to m_u[k] too)
    for (int j = k - 1; j >= 0; --j) mk += row[j] * u_[j], m_u[j] += row[j] * u_[k];
    m_u[k] = mk + row[k] * u_[k];
  }
  double root_mu[6];  // (m_u's root six, which every joint's row adds to, summed in registers)
  for (int j = 0; j < 6; ++j) root_mu[j] = m_u[j];
  for (int k = 6; k < dofs; ++k) {  // a joint's row: its diagonal, its ancestors, the root's six
    const double* row = m_.row(k);
    const int depth = m_.depth[k];
    const int* up = anc_.data() + anc_start_[k];
    double mk = m_u[k];
    for (int m = 0; m < depth; ++m) mk += row[1 + m] * u_[up[m]], m_u[up[m]] += row[1 + m] * u_[k];
    const double* root = row + 1 + depth;
    for (int j = 5; j >= 0; --j) mk += root[j] * u_[j], root_mu[j] += root[j] * u_[k];
    m_u[k] = mk + row[0] * u_[k];
  }
  for (int j = 0; j < 6; ++j) m_u[j] = root_mu[j];
  for (int k = 0; k < dofs; ++k) rhs[k] = m_u[k] - h * rhs[k];
}

void Articulation::drive_joints(double h, std::span<const JointDrive> drives) {
  // Implicit: M (u+ - u) = h (K (target - x - h u+) - c u+), unless the spring would pull harder
  // than its cap, when it pulls with the cap.
  std::vector<double>& rhs = bias_;
  stiff_.assign(tendon_count(), 0);
  for (int t = 0; t < static_cast<int>(drives.size()); ++t) {
    const JointDrive& d = drives[t];
    SINEW_ASSERT(d.stiffness >= 0.0 && d.damping >= 0.0 && d.spring_damping >= 0.0 &&
                 d.flex_max >= 0.0 && d.ext_max >= 0.0);
    const int s = slot_[t];
    const double ahead = d.target - (theta_[s] + h * turn_rate(s));
    double stiffness = d.stiffness, torque = d.stiffness * (d.target - theta_[s]);
    double damping = d.damping + d.spring_damping;
    if (d.stiffness * ahead > d.flex_max) stiffness = 0.0, torque = d.flex_max, damping = d.damping;
    if (d.stiffness * ahead < -d.ext_max) stiffness = 0.0, torque = -d.ext_max, damping = d.damping;
    // (Whether the lock at a limit would give to it: its stiffness over the step outweighs the
    // inertia, or its torque alone would turn the joint by more than 0.01 rad in the step.)
    const double inertia = turn_inertia(s);
    stiff_[s] = h * h * stiffness > inertia || h * h * std::abs(torque) > 0.01 * inertia ? 1 : 0;
    add_turn_stiffness(s, h * (damping + h * stiffness));
    add_turn_row(s, h * torque, rhs.data());
  }
}

void Articulation::drive_root(double h) {
  // The root's drive, isotropic, so that it adds to the diagonal alone.
  std::vector<double>& rhs = bias_;
  const RootDrive& d = root_drive_;
  const Vec3 to = d.center - root_x_;
  const Vec3 turn_to = rotation_vector(d.rotation * glm::conjugate(root_q_));
  const Vec3 w(u_[3], u_[4], u_[5]);
  double ks = d.angular_stiffness, kd = d.angular_damping;
  Vec3 torque = ks * turn_to;
  // Past its cap, the turn pulls with the cap, undamped (as a drive's spring).
  const double ahead = ks * glm::length(turn_to - h * w);
  if (ahead > d.max_torque) ks = kd = 0.0, torque = d.max_torque * glm::normalize(turn_to - h * w);
  for (int k = 0; k < 3; ++k) {
    drive_diag_[k] = h * (d.damping + h * d.stiffness);
    drive_rhs_[k] = h * d.stiffness * to[k];
    drive_diag_[3 + k] = h * (kd + h * ks);
    drive_rhs_[3 + k] = h * torque[k];
  }
  for (int k = 0; k < 6; ++k) diagonal(k) += drive_diag_[k], rhs[k] += drive_rhs_[k];
}

void Articulation::lock_limits(double h, const ArticulationSettings& set) {
  // Limits: a joint at or past a limit, or about to pass it, is held there for the step by a
  // stiff implicit spring (its inertia times limit_lock over h^2), so that the factored M
  // carries the limit's torque along the chain at once: projected Gauss-Seidel over a chain of
  // limit rows, from a hand on the ground to the shoulder, converges slowly.
  std::vector<double>& rhs = bias_;
  locked_.assign(tendon_count(), 0);
  for (int t = 0; t < tendon_count() && set.limit_lock > 0.0; ++t) {  // (t: a slot)
    if (prescribed_[6 + t]) continue;
    const double next = theta_[t] + h * turn_rate(t);
    const int side = std::min(theta_[t], next) <= lo_[t] ? 0 : std::max(theta_[t], next) >= hi_[t] ? 1 : -1;
    if (side < 0) continue;
    const double gap = side == 0 ? theta_[t] - lo_[t] : hi_[t] - theta_[t];
    // The turn it is given this step (inward positive): to the limit, or from past it an
    // overrun's share back. A joint leaving its limit is held too, for this step: limits are
    // inelastic, as contacts are (a rebound off one would keep a body resting on its limits from
    // ever coming to rest).
    const double turn_by = gap >= 0.0 ? -gap : std::min(-set.correction * gap, set.max_push * h);
    const double stiffness = set.limit_lock * turn_inertia(t) / (h * h);
    add_turn_stiffness(t, h * h * stiffness);
    add_turn_row(t, h * stiffness * (side == 0 ? turn_by : -turn_by), rhs.data());
    locked_[t] = 1;
  }
}

bool Articulation::hold_prescribed(double h) {
  // Prescribed degrees of freedom take the velocity that reaches their pose; their columns of M
  // move to the right-hand side, and their rows become the identity.
  if (prescribed_[0] && !fixed_root_) {
    const Vec3 v = (prescribed_x_ - root_x_) / h;
    const Vec3 w = rotation_vector(prescribed_q_ * glm::conjugate(root_q_)) / h;
    for (int k = 0; k < 3; ++k) prescribed_u_[k] = v[k], prescribed_u_[3 + k] = w[k];
  }
  for (int s = 0; s < tendon_count(); ++s) {
    if (ball_of(s) < 0) prescribed_u_[6 + s] = (prescribed_theta_[s] - theta_[s]) / h;
  }
  for (const Ball& ball : balls_) {  // the spin that reaches its rotation in the step
    const int k = dof_[ball.bone];
    if (!prescribed_[k]) continue;
    const Vec3 spin = rotation_vector(prescribed_ball(ball) * glm::conjugate(ball.q)) / h;
    for (int i = 0; i < 3; ++i) prescribed_u_[k + i] = spin[i];
  }
  const bool any_prescribed = decouple_prescribed(bias_.data());
  for (int s = 0; s < tendon_count() && any_prescribed; ++s) {
    if (prescribed_[6 + s]) locked_[s] = 1;  // no limit rows either
  }
  return any_prescribed;
}

double Articulation::solve_free_step() {
  const int dofs = dof_count();
  std::vector<double>& rhs = bias_;
  if (fixed_root_) std::fill(rhs.begin(), rhs.begin() + 6, 0.0);
  double largest = 0.0;  // M's largest diagonal entry: the scale of its inverse's smallest
  for (int k = 0; k < dofs; ++k) largest = std::max(largest, diagonal(k));
  factor();
  solve(rhs.data());
  std::copy(rhs.begin(), rhs.end(), u_.begin());
  return largest;
}

double* Articulation::add_row(int& rows, double target, double friction, int normal, int chain,
                              int chain2, std::uint64_t key) {
  const int dofs = dof_count();
  Work& work = *work_;
  // (A shared Work may hold more rows, each of a smaller tree's length.)
  if (static_cast<int>(work.row_diag_.size()) <= rows ||
      work.row_j_.size() < static_cast<std::size_t>(rows + 1) * dofs) {
    const int n = rows + 1;
    work.row_diag_.resize(n), work.row_target_.resize(n), work.row_lambda_.resize(n), work.row_mu_.resize(n);
    work.row_normal_.resize(n), work.row_chain_.resize(n), work.row_chain2_.resize(n), work.row_key_.resize(n);
    work.row_body_.resize(n), work.row_body_dir_.resize(n), work.row_body_arm_.resize(n);
    work.row_body_dv_.resize(n), work.row_body_dw_.resize(n), work.row_tree_.resize(n), work.row_counted_.resize(n);
    work.row_j_.resize(static_cast<std::size_t>(n) * dofs);
    work.row_y_.resize(static_cast<std::size_t>(n) * dofs);
  }
  work.row_target_[rows] = target, work.row_mu_[rows] = friction, work.row_normal_[rows] = normal;
  work.row_chain_[rows] = chain, work.row_chain2_[rows] = chain2;
  work.row_key_[rows] = key;
  work.row_body_[rows] = -1;
  work.row_tree_[rows] = nullptr;
  const auto it = std::lower_bound(warm_.begin(), warm_.end(), std::make_pair(key, -1e300));
  work.row_lambda_[rows] = it != warm_.end() && it->first == key ? it->second : 0.0;
  double* j = &work.row_j_[static_cast<std::size_t>(rows++) * dofs];
  std::fill(j, j + dofs, 0.0);
  return j;
}

void Articulation::contact_rows(int& rows, double h, const ArticulationSettings& set,
                                std::span<const ArticulationContact> contacts,
                                std::span<FreeBody> bodies, bool any_prescribed, int tree_dofs) {
  for (const ArticulationContact& c : contacts) {
    const int b = c.bone, o = c.other_bone;
    const FreeBody* body = c.body >= 0 ? &bodies[c.body] : nullptr;
    SINEW_ASSERT(b >= 0 || (body && o < 0));
    Vec3 rel = b >= 0 ? v_[b] + glm::cross(w_[b], c.point - x_[b]) : Vec3(0.0);
    if (o >= 0) rel -= v_[o] + glm::cross(w_[o], c.other_point - x_[o]);
    if (body) rel -= body->velocity + glm::cross(body->spin, c.other_point - body->center);
    const double closing = glm::dot(c.normal, rel);
    // Within the margin, or near enough to close it this step at its speed in any direction: the
    // other rows' impulses (a limit, another contact) may turn the point toward the surface.
    if (c.gap - h * glm::length(rel) > set.contact_margin) continue;
    const int normal = rows, chain = b >= 0 ? chain_[b] : -1, chain2 = o >= 0 ? chain_[o] : -1;
    if (o < 0 && (!body || (body->inv_mass == 0.0 && !body->tree))) touches_fixed_ = true;
    const Vec3 t1 = any_perpendicular(c.normal), t2 = glm::cross(c.normal, t1);
    const Vec3 dirs[3] = {c.normal, t1, t2};
    // Friction only where the gap is closed, or closes this step, to within a quarter of the
    // margin: a contact still apart at the step's end pushes nothing, so it has nothing to rub
    // with.
    const int directions = c.gap + h * std::min(closing, 0.0) <= 0.25 * set.contact_margin ? 3 : 1;
    for (int d = 0; d < directions; ++d) {
      // A bounce when it would touch within the step.
      const bool hits = c.bounce > 0.0 && c.gap + h * closing <= 0.0;
      const double target =
          d == 0 ? (hits ? std::max(gap_speed(c.gap, h, set), c.bounce) : gap_speed(c.gap, h, set)) : 0.0;
      double* j = add_row(rows, target, d == 0 ? 0.0 : c.friction,
                          d == 0 ? -1 : normal, chain, chain2, 4 * c.key + d);
      if (b >= 0) point_jacobian(b, c.point, dirs[d], j);
      if (o >= 0) point_jacobian(o, c.other_point, -dirs[d], j);
      given_motion(j, any_prescribed);
      if (body) body_row(rows - 1, c, *body, -dirs[d], Vec3(0.0), tree_dofs);
    }
    // Rolling resistance, where it rubs: a row against the bone's spin relative to what it
    // touches, across the normal, along its direction as the step begins.
    if (directions < 3 || !(set.rolling_friction > 0.0) || b < 0) continue;
    Vec3 roll = w_[b] - (o >= 0 ? w_[o] : body ? body->spin : Vec3(0.0));
    roll -= c.normal * glm::dot(roll, c.normal);
    const double rate = glm::length(roll);
    if (!(rate > 1e-9)) continue;
    const Vec3 axis = roll / rate;
    double* j = add_row(rows, 0.0, set.rolling_friction * radius_[b], normal, chain, chain2, 4 * c.key + 3);
    angular_jacobian(b, axis, j);
    if (o >= 0) angular_jacobian(o, -axis, j);
    given_motion(j, any_prescribed);
    if (body) body_row(rows - 1, c, *body, Vec3(0.0), -axis, tree_dofs);
  }
}

void Articulation::given_motion(double* j, bool any_prescribed) {
  // Prescribed motion is given: its part of the row's velocity moves to the target.
  if (!any_prescribed) return;
  Work& work = *work_;
  const int rows = static_cast<int>(j - work.row_j_.data()) / dof_count() + 1;
  for (int k = 0; k < dof_count(); ++k) {
    if (prescribed_[k] && j[k] != 0.0) work.row_target_[rows - 1] -= j[k] * prescribed_u_[k], j[k] = 0.0;
  }
}

void Articulation::body_row(int r, const ArticulationContact& c, const FreeBody& body,
                            const Vec3& f, const Vec3& torque, int tree_dofs) {
  // Its motion counts in the row's speed, and an immovable one takes no push.
  Work& work = *work_;
  const Vec3 t = glm::cross(c.other_point - body.center, f) + torque;
  work.row_body_[r] = c.body;
  work.row_counted_[r] = c.bone >= 0;
  work.row_body_dir_[r] = f;
  work.row_body_arm_[r] = t;
  work.row_body_dv_[r] = body.inv_mass * f;
  work.row_body_dw_[r] = body.inv_inertia * t;
  if (body.tree) {  // its part of the row, half-solved in its tree
    const int rows = r + 1;
    work.row_tree_[r] = body.tree;
    if (work.row_z_.size() < static_cast<std::size_t>(rows) * tree_dofs) {
      work.row_z_.resize(static_cast<std::size_t>(std::max(rows, 64)) * tree_dofs);
    }
    body.tree->half_solved_jacobian(body.tree_bone, c.other_point, f, torque,
                                    &work.row_z_[static_cast<std::size_t>(r) * tree_dofs]);
  }
}

void Articulation::limit_rows(int& rows, double h, const ArticulationSettings& set) {
  limit_row_.assign(tendon_count(), 0);
  for (int t = 0; t < tendon_count(); ++t) {  // (t: a slot)
    const int k = 6 + t;
    // A joint held by its lock takes no row, unless it is a turn of a joint of several degrees
    // of freedom whose drive the lock's spring would give to (stiff_: a twist's inertia is
    // small beside its muscles): it takes a row as well.
    if (locked_[t] && (prescribed_[k] || dofs_[dof_bone_[k]] == 1 || !stiff_[t])) continue;
    const double next = theta_[t] + h * turn_rate(t);
    for (int side = 0; side < 2; ++side) {
      // Within the margin now or after the free step: the contacts' pushes may turn it further.
      const double gap = side == 0 ? theta_[t] - lo_[t] : hi_[t] - theta_[t];
      const double gap_next = side == 0 ? next - lo_[t] : hi_[t] - next;
      if (std::min(gap, gap_next) > set.limit_margin) continue;
      limit_row(rows, t, side, gap, h, set);
    }
  }
}

void Articulation::limit_row(int& rows, int t, int side, double gap, double h,
                             const ArticulationSettings& set) {
  const int k = 6 + t, chain = dof_[dof_bone_[k]] + dofs_[dof_bone_[k]] - 1;  // (a ball's last)
  const std::uint64_t key = ~std::uint64_t{0} - (2 * static_cast<std::uint64_t>(t) + side);
  add_turn_row(t, side == 0 ? 1.0 : -1.0, add_row(rows, gap_speed(gap, h, set), 0.0, -1, chain, -1, key));
  limit_row_[t] = 1;
}

void Articulation::late_limit_rows(int& rows, double h, const ArticulationSettings& set,
                                   std::span<const FreeBody> bodies, double largest, int tree_dofs) {
  if (rows == 0 || set.iterations == 0) return;
  std::vector<double>& du = scratch_;  // the rows' change of the velocities
  rows_impulse(rows, du);
  solve(du.data());
  const int before = rows;
  for (int t = 0; t < tendon_count(); ++t) {
    if (limit_row_[t] || locked_[t] || prescribed_[6 + t]) continue;
    const double next = theta_[t] + h * (turn_rate(t) + turn_rate(t, du.data()));
    if (next < lo_[t]) limit_row(rows, t, 0, theta_[t] - lo_[t], h, set);
    if (next > hi_[t]) limit_row(rows, t, 1, hi_[t] - theta_[t], h, set);
  }
  if (rows == before) return;
  half_solve_rows(rows);
  delassus(rows, largest, tree_dofs);
  row_speeds(rows, bodies);
  gauss_seidel(rows, set.iterations);
}

void Articulation::cone_rows(int& rows, double h, const ArticulationSettings& set) {
  // A cone's swing s = (f1, f2) stays within |s| <= cone: near its edge (within the limit margin
  // now or after the free step), one row holds it from passing the edge's tangent where the free
  // step would cross it (or, leaving the cone, where it is): n . s <= cone, n the unit swing
  // there, a convex disc's supporting line, so the row never holds it from a point inside.
  Work& work = *work_;
  for (std::size_t c = 0; c < cone_.size(); ++c) {
    const int s1 = cone_slot_[c], k1 = 6 + s1, b = dof_bone_[k1], last = dof_[b] + dofs_[b] - 1;
    const double f1 = theta_[s1], f2 = theta_[s1 + 1];
    const double n1 = f1 + h * turn_rate(s1), n2 = f2 + h * turn_rate(s1 + 1);
    const double now = std::hypot(f1, f2), next = std::hypot(n1, n2), far = std::max(now, next);
    // (At the centre, with no direction, only a cone narrower than the margin is near.)
    if (cone_[c] - far > set.limit_margin || !(far > 1e-12)) continue;
    const bool ahead = next >= now;
    const double e1 = (ahead ? n1 : f1) / far, e2 = (ahead ? n2 : f2) / far;
    const double gap = cone_[c] - (e1 * f1 + e2 * f2);
    const std::uint64_t key = ~std::uint64_t{0} - (2 * static_cast<std::uint64_t>(tendon_count()) + c);
    double* j = add_row(rows, gap_speed(gap, h, set), 0.0, -1, last, -1, key);
    add_turn_row(s1, -e1, j);
    add_turn_row(s1 + 1, -e2, j);
    for (int k = k1; k <= last; ++k) {  // prescribed motion is given: its part moves to the target
      if (prescribed_[k]) work.row_target_[rows - 1] -= j[k] * prescribed_u_[k], j[k] = 0.0;
    }
  }
}

void Articulation::half_solve_rows(int rows) {
  // The rows' coupled effective masses, the Delassus matrix A = J M^-1 J^T: from y = L^-T J^T,
  // which keeps J's sparsity, A = y^T D^-1 y. Gauss-Seidel then runs on the multipliers and
  // the rows' speeds alone, and the velocities take one solve at the end.
  const int dofs = dof_count();
  Work& work = *work_;
  const std::vector<double>& inv_d = inv_diag_;
  // Each row's support (where J, and so y, may be nonzero): the root's six and its chains.
  work.row_yd_.resize(work.row_y_.size());
  work.row_support_.resize(work.row_y_.size());
  work.row_support_size_.resize(rows);
  for (int r = 0; r < rows; ++r) {
    const double* j = &work.row_j_[static_cast<std::size_t>(r) * dofs];
    double* y = &work.row_y_[static_cast<std::size_t>(r) * dofs];
    double* yd = &work.row_yd_[static_cast<std::size_t>(r) * dofs];
    int* support = &work.row_support_[static_cast<std::size_t>(r) * dofs];
    // The union of its two chains, each degree once: parents come first, so stepping the deeper
    // of the two up its chain meets their common part.
    int n = 0;
    for (int a = work.row_chain_[r], b = work.row_chain2_[r]; a >= 6 || b >= 6;) {
      const int k = std::max(a, b);
      support[n++] = k;
      if (a == k) a = lambda_[a];
      if (b == k) b = lambda_[b];
    }
    for (int k = 5; k >= 0 && (work.row_chain_[r] >= 0 || work.row_chain2_[r] >= 0); --k) support[n++] = k;
    work.row_support_size_[r] = n;
    // y = L^-T J^T over the support alone (in its order, deepest first: each degree passes its
    // value to its ancestors, which follow it there), and D^-1 y.
    std::copy(j, j + dofs, y);
    backward_hinges(support, std::max(n - 6, 0), y);
    if (n >= 6) backward_root(y);
    std::fill(yd, yd + dofs, 0.0);  // (the entries a dot with another row's support may read)
    for (int m = 0; m < n; ++m) yd[support[m]] = y[support[m]] * inv_d[support[m]];
  }
}

glm::dmat3 Articulation::point_inverse_mass(int bone, const Vec3& p) {
  // A row's entries of the Delassus matrix, one row a world axis: y_i^T D^-1 y_j, y = L^-T J^T.
  factor_now();
  const int dofs = dof_count();
  std::vector<double> y(3 * static_cast<std::size_t>(dofs));
  for (int i = 0; i < 3; ++i) {
    Vec3 axis(0.0);
    axis[i] = 1.0;
    half_solved_jacobian(bone, p, axis, Vec3(0.0), &y[static_cast<std::size_t>(i) * dofs]);
  }
  glm::dmat3 out(0.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) {
      const double* yi = &y[static_cast<std::size_t>(i) * dofs];
      const double* yj = &y[static_cast<std::size_t>(j) * dofs];
      double a = 0.0;
      for (int k = 0; k < dofs; ++k) a += yi[k] * yj[k] * inv_diag_[k];
      out[i][j] = out[j][i] = a;
    }
  }
  return out;
}

void Articulation::delassus(int rows, double largest, int tree_dofs) {
  const int dofs = dof_count();
  Work& work = *work_;
  work.delassus_.resize(static_cast<std::size_t>(rows) * rows);
  const double drop = 1e-9 / largest;  // (a row is dropped below drop x |J|^2)
  auto A = [&](int r, int c) -> double& { return work.delassus_[static_cast<std::size_t>(r) * rows + c]; };
  for (int r = 0; r < rows; ++r) {
    const double* yd = &work.row_yd_[static_cast<std::size_t>(r) * dofs];
    for (int c = 0; c <= r; ++c) {
      const double* y = &work.row_y_[static_cast<std::size_t>(c) * dofs];
      const int* support = &work.row_support_[static_cast<std::size_t>(c) * dofs];
      double a = 0.0;
      // (Over its support: its chains' hinges, then the root's six, 5 to 0, a fixed run.)
      const int count = work.row_support_size_[c];
      for (int m = 0; m < count - 6; ++m) a += yd[support[m]] * y[support[m]];
      if (count >= 6) {
        for (int k = 5; k >= 0; --k) a += yd[k] * y[k];
      }
      if (c == r) {
        // A row that barely moves anything (a fixed root's contact along a hinge axis) would
        // take an unbounded impulse: it is dropped.
        const double* j = &work.row_j_[static_cast<std::size_t>(r) * dofs];
        double jj = 0.0;
        for (int m = 0; m < work.row_support_size_[r]; ++m) jj += j[support[m]] * j[support[m]];
        if (!(a > drop * jj)) a = 0.0;
      }
      if (work.row_tree_[r] && work.row_tree_[r] == work.row_tree_[c]) {  // through the other tree: z^T D^-1 z
        const Articulation& o = *work.row_tree_[r];
        const double* zr = &work.row_z_[static_cast<std::size_t>(r) * tree_dofs];
        const double* zc = &work.row_z_[static_cast<std::size_t>(c) * tree_dofs];
        const int n = o.dof_count();
        for (int k = 0; k < n; ++k) a += zr[k] * zc[k] * o.inv_diag_[k];
      } else if (!work.row_tree_[r] && work.row_body_[r] >= 0 && work.row_body_[r] == work.row_body_[c]) {
        a += glm::dot(work.row_body_dir_[r], work.row_body_dv_[c]) + glm::dot(work.row_body_arm_[r], work.row_body_dw_[c]);
      }
      A(r, c) = A(c, r) = a;
    }
  }
}

void Articulation::row_speeds(int rows, std::span<const FreeBody> bodies) {
  // Each row's speed: J u with the free step's velocities, less its free body's motion along
  // it, then with the warm start's multipliers.
  const int dofs = dof_count();
  Work& work = *work_;
  auto A = [&](int r, int c) -> double& { return work.delassus_[static_cast<std::size_t>(r) * rows + c]; };
  work.row_speed_.resize(rows);
  work.row_inv_diag_.resize(rows);
  for (int r = 0; r < rows; ++r) {
    work.row_diag_[r] = A(r, r);
    if (!(work.row_diag_[r] > 0.0)) work.row_lambda_[r] = 0.0;
    work.row_inv_diag_[r] = work.row_diag_[r] > 0.0 ? 1.0 / work.row_diag_[r] : 0.0;
    const double* j = &work.row_j_[static_cast<std::size_t>(r) * dofs];
    const int* support = &work.row_support_[static_cast<std::size_t>(r) * dofs];
    double v = 0.0;
    for (int m = 0; m < work.row_support_size_[r]; ++m) v += j[support[m]] * u_[support[m]];
    if (work.row_body_[r] >= 0) {
      const FreeBody& fb = bodies[work.row_body_[r]];
      v += glm::dot(work.row_body_dir_[r], fb.velocity) + glm::dot(work.row_body_arm_[r], fb.spin);
    }
    work.row_speed_[r] = v;
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < rows; ++c) work.row_speed_[r] += A(r, c) * work.row_lambda_[c];
  }
}

void Articulation::gauss_seidel(int rows, int iterations) {
  // Symmetric Gauss-Seidel: odd passes run backward, so that a push spreads both ways between
  // the contacts (first) and the limits (after them).
  // A sweep that changes no row's speed by more than 1e-6 m/s (rad/s) ends them: a resting
  // body's warm start is already its answer.
  Work& work = *work_;
  for (int it = 0; it < iterations && rows > 0; ++it) {
    double largest_change = 0.0;
    for (int pass = 0; pass < rows; ++pass) {
      const int r = it % 2 == 1 ? rows - 1 - pass : pass;
      if (!(work.row_diag_[r] > 0.0)) continue;
      double lambda = work.row_lambda_[r] + (work.row_target_[r] - work.row_speed_[r]) * work.row_inv_diag_[r];
      if (work.row_normal_[r] < 0) {
        lambda = std::max(lambda, 0.0);
      } else {
        const double bound = std::max(work.row_mu_[r], 0.0) * work.row_lambda_[work.row_normal_[r]];
        lambda = std::clamp(lambda, -bound, bound);
      }
      const double delta = lambda - work.row_lambda_[r];
      if (delta == 0.0) continue;
      work.row_lambda_[r] = lambda;
      largest_change = std::max(largest_change, std::abs(delta) * work.row_diag_[r]);
      const double* column = &work.delassus_[static_cast<std::size_t>(r) * rows];  // A is symmetric
      for (int c = 0; c < rows; ++c) work.row_speed_[c] += column[c] * delta;
    }
    if (largest_change < 1e-6) break;
  }
}

void Articulation::rows_impulse(int rows, std::vector<double>& out) {
  const int dofs = dof_count();
  const Work& work = *work_;
  std::fill(out.begin(), out.end(), 0.0);
  for (int r = 0; r < rows; ++r) {
    if (work.row_lambda_[r] == 0.0) continue;
    const double* j = &work.row_j_[static_cast<std::size_t>(r) * dofs];
    const int* support = &work.row_support_[static_cast<std::size_t>(r) * dofs];
    for (int m = 0; m < work.row_support_size_[r]; ++m) out[support[m]] += j[support[m]] * work.row_lambda_[r];
  }
}

void Articulation::apply_rows(int rows, std::span<FreeBody> bodies) {
  // The velocities: u += M^-1 J^T lambda, and the free bodies' share.
  const int dofs = dof_count();
  Work& work = *work_;
  std::vector<double>& impulse = scratch_;
  rows_impulse(rows, impulse);
  for (int r = 0; r < rows; ++r) {
    if (work.row_lambda_[r] == 0.0) continue;
    if (work.row_body_[r] >= 0 && work.row_counted_[r]) {
      FreeBody& fb = bodies[work.row_body_[r]];
      if (!fb.tree) {
        fb.velocity += work.row_body_dv_[r] * work.row_lambda_[r];
        fb.spin += work.row_body_dw_[r] * work.row_lambda_[r];
      }
      fb.impulse += work.row_body_dir_[r] * work.row_lambda_[r];
      fb.angular_impulse += work.row_body_arm_[r] * work.row_lambda_[r];
    }
  }
  for (int k = 0; k < 6; ++k) outside_[k] = impulse[k];  // (what the rows gave the root: from outside)
  solve(impulse.data());
  for (int k = 0; k < dofs; ++k) u_[k] += impulse[k];
}

void Articulation::keep_warm(int rows) {
  const Work& work = *work_;
  warm_next_.clear();
  for (int r = 0; r < rows; ++r) warm_next_.emplace_back(work.row_key_[r], work.row_lambda_[r]);
  std::sort(warm_next_.begin(), warm_next_.end());
  for (std::size_t r = 1; r < warm_next_.size(); ++r) {
    SINEW_ASSERT(warm_next_[r - 1].first != warm_next_[r].first);  // (keys name one row each)
  }
  warm_.swap(warm_next_);
}

void Articulation::integrate(double h) {
  // Positions from the new velocities (semi-implicit Euler); prescribed ones exactly.
  if (prescribed_[0] && !fixed_root_) {
    root_x_ = prescribed_x_;
    root_q_ = prescribed_q_;
  } else if (!fixed_root_) {
    root_x_ += h * Vec3(u_[0], u_[1], u_[2]);
    turn(root_q_, h * Vec3(u_[3], u_[4], u_[5]));
  }
  for (int s = 0; s < tendon_count(); ++s) {
    if (ball_of(s) < 0) theta_[s] = prescribed_[6 + s] ? prescribed_theta_[s] : theta_[s] + h * u_[6 + s];
  }
  for (Ball& ball : balls_) {  // turned by its spin over the step, its flexions read off it
    const int k = dof_[ball.bone];
    if (prescribed_[k]) {
      ball.q = prescribed_ball(ball);
    } else {
      turn(ball.q, h * Vec3(u_[k], u_[k + 1], u_[k + 2]));
    }
    turns_from_ball(ball);
  }
  kinematics();
}

}  // namespace sinew
