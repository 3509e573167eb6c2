// The xpbd solver (Müller et al. 2020): each group's passes, the substeps, the joints and
// muscles as constraints, joint damping, and the positional and angular corrections they share.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "body_math.hpp"
#include "world_impl.hpp"

namespace sinew {

void World::Impl::refresh_inertia(int i) {
  if (b_.inv_mass[i] == 0.0) {
    b_.inv_inertia_world[i] = glm::dmat3(0.0);
    return;
  }
  const glm::dmat3 R = glm::mat3_cast(b_.q[i]);
  glm::dmat3 D(0.0);
  D[0][0] = b_.inv_inertia[i].x, D[1][1] = b_.inv_inertia[i].y, D[2][2] = b_.inv_inertia[i].z;
  b_.inv_inertia_world[i] = R * D * glm::transpose(R);
}

double World::Impl::generalized_inv_mass(int i, const Vec3& r, const Vec3& n) const {
  if (i < 0 || b_.inv_mass[i] == 0.0) return 0.0;
  const Vec3 rn = glm::cross(r, n);
  return b_.inv_mass[i] + glm::dot(rn, inv_inertia_times(i, rn));
}

double World::Impl::angular_inv_mass(int i, const Vec3& n) const {
  if (i < 0 || b_.inv_mass[i] == 0.0) return 0.0;
  return glm::dot(n, inv_inertia_times(i, n));
}

double World::Impl::positional(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& corr,
                         double alpha, double max_lambda) {
  const double c = glm::length(corr);
  if (c < kTiny) return 0.0;
  const Vec3 n = corr / c;
  // Each moving body's I^-1 (r x n) serves both its generalized inverse mass and its turn.
  const bool move1 = b1 >= 0 && b_.inv_mass[b1] > 0.0, move2 = b2 >= 0 && b_.inv_mass[b2] > 0.0;
  Vec3 rn1(0.0), rn2(0.0), i1(0.0), i2(0.0);
  double w = 0.0;
  if (move1) {
    rn1 = glm::cross(r1, n);
    i1 = inv_inertia_times(b1, rn1);
    w += b_.inv_mass[b1] + glm::dot(rn1, i1);
  }
  if (move2) {
    rn2 = glm::cross(r2, n);
    i2 = inv_inertia_times(b2, rn2);
    w += b_.inv_mass[b2] + glm::dot(rn2, i2);
  }
  if (w + alpha <= 0.0) return 0.0;
  double lambda = c / (w + alpha);
  if (max_lambda >= 0.0) lambda = std::min(lambda, max_lambda);
  const Vec3 p = lambda * n;
  if (move2) {
    b_.x[b2] += p * b_.inv_mass[b2];
    turn(b_.q[b2], lambda * i2);
  }
  if (move1) {
    b_.x[b1] -= p * b_.inv_mass[b1];
    turn(b_.q[b1], -lambda * i1);
  }
  return lambda;
}

double World::Impl::angular(int b1, int b2, const Vec3& corr, double alpha, double max_lambda) {
  const double theta = glm::length(corr);
  if (theta < kTiny) return 0.0;
  const Vec3 n = corr / theta;
  const bool move1 = b1 >= 0 && b_.inv_mass[b1] > 0.0, move2 = b2 >= 0 && b_.inv_mass[b2] > 0.0;
  Vec3 i1(0.0), i2(0.0);  // I^-1 n of each moving body: its inverse mass about n, and its turn
  double w = 0.0;
  if (move1) {
    i1 = inv_inertia_times(b1, n);
    w += glm::dot(n, i1);
  }
  if (move2) {
    i2 = inv_inertia_times(b2, n);
    w += glm::dot(n, i2);
  }
  if (w + alpha <= 0.0) return 0.0;
  double lambda = theta / (w + alpha);
  if (max_lambda >= 0.0) lambda = std::min(lambda, max_lambda);
  if (move2) turn(b_.q[b2], lambda * i2);
  if (move1) turn(b_.q[b1], -lambda * i1);
  return lambda;
}

void World::Impl::solve_character(int c, double h, bool springs, bool backward) {
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const double h2 = h * h;
  const int n = r.bone_count();
  // Alternate passes run leaves-first: symmetric Gauss-Seidel spreads a hit along the chain
  // both ways and converges faster.
  for (int k = 0; k < n; ++k) {
    const int bone = backward ? n - 1 - k : k;
    const int i = C.first + bone;
    const double wgt = b_.blend[i];
    // Partly animated bones are pulled toward the animation (compliance grows with weight).
    if (springs && wgt > 0.0 && wgt < 1.0 && b_.inv_mass[i] > 0.0) {
      const double alpha = wgt / (1.0 - wgt) * kAnimatedCompliance / h2;
      positional(-1, Vec3(0.0), i, Vec3(0.0), b_.target_x[i] - b_.x[i], alpha);
      angular(-1, i, rotvec(b_.target_q[i] * glm::conjugate(b_.q[i])), alpha);
    }
    const int pb = r.bone_parent[bone];
    if (pb < 0) {
      // Balance, the "hand of god" of game ragdolls: a living body's root turns toward the
      // animated root, with a torque that a hard enough hit overcomes; past balance_angle the
      // body has fallen and stops trying.
      const double tau = balance_torque(C);
      if (springs && tau > 0.0 && wgt == 1.0 && b_.inv_mass[i] > 0.0 && !fallen(i, Solver::xpbd)) {
        const Vec3 err = rotvec(b_.target_q[i] * glm::conjugate(b_.q[i]));
        angular(-1, i, err, settings_.drive_angle / (tau * h2), tau * h2);
      }
      continue;
    }
    const int p = C.first + pb;
    if (b_.inv_mass[i] == 0.0 && b_.inv_mass[p] == 0.0) continue;
    // The joint: the child's start stays on the parent's end.
    const Vec3 rp = half_axis(p);
    const Vec3 rc = -half_axis(i);
    positional(p, rp, i, rc, (b_.x[p] + rp) - (b_.x[i] + rc), 0.0);
    const int t = r.bone_tendon[bone];
    if (t < 0) {  // no tendon: a rigid joint
      angular(p, i, rotvec(b_.q[p] * C.weld[bone] * glm::conjugate(b_.q[i])), 0.0);
      continue;
    }
    if (C.ball_of[bone] >= 0) {
      solve_ball(c, C.balls[C.ball_of[bone]], h, springs);
      continue;
    }
    // The hinge: the child's copy of the axis lines up with the parent's.
    const Vec3 ap = b_.q[p] * C.axis_start[t], ac = b_.q[i] * C.axis_end[t];
    angular(p, i, glm::cross(ac, ap), 0.0);
    // The limits hold whatever the tone.
    if (!springs && surely_within_limits(c, t)) continue;  // nothing more to do this pass
    const double f = flexion(c, t);
    const double fmin = min_flexion(r, t), fmax = max_flexion(r, t);
    const Vec3 axis = b_.q[p] * C.axis_start[t];
    if (f < fmin) {
      angular(p, i, (fmin - f) * axis, 0.0);
    } else if (f > fmax) {
      angular(p, i, (fmax - f) * axis, 0.0);
    } else if (springs) {
      // The muscles: a spring toward the driver's angle, no stronger than they are (compliant,
      // so applied once a substep: XPBD's first pass from lambda = 0).
      const double err = C.driver->state().flexion[t] - f;
      const double tau = err > 0.0 ? C.drive_flex[t] : C.drive_ext[t];
      if (tau > 0.0) {
        const double stiffness = tau / settings_.drive_angle;
        angular(p, i, err * axis, 1.0 / (stiffness * h2), tau * h2);
      }
    }
  }
}

void World::Impl::solve_ball(int c, const BallJoint& j, double h, bool springs) {
  // The joint's turns from its bones' relative rotation; what it lacks, and what lies past a
  // limit or the cone, is one hard turn of the child onto the nearest pose it allows.
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const int p = C.first + r.bone_parent[j.bone], i = C.first + j.bone;
  const Turns f = ball_turns(c, j);
  const Turns g = nearest_held(j, f);
  // (A change below 1e-12 rad, a lacking turn's rounding, turns nothing: angular() skips it.)
  if (std::max({std::abs(g[0] - f[0]), std::abs(g[1] - f[1]), std::abs(g[2] - f[2])}) > 1e-12) {
    const Quat goal = joint_frame(c, j.bone) * compose(j, g) * r.bone_rest_frame[j.bone];
    angular(p, i, rotvec(goal * glm::conjugate(b_.q[i])), 0.0);
  }
  if (!springs) return;
  // The muscles: each turn within its limits pulled toward the driver's, as a hinge's, along its
  // gradient n |n| (turn_gradients): the XPBD constraint f_k = target, whose correction turns by
  // err / |n| about n / |n| with compliance and torque scaled to match (a hinge's n is its axis).
  const Quat frame = joint_frame(c, j.bone);
  const std::array<Vec3, 3> grad = turn_gradients(j, g);
  const State& drv = C.driver->state();
  const double h2 = h * h;
  for (int k = 0; k < 3; ++k) {
    const int t = j.tendon[k];
    if (t < 0 || !(f[k] >= j.lo[k] && f[k] <= j.hi[k])) continue;
    const double err = drv.flexion[t] - g[k];
    const double tau = err > 0.0 ? C.drive_flex[t] : C.drive_ext[t];
    if (tau > 0.0) {
      const double stiffness = tau / settings_.drive_angle;
      const Vec3 n = frame * grad[k];
      const double n2 = glm::dot(n, n);
      angular(p, i, (err / n2) * n, 1.0 / (stiffness * h2 * n2), tau * h2 * std::sqrt(n2));
    }
  }
}

void World::Impl::velocity_impulse(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& p) {
  if (b2 >= 0 && b_.inv_mass[b2] > 0.0) {
    b_.v[b2] += p * b_.inv_mass[b2];
    b_.w[b2] += inv_inertia_times(b2, glm::cross(r2, p));
  }
  if (b1 >= 0 && b_.inv_mass[b1] > 0.0) {
    b_.v[b1] -= p * b_.inv_mass[b1];
    b_.w[b1] -= inv_inertia_times(b1, glm::cross(r1, p));
  }
}

void World::Impl::damp(double h) {
  for (int c = 0; c < character_count(); ++c) {
    const Character& C = chars_[c];
    if (C.art) continue;  // its drives damp in its articulation
    const Rig& r = C.driver->rig();
    for (int t = 0; t < r.tendon_count(); ++t) {
      const int p = C.first + r.tendon_start[t], e = C.first + r.tendon_end[t];
      // Joint friction plus the muscles' own damping (as the articulated solver's drives).
      if (C.slot_of[t] < 0) {
        damp_turn(p, e, b_.q[p] * C.axis_start[t], settings_.joint_damping + muscle_damping(C, t), h);
        continue;
      }
      // A ball joint's turns, each along its gradient (its rate is the gradient times the
      // relative spin), once (at its first turn's tendon).
      if (C.slot_of[t] != 0) continue;
      const BallJoint& j = C.balls[C.ball_of[r.tendon_end[t]]];
      const std::array<Vec3, 3> grad = turn_gradients(j, ball_turns(c, j));
      const Quat frame = joint_frame(c, j.bone);
      for (int k = 0; k < 3; ++k) {
        if (j.tendon[k] < 0) continue;
        damp_turn(p, e, frame * grad[k], settings_.joint_damping + muscle_damping(C, j.tendon[k]), h);
      }
    }
  }
}

void World::Impl::damp_turn(int p, int e, const Vec3& a, double d, double h) {
  const double w = angular_inv_mass(p, a) + angular_inv_mass(e, a);
  if (w <= 0.0) return;
  const double rel = glm::dot(b_.w[e] - b_.w[p], a);
  // Implicit, so that any damping only ever slows the joint: impulse <= what stops it.
  const double J = -rel * (d * h / (1.0 + d * h * w));
  b_.w[e] += inv_inertia_times(e, J * a);
  b_.w[p] -= inv_inertia_times(p, J * a);
}

void World::Impl::gyroscopic(int i, double h) {
  // Euler's equations for a free body, I w' + w x I w = 0, in the body's frame, by the implicit
  // midpoint rule: I (w2 - w) + h m x I m = 0 with m = (w + w2) / 2, solved by Newton steps from
  // w2 = w. The rule keeps both of the equations' quadratic invariants, the kinetic energy and
  // |I w|, so a spinning box keeps its angular momentum and energy; backward Euler (Catto 2015,
  // "Numerical Methods", GDC) and the explicit term of Müller et al. 2020 lose or gain them.
  const glm::dmat3 R = glm::mat3_cast(b_.q[i]);
  const Vec3 w = glm::transpose(R) * b_.w[i];
  const Vec3 inertia = 1.0 / b_.inv_inertia[i];
  auto skew = [](const Vec3& v) {  // skew(v) u = v x u; glm is column-major
    return glm::dmat3(0.0, v.z, -v.y, -v.z, 0.0, v.x, v.y, -v.x, 0.0);
  };
  glm::dmat3 I(0.0);
  I[0][0] = inertia.x, I[1][1] = inertia.y, I[2][2] = inertia.z;
  const double scale = inertia.x * inertia.y * inertia.z;  // det I: J's determinant is near it
  Vec3 w2 = w;
  for (int k = 0; k < 2; ++k) {
    const Vec3 m = 0.5 * (w + w2), Im = inertia * m;
    const Vec3 g = inertia * (w2 - w) + h * glm::cross(m, Im);
    const glm::dmat3 J = I + 0.5 * h * (skew(m) * I - skew(Im));
    if (!(std::abs(glm::determinant(J)) > 1e-6 * scale)) return;
    w2 -= glm::inverse(J) * g;
  }
  b_.w[i] = R * w2;
}

void World::Impl::substeps(double dt) {
  // Skipped when nothing is left to move: every body articulated, or asleep.
  bool any = false;
  for (std::size_t i = 0; i < b_.x.size(); ++i) {
    any = any || (!b_.articulated[i] && !sleeping(static_cast<int>(i)) &&
                  (b_.inv_mass[i] > 0.0 || owner_[i] >= 0));
  }
  const int n = settings_.substeps;
  const double h = dt / n;
  for (int k = 1; k <= n && any; ++k) substep(h, static_cast<double>(k) / n);
}

void World::Impl::substep(double h, double s) {
  integrate(h, s);
  contacts_.clear();
  find_swept();  // the fast bodies' first touches over the substep
  // Each group (a character, a projectile) takes its own passes; the counts are read at each
  // pass, since a group woken or touched by one with more takes as many from then on.
  for (int it = 0; it < passes_; ++it) {
    solve_contacts(it);
    for (int c = 0; c < character_count(); ++c) {
      const int passes = group_passes_[group_of_[chars_[c].first]];
      if (chars_[c].mode == Mode::physics && !chars_[c].art && it < passes) {
        solve_character(c, h, it == 0, (passes - 1 - it) % 2 == 1);
      }
    }
  }
  derive_velocities(h);
  contact_velocities(h);
  damp(h);
  guard_runaways(h);
}

void World::Impl::integrate(double h, double s) {
  const int count = static_cast<int>(b_.x.size());
  for (int i = 0; i < count; ++i) {
    b_.x_prev[i] = b_.x[i];
    b_.q_prev[i] = b_.q[i];
    if (b_.articulated[i]) continue;  // stepped by its articulation
    if (b_.inv_mass[i] > 0.0) {
      b_.v[i] += h * settings_.gravity;
      b_.x[i] += h * b_.v[i];
      if (b_.shape[i] == kBox) gyroscopic(i, h);
      turn(b_.q[i], h * b_.w[i]);
      refresh_inertia(i);
    } else if (owner_[i] >= 0 && !chars_[owner_[i]].asleep) {  // animated: follow the clip
      b_.x[i] = glm::mix(b_.target_x0[i], b_.target_x[i], s);
      b_.q[i] = glm::normalize(glm::slerp(b_.target_q0[i], b_.target_q[i], s));
    }
  }
}

void World::Impl::derive_velocities(double h) {
  const int count = static_cast<int>(b_.x.size());
  for (int i = 0; i < count; ++i) {
    if (b_.articulated[i]) continue;
    b_.v[i] = (b_.x[i] - b_.x_prev[i]) / h;
    b_.w[i] = turn_rate(b_.q[i] * glm::conjugate(b_.q_prev[i])) / h;
  }
}

void World::Impl::guard_runaways(double h) {
  // Body by body, past the bounds of overspeed(): a non-finite one is stopped at its last state
  // (reported); a faster one clamped to max_speed and, if simulated, its substep's move to
  // max_speed times h (reported), so that a runaway does not jump; a faster spin clamped to
  // max_spin without a report (docs/physics.md, "The runaway guard").
  const int count = static_cast<int>(b_.x.size());
  for (int i = 0; i < count; ++i) {
    if (b_.articulated[i]) continue;
    if (!finite_motion(b_.x[i], b_.v[i], b_.w[i]) || !std::isfinite(b_.q[i].w)) {
      b_.x[i] = b_.x_prev[i];
      b_.q[i] = b_.q_prev[i];
      b_.v[i] = b_.w[i] = Vec3(0.0);
      note_runaway(i, Runaway::non_finite);
      continue;
    }
    const Overspeed o = overspeed(b_.v[i], b_.w[i]);
    if (o.speed) {
      b_.v[i] *= o.speed_factor;
      // An animated bone may jump (a switch to kinematic mode snaps it to the clip): only a
      // simulated one running away is an error.
      if (b_.inv_mass[i] > 0.0) {
        note_runaway(i, Runaway::speed);
        const Vec3 move = b_.x[i] - b_.x_prev[i];
        const double most = settings_.max_speed * h, length = glm::length(move);
        if (length > most) b_.x[i] = b_.x_prev[i] + move * (most / length);
      }
    }
    if (o.spin) b_.w[i] *= o.spin_factor;
  }
}

bool World::Impl::slow_group(int g, double dt) const {
  const double n = settings_.substeps;
  // Near rest (every bone slower than twice the sleep speed), a character takes every pass, so
  // that it settles and sleeps: with one, a small spin can linger in a joint for good.
  const int first = group_first_[g];
  if (b_.articulated[first]) return true;  // no passes of its own
  bool settling = settings_.sleep_speed > 0.0 && owner_[first] >= 0 &&
                  chars_[owner_[first]].mode == Mode::physics;
  bool awake = false;
  for (int i = first; i < first + group_count_[g]; ++i) {
    if (sleeping(i)) continue;
    // Boxes and balls resting or stacked on something settle only with every pass (with fewer,
    // a stack jitters): an awake projectile takes them all.
    if (owner_[i] < 0) {
      if (b_.inv_mass[i] > 0.0) return false;
      continue;
    }
    // A bone's fastest point: its centre's speed, plus its spin times its reach.
    const double reach = b_.radius[i] + b_.half_length[i];
    double speed = 0.0, spin = 0.0;
    if (b_.inv_mass[i] > 0.0) {
      speed = glm::length(b_.v[i] + dt * settings_.gravity);
      spin = glm::length(b_.w[i]);
      // A partly animated bone is also pulled toward its animation: by at most its distance.
      if (b_.blend[i] < 1.0) {
        speed += glm::length(b_.target_x[i] - b_.x[i]) / dt;
        spin += glm::length(rotvec(b_.target_q[i] * glm::conjugate(b_.q[i]))) / dt;
      }
    } else {
      // An animated bone follows its clip from target_x0 to target_x over the step, but starts
      // where it is: a bone just made animated (a mode or chain-weight switch) jumps to the clip
      // in the first substep.
      speed = glm::length(b_.target_x[i] - b_.target_x0[i]) / dt +
              n * glm::length(b_.target_x0[i] - b_.x[i]) / dt;
      spin = glm::length(rotvec(b_.target_q[i] * glm::conjugate(b_.target_q0[i]))) / dt +
             n * glm::length(rotvec(b_.target_q0[i] * glm::conjugate(b_.q[i]))) / dt;
    }
    if (!(speed + spin * reach < settings_.slow_speed)) return false;
    awake = true;
    settling = settling && slow(i, 2.0);
  }
  return !(awake && settling);
}

void World::Impl::choose_passes(double dt) {
  // Each group's passes: the fewest if it is slow (raised mid-step by a touch or a wake).
  const int most = settings_.iterations, least = std::clamp(settings_.min_iterations, 1, most);
  passes_ = 0;
  for (std::size_t g = 0; g < group_first_.size(); ++g) {
    group_passes_[g] = least < most && slow_group(static_cast<int>(g), dt) ? least : most;
    passes_ = std::max(passes_, group_passes_[g]);
  }
}

}  // namespace sinew
