// The articulated solver's world side: a character's articulation from and to its bodies, its
// drives, its step with the runaway guard, and the free bodies it pushes.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "body_math.hpp"
#include "world_impl.hpp"

namespace sinew {
namespace {

// The rates of a joint of two or three degrees of freedom whose spin relative to its parent is
// w: w = sum of rate x axis (axes[k], world), solved in the least squares (a two-dof joint's
// spin may hold a turn it cannot make), slightly damped so that axes in line (gimbal lock) give
// bounded rates. Returns them in out[0..n).
void joint_rates(const Vec3* axes, int n, const Vec3& w, double* out) {
  double g[3][3], rhs[3];
  double trace = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) g[i][j] = glm::dot(axes[i], axes[j]);
    rhs[i] = glm::dot(axes[i], w);
    trace += g[i][i];
  }
  for (int i = 0; i < n; ++i) g[i][i] += 1e-12 * trace;
  // Gaussian elimination; g is symmetric positive definite, so no pivoting.
  for (int i = 0; i < n; ++i) {
    for (int r = i + 1; r < n; ++r) {
      const double f = g[r][i] / g[i][i];
      for (int j = i; j < n; ++j) g[r][j] -= f * g[i][j];
      rhs[r] -= f * rhs[i];
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    double x = rhs[i];
    for (int j = i + 1; j < n; ++j) x -= g[i][j] * out[j];
    out[i] = x / g[i][i];
  }
}

}  // namespace

void World::Impl::to_articulation(int c) {
  Character& C = chars_[c];
  if (!C.art) return;
  const Rig& r = C.driver->rig();
  const int i = C.first;
  std::vector<double>& flex = C.flexion_before;  // scratch, so that a switch allocates nothing
  std::vector<double>& rates = C.rates;
  flex.resize(r.tendon_count());
  rates.resize(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) {
    flex[t] = flexion(c, t);
    const int p = C.first + r.tendon_start[t], e = C.first + r.tendon_end[t];
    rates[t] = glm::dot(b_.w[e] - b_.w[p], b_.q[p] * C.axis_start[t]);  // (a hinge's)
  }
  C.art->set_pose(b_.x[i], b_.q[i], flex);
  // A joint of two degrees of freedom: its rates from its axes as the pose carries them (a
  // ball, of three, takes its spin itself, below).
  for (int bone = 1; bone < r.bone_count(); ++bone) {
    const int n = r.bone_dof_count[bone], first = r.bone_dof_start[bone];
    if (n != 2) continue;
    Vec3 axes[3];
    double u[3];
    for (int k = 0; k < n; ++k) axes[k] = C.art->dof_axis(r.bone_dofs[first + k]);
    const int p = C.first + r.bone_parent[bone], e = C.first + bone;
    joint_rates(axes, n, b_.w[e] - b_.w[p], u);
    for (int k = 0; k < n; ++k) rates[r.bone_dofs[first + k]] = u[k];
  }
  C.art->set_velocity(b_.v[i], b_.w[i], rates);
  for (int bone = 1; bone < r.bone_count(); ++bone) {
    if (r.bone_dof_count[bone] == 3) C.art->set_joint_spin(bone, b_.w[C.first + bone] - b_.w[C.first + r.bone_parent[bone]]);
  }
  // The bodies' velocities as the articulation holds them (the joints' share of the motion);
  // their poses stay, equal to its own to rounding, so that a switch does not move a bone.
  for (int bone = 0; bone < C.art->bone_count(); ++bone) {
    b_.v[C.first + bone] = C.art->velocity(bone);
    b_.w[C.first + bone] = C.art->spin(bone);
  }
}

void World::Impl::from_articulation(int c) {
  Character& C = chars_[c];
  const Articulation& a = *C.art;
  for (int bone = 0; bone < a.bone_count(); ++bone) {
    const int i = C.first + bone;
    b_.x[i] = a.center(bone);
    b_.q[i] = a.rotation(bone);
    b_.v[i] = a.velocity(bone);
    b_.w[i] = a.spin(bone);
    // (inv_inertia_world stays stale: only the substeps use it, and they skip these bodies;
    // refresh_inverse_mass sets it again when the character stops being articulated.)
  }
}

int World::Impl::free_body(int c, int j, double h) {
  Character& C = chars_[c];
  for (std::size_t f = 0; f < C.free_of.size(); ++f) {
    if (C.free_of[f] == j) return static_cast<int>(f);
  }
  // Another articulated character's bone: solved through its articulation, with its animated
  // chains prescribed as they are now (as for an impulse), moving as it does now (and falling as
  // it will this step, added at articulation_contacts' end, once whether it is awake is known).
  if (owner_[j] >= 0 && b_.articulated[j]) {
    const int o = owner_[j];
    Character& K = chars_[o];
    prescribe_animated(o);
    C.free.push_back(K.art->free_body(bone_[j]));
  } else {
    C.free.push_back(free_body_now(j, h));
  }
  C.free_of.push_back(j);
  C.free_predicted.push_back(C.free.back().velocity);
  return static_cast<int>(C.free.size()) - 1;
}

