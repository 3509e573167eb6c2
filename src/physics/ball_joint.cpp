#include "ball_joint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "body_math.hpp"
#include "sinew/core/solver.hpp"

namespace sinew {

bool ball_joint(const Rig& rig, int bone, BallJoint& out) {
  const int count = rig.bone_dof_count[bone];
  if (count < 2) return false;
  out = BallJoint{};
  out.bone = bone;
  const int first = rig.bone_dof_start[bone];
  const Vec3 v = glm::normalize(rig.bone_rest_end[bone] - rig.bone_rest_start[bone]);
  int bends = 0;
  for (int k = first; k < first + count; ++k) {
    const int t = rig.bone_dofs[k];
    const int slot = rig.tendon_kind[t] == DofKind::twist ? 2 : bends++;
    out.tendon[slot] = t;
    out.axis[slot] = rig.tendon_axis[t];
    out.lo[slot] = min_flexion(rig, t);
    out.hi[slot] = max_flexion(rig, t);
  }
  // The turns it lacks, held at 0: a second one square to the first and to the bone, the twist.
  if (out.tendon[1] < 0) out.axis[1] = glm::normalize(glm::cross(v, out.axis[0]));
  if (out.tendon[2] < 0) out.axis[2] = v;
  for (int s = 0; s < 3; ++s) out.mid[s] = 0.5 * (out.lo[s] + out.hi[s]);
  for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
    if (rig.cone_bone[c] == bone) out.cone = rig.cone_angle[c];
  }
  return true;
}

TurnQuats turn_quats(const BallJoint& j, const Turns& f) {
  return {axis_angle(j.axis[0], f[0]), axis_angle(j.axis[1], f[1]), axis_angle(j.axis[2], f[2])};
}

Quat compose(const TurnQuats& q) { return glm::normalize(glm::normalize(q[0] * q[1]) * q[2]); }

namespace {

// How far f lies past the limits and the cone, rad summed over the slots.
double excess(const BallJoint& j, const Turns& f) {
  double e = 0.0;
  for (int s = 0; s < 3; ++s) e += std::max({j.lo[s] - f[s], f[s] - j.hi[s], 0.0});
  if (j.cone > 0.0) e += std::max(std::hypot(f[0], f[1]) - j.cone, 0.0);
  return e;
}

}  // namespace

namespace {

// The turn by an angle about unit axis a from the angle's cosine and sine (no trigonometry):
// the half angle's by the half-angle formulas, the one of cos(h) >= 0.
Quat turn_of(const Vec3& a, double c, double s) {
  const double ch = std::sqrt(std::max(0.5 * (1.0 + c), 0.0));
  const double sh = ch > 0.5 ? 0.5 * s / ch : std::copysign(std::sqrt(std::max(0.5 * (1.0 - c), 0.0)), s);
  return Quat(ch, sh * a.x, sh * a.y, sh * a.z);
}

}  // namespace

Turns decompose(const BallJoint& j, const Quat& rel, const Turns* near) {
  // The end bone's direction d = rel v fixes the first two turns: Q(a1, f1) Q(a2, f2) v = d.
  // Q(a2, s) v runs over a circle, p0 + cos s ec + sin s es; a turn about a1 keeps a1 . d, so
  // A cos s + B sin s = C, two solutions s = phi -+ x. Each gives f1, the turn about a1 taking
  // Q(a2, s) v to d, and f3, the twist about v that is left. (The cosines and sines of phi, x,
  // s and f1 come from the vectors, without trigonometry but the three angles' atan2.)
  const Vec3& a1 = j.axis[0];
  const Vec3& a2 = j.axis[1];
  const Vec3& v = j.axis[2];
  const Vec3 d = rel * v;
  const Vec3 p0 = glm::dot(a2, v) * a2, ec = v - p0, es = glm::cross(a2, v);
  const double A = glm::dot(a1, ec), B = glm::dot(a1, es), ad = glm::dot(a1, d);
  const double C = ad - glm::dot(a1, p0);
  const double rho = std::hypot(A, B);  // > 0: a1 and a2 are not parallel
  const double cphi = rho > 0.0 ? A / rho : 1.0, sphi = rho > 0.0 ? B / rho : 0.0;
  // (an unreachable direction, |C| > rho, takes the nearest s)
  const double cx = rho > 0.0 ? std::clamp(C / rho, -1.0, 1.0) : 0.0;
  const double sx = std::sqrt(std::max(1.0 - cx * cx, 0.0));
  Turns best{};
  double best_excess = std::numeric_limits<double>::infinity(), best_spread = best_excess;
  for (const double side : {1.0, -1.0}) {
    const double cs = cphi * cx - side * sphi * sx, ss = sphi * cx + side * cphi * sx;
    const Vec3 u = p0 + cs * ec + ss * es;
    const double y1 = glm::dot(a1, glm::cross(u, d)), x1 = glm::dot(u, d) - glm::dot(a1, u) * ad;
    const double n1 = std::hypot(x1, y1);
    const Quat q1 = n1 > 0.0 ? turn_of(a1, x1 / n1, y1 / n1) : Quat(1, 0, 0, 0);
    const Quat r = glm::conjugate(q1 * turn_of(a2, cs, ss)) * rel;
    const double f1 = std::atan2(y1, x1), f2 = std::atan2(ss, cs);
    const double f3 = 2.0 * std::atan2(glm::dot(Vec3(r.x, r.y, r.z), v), r.w);
    const Turns f{about_mid(f1, j.mid[0]), about_mid(f2, j.mid[1]), about_mid(f3, j.mid[2])};
    const double e = excess(j, f);
    double spread = 0.0;
    for (int k = 0; k < 3; ++k) spread += std::abs(f[k] - (near ? (*near)[k] : j.mid[k]));
    if (e < best_excess || (e == best_excess && spread < best_spread)) {
      best = f, best_excess = e, best_spread = spread;
    }
  }
  return best;
}

Turns held(const BallJoint& j, const Turns& f) {
  Turns g{};
  for (int s = 0; s < 3; ++s) g[s] = std::clamp(f[s], j.lo[s], j.hi[s]);
  if (j.cone > 0.0) {
    const double swing = std::hypot(g[0], g[1]);
    if (swing > j.cone) {  // onto the cone's edge, toward the rest pose
      const double k = j.cone / swing;
      g[0] *= k;
      g[1] *= k;
    }
  }
  return g;
}

Turns nearest_held(const BallJoint& j, const Turns& f) {
  bool inside = true;
  for (int s = 0; s < 3; ++s) inside = inside && f[s] >= j.lo[s] && f[s] <= j.hi[s];
  if (inside) return held(j, f);  // (the cone alone)
  // Near the turns f, the rotation moves by sum_k d_k w_k for small changes d (w_k the carried
  // axes): the change within the limits, lo - f <= d <= hi - f, that moves it least minimises
  // d' G d, G = W'W, a convex quadratic in at most three unknowns. Its minimum has some set of
  // them at a bound and the rest free (solving G_FF d_F = -G_FN d_N): every set is tried (at
  // most 27) and the best within the bounds taken. Clamping each turn alone would be far from
  // it near gimbal lock, where turns about the first and the third axis move the bone alike.
  const std::array<Vec3, 3> w = carried_axes(j, f);
  double G[3][3], lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) G[a][b] = glm::dot(w[a], w[b]);
    lo[a] = j.lo[a] - f[a], hi[a] = j.hi[a] - f[a];
  }
  double best[3] = {0.0, 0.0, 0.0}, best_value = std::numeric_limits<double>::infinity();
  // First (combo -1) the slots outside their bounds held at the bound each passed, the others
  // free: taken if it is a minimum (its free slots within their bounds, and no bound slot's
  // (G d)_k pulling it back inside), as it is unless the free slots run into a bound.
  int first_state = 0;
  for (int a = 2; a >= 0; --a) first_state = 3 * first_state + (f[a] < j.lo[a] ? 1 : f[a] > j.hi[a] ? 2 : 0);
  for (int combo = -1; combo < 27; ++combo) {
    int state[3];  // 0 free, 1 at the lower bound, 2 at the upper
    int free[3], nfree = 0;
    double d[3];
    bool skip = false;
    for (int a = 0, c = combo < 0 ? first_state : combo; a < 3; ++a, c /= 3) {
      state[a] = c % 3;
      if (j.lo[a] == j.hi[a] && state[a] != 1) skip = true;  // a fixed turn: one bound
      if (state[a] == 0) free[nfree++] = a;
      d[a] = state[a] == 1 ? lo[a] : hi[a];
    }
    if (combo >= 0 && (skip || nfree == 3)) continue;  // (all free: d = 0, outside)
    // G_FF d_F = -G_FN d_N, one or two unknowns.
    double rhs[2] = {0.0, 0.0};
    for (int k = 0; k < nfree; ++k) {
      for (int a = 0; a < 3; ++a) {
        if (state[a] != 0) rhs[k] -= G[free[k]][a] * d[a];
      }
    }
    if (nfree == 1) {
      d[free[0]] = rhs[0] / G[free[0]][free[0]];
    } else if (nfree == 2) {
      const double g00 = G[free[0]][free[0]], g01 = G[free[0]][free[1]], g11 = G[free[1]][free[1]];
      const double det = g00 * g11 - g01 * g01;
      if (!(det > 1e-12)) continue;  // dependent axes: another set reaches the same minimum
      d[free[0]] = (g11 * rhs[0] - g01 * rhs[1]) / det;
      d[free[1]] = (g00 * rhs[1] - g01 * rhs[0]) / det;
    }
    bool within = true;
    for (int k = 0; k < nfree; ++k) {
      const int a = free[k];
      within = within && d[a] >= lo[a] - 1e-12 && d[a] <= hi[a] + 1e-12;
    }
    if (!within) continue;
    double value = 0.0;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) value += d[a] * G[a][b] * d[b];
    }
    if (value < best_value) {
      best_value = value;
      for (int a = 0; a < 3; ++a) best[a] = d[a];
    }
    if (combo < 0) {  // a minimum: every bound slot's multiplier of the right sign
      bool minimum = true;
      for (int a = 0; a < 3; ++a) {
        const double pull = G[a][0] * d[0] + G[a][1] * d[1] + G[a][2] * d[2];
        if (j.lo[a] == j.hi[a]) continue;  // a fixed turn pulls either way
        if ((state[a] == 1 && pull < -1e-12) || (state[a] == 2 && pull > 1e-12)) minimum = false;
      }
      if (minimum) break;
    }
  }
  if (!(best_value < std::numeric_limits<double>::infinity())) return held(j, f);
  return held(j, {f[0] + best[0], f[1] + best[1], f[2] + best[2]});
}

std::array<Vec3, 3> carried_axes(const BallJoint& j, const TurnQuats& q) {
  return {j.axis[0], q[0] * j.axis[1], (q[0] * q[1]) * j.axis[2]};
}

std::array<Vec3, 3> turn_gradients(const std::array<Vec3, 3>& w) {
  const double det = glm::dot(w[0], glm::cross(w[1], w[2]));
  const double held = std::copysign(std::max(std::abs(det), kGimbalFloor), det);
  return {glm::cross(w[1], w[2]) / held, glm::cross(w[2], w[0]) / held, glm::cross(w[0], w[1]) / held};
}

}  // namespace sinew