FreeBody World::Impl::free_body_now(int j, double h) const {
  FreeBody body;
  body.center = b_.x[j];
  if (owner_[j] < 0) {  // a projectile, with the gravity it gains this step
    body.velocity = b_.v[j] + (b_.inv_mass[j] > 0.0 ? h * settings_.gravity : Vec3(0.0));
    body.spin = b_.w[j];
    body.inv_mass = b_.inv_mass[j];
    body.inv_inertia = b_.inv_inertia_world[j];
  } else {  // an animated bone, immovable, moving as its clip does this step
    body.velocity = (b_.target_x[j] - b_.x[j]) / settings_.step;
    body.spin = rotation_vector(b_.target_q[j] * glm::conjugate(b_.q[j])) / settings_.step;
  }
  return body;
}

void World::Impl::prescribe_animated(int c) {
  // Chains of weight 0 follow the clip exactly: their joints' angles, and the root's pose.
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  for (int t = 0; t < r.tendon_count(); ++t) {
    C.art->prescribe(t, C.weight[r.tendon_end[t]] == 0.0, C.driver->state().flexion[t]);
  }
  C.art->prescribe_root(C.weight[0] == 0.0, b_.target_x[C.first], b_.target_q[C.first]);
}

void World::Impl::step_articulated(double dt) {
  // In order, each pushing the projectiles it touches (which the substeps then move) and the
  // articulated characters after it that it touches.
  for (int c = 0; c < character_count(); ++c) {
    Character& C = chars_[c];
    if (!C.art || C.mode != Mode::physics) continue;
    wake_approached(c, dt);
    // (An undone step leaves its pairs to the other's step.)
    if (!C.asleep) C.stepped = articulation_step(c, dt);
  }
}

bool World::Impl::articulation_step(int c, double h) {
  Character& C = chars_[c];
  Articulation& a = *C.art;
  set_drives(c);
  prescribe_animated(c);
  articulation_contacts(c, h);
  ArticulationSettings set;
  set.gravity = settings_.gravity;
  set.contact_margin = settings_.contact_margin;
  set.rolling_friction = settings_.rolling_friction;
  // The state before, for a step that runs away.
  const Vec3 x0 = b_.x[C.first];
  const Quat q0 = b_.q[C.first];
  const int tendons = C.driver->rig().tendon_count();
  std::vector<double>& before = C.flexion_before;
  before.resize(tendons);
  for (int t = 0; t < tendons; ++t) before[t] = a.flexion(t);
  a.step(h, set, C.drives, C.contacts, C.free);
  const bool ok = guard_articulation(c, h, x0, q0);
  from_articulation(c);
  if (ok) push_free_bodies(c);  // (an undone step pushed nothing)
  return ok;
}

void World::Impl::set_drives(int c) {
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const State& s = C.driver->state();
  // The muscles: a spring toward the driver's angle, as strong as they are each way, damped by
  // the joint's friction and, short of their full strength, the muscles' own damping (as the
  // xpbd solver's). A partly animated chain (weight below 1) is pulled toward its clip as well,
  // with the xpbd solver's stiffness (kAnimatedStiffness), however strong its muscles.
  for (int t = 0; t < r.tendon_count(); ++t) {
    JointDrive& d = C.drives[t];
    d.target = s.flexion[t];
    d.stiffness = muscle_stiffness(C, t);
    d.flex_max = C.drive_flex[t];
    d.ext_max = C.drive_ext[t];
    d.damping = settings_.joint_damping;
    d.spring_damping = muscle_damping(C, t);
    const double w = C.weight[r.tendon_end[t]];
    if (w > 0.0 && w < 1.0) {
      const double animated = (1.0 - w) / std::max(w, 1e-3) * kAnimatedStiffness;
      d.stiffness += animated;
      d.spring_damping += kDriveDampingTime * animated;
      d.flex_max = d.ext_max = std::numeric_limits<double>::infinity();
    }
  }
  // The root: balance (the xpbd solver's "hand of god", a torque of at most balance_torque()
  // toward the animated root's rotation, given up once fallen), or a partly animated root's pull
  // toward its clip.
  Articulation::RootDrive root;
  const int i0 = C.first;
  root.center = b_.target_x[i0];
  root.rotation = b_.target_q[i0];
  const double w0 = C.weight[0];
  const double tau = balance_torque(C);
  if (w0 > 0.0 && w0 < 1.0) {
    const double animated = (1.0 - w0) / std::max(w0, 1e-3) * kAnimatedStiffness * r.bone_count();
    root.stiffness = root.angular_stiffness = animated;
    root.damping = root.angular_damping = kDriveDampingTime * animated;
  } else if (tau > 0.0 && !fallen(i0, Solver::articulated)) {
    root.angular_stiffness = tau / settings_.drive_angle;
    root.angular_damping = kDriveDampingTime * root.angular_stiffness;
    root.max_torque = tau;
  }
  C.art->set_root_drive(root);
}

bool World::Impl::guard_articulation(int c, double h, const Vec3& x0, const Quat& q0) {
  // The bounds of overspeed(), for the whole body (xpbd's guard takes each body alone): a
  // non-finite step is undone and stopped; a step that leaves a simulated bone faster than
  // max_speed or spinning faster than max_spin is undone too (its poses were integrated from the
  // runaway velocities) and taken again from its start at its velocities slowed by the one
  // factor that brings every bone within both, so that its joints stay as they were and no bone
  // moves faster than the bounds; either is reported, and an undone step pushes nothing. An
  // animated bone may jump (a chain weight of 0 snaps it to the clip), as with xpbd.
  Character& C = chars_[c];
  Articulation& a = *C.art;
  bool ok = true;
  double factor = 1.0;
  int worst = 0;  // the bone to name, and the bound it passed
  Runaway bound = Runaway::non_finite;
  const double max_speed2 = settings_.max_speed * settings_.max_speed;
  const double max_spin = settings_.max_spin;
  for (int bone = 0; bone < a.bone_count(); ++bone) {
    const Vec3 v = a.velocity(bone), w = a.spin(bone), x = a.center(bone);
    if (!finite_motion(x, v, w)) {
      if (ok) worst = bone;
      ok = false;
    }
    if (C.weight[bone] == 0.0) continue;
    // (Well inside both bounds, as nearly every bone is, it cannot slow the body: no roots.)
    if (glm::dot(v, v) < 0.98 * max_speed2 && glm::dot(w, w) < 0.98 * max_spin * max_spin) continue;
    const Overspeed o = overspeed(v, w);
    const double slower = std::min(o.speed_factor, o.spin_factor);
    if (!(slower < factor)) continue;
    factor = slower;
    if (ok) worst = bone, bound = o.spin_factor < o.speed_factor ? Runaway::spin : Runaway::speed;
  }
  const Rig& r = C.driver->rig();
  std::vector<double>& rates = C.rates;
  rates.resize(r.tendon_count());
  if (!ok) {
    std::fill(rates.begin(), rates.end(), 0.0);
    a.set_pose(x0, q0, C.flexion_before);
    a.set_velocity(Vec3(0.0), Vec3(0.0), rates);
  } else if (factor < 1.0) {
    // The velocities scaled as they are (a ball's spin with them), then the step taken again.
    std::vector<double>& u = C.velocities;
    u.assign(a.velocities().begin(), a.velocities().end());
    for (int t = 0; t < r.tendon_count(); ++t) {
      u[a.dof(t)] *= C.weight[r.tendon_end[t]] == 0.0 ? 1.0 : factor;
    }
    const double f0 = C.weight[0] == 0.0 ? 1.0 : factor;
    for (int k = 0; k < 6; ++k) u[k] *= f0;
    a.set_pose(x0, q0, C.flexion_before);
    a.set_velocities(u);
    a.integrate(h);
  }
  if (!ok || factor < 1.0) note_runaway(C.first + worst, ok ? bound : Runaway::non_finite);
  return ok && factor == 1.0;
}

void World::Impl::push_free_bodies(int c) {
  Character& C = chars_[c];
  for (std::size_t f = 0; f < C.free.size(); ++f) {
    const int j = C.free_of[f];
    if (owner_[j] >= 0 || b_.inv_mass[j] == 0.0) continue;  // a bone, or asleep
    b_.v[j] += C.free[f].velocity - C.free_predicted[f];
    b_.w[j] = C.free[f].spin;
  }
  // Other articulated characters take the impulses this step gave their bones, each at once
  // (equal and opposite to this one's: momentum is kept). A push wakes a sleeper.
  for (std::size_t f = 0; f < C.free.size(); ++f) {
    const int j = C.free_of[f];
    if (owner_[j] < 0 || !b_.articulated[j]) continue;
    const int o = owner_[j];
    bool first = true;  // o's first free body: o's impulses are applied from there, once
    for (std::size_t g = 0; g < f && first; ++g) first = owner_[C.free_of[g]] != o;
    if (!first) continue;
    bone_impulses_.clear();
    for (std::size_t g = f; g < C.free.size(); ++g) {
      const int k = C.free_of[g];
      if (owner_[k] != o || (C.free[g].impulse == Vec3(0.0) && C.free[g].angular_impulse == Vec3(0.0))) continue;
      bone_impulses_.push_back({bone_[k], C.free[g].impulse, C.free[g].angular_impulse});
    }
    if (bone_impulses_.empty()) continue;
    if (sleeping(j)) wake_island(j);
    chars_[o].art->apply_impulses(bone_impulses_);
    from_articulation(o);
  }
}

}  // namespace sinew
