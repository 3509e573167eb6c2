// A character's setup, the bones' targets from its driver, its outputs, and the policies both
// solvers share (tone, muscle strength, balance).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "body_math.hpp"
#include "narrow_phase.hpp"
#include "world_impl.hpp"

namespace sinew {

// Torque a muscle gives at full activation: stress * cross section * lever. A bend's or swing's
// lever is a fifth of the mean attachment distance (the paper's tendons have no lever at a
// straight joint; a fifth gives the knee about 4 cm, near the patellar tendon's). A twist's
// muscles wrap around the end bone and pull across its surface: its lever is that bone's
// capsule radius (a forearm's pronators and a hip's rotators, 2-5 cm, near anatomy's).
void World::Impl::muscle_torques(Character& C, std::span<const BoneBody> bodies) const {
  const Rig& r = C.driver->rig();
  const double scale = C.driver->body_transform().scale;
  C.muscle_torque.assign(r.muscle_count(), 0.0);
  for (int m = 0; m < r.muscle_count(); ++m) {
    const int t = r.muscle_tendon[m];
    const double rad = r.muscle_radius[m] * scale;
    const double lever = r.tendon_kind[t] == DofKind::twist ? bodies[r.tendon_end[t]].radius
                                                             : 0.1 * (r.tendon_a[t] + r.tendon_b[t]) * scale;
    C.muscle_torque[m] = settings_.muscle_stress * kPi * rad * rad * lever;
  }
}

void World::Impl::hinge_frames(Character& C) const {
  const Rig& r = C.driver->rig();
  C.ref.resize(r.tendon_count());
  C.mid.resize(r.tendon_count());
  C.axis_start.resize(r.tendon_count());
  C.axis_end.resize(r.tendon_count());
  C.ref_start.resize(r.tendon_count());
  C.ref_end.resize(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) {
    C.ref[t] = any_perpendicular(r.tendon_axis[t]);
    // The middle of the flexion range (a bend's flexion is its rest angle less its joint angle;
    // a swing's or twist's is its angle).
    C.mid[t] = r.tendon_kind[t] == DofKind::bend
                   ? r.tendon_rest_angle[t] - 0.5 * (r.tendon_min_angle[t] + r.tendon_max_angle[t])
                   : 0.5 * (r.tendon_min_angle[t] + r.tendon_max_angle[t]);
    const Quat to_start = glm::conjugate(r.bone_rest_frame[r.tendon_start[t]]);
    const Quat to_end = glm::conjugate(r.bone_rest_frame[r.tendon_end[t]]);
    C.axis_start[t] = to_start * r.tendon_axis[t];
    C.axis_end[t] = to_end * r.tendon_axis[t];
    C.ref_start[t] = to_start * C.ref[t];
    C.ref_end[t] = to_end * C.ref[t];
    const double half_range = 0.5 * (r.tendon_max_angle[t] - r.tendon_min_angle[t]) - 1e-6;
    C.cos_mid.push_back(std::cos(C.mid[t]));
    C.sin_mid.push_back(std::sin(C.mid[t]));
    C.cos_inside.push_back(half_range >= kPi ? -2.0 : std::cos(std::max(half_range, 0.0)));
  }
  C.weld.assign(r.bone_count(), Quat(1, 0, 0, 0));
  for (int b = 0; b < r.bone_count(); ++b) {
    const int p = r.bone_parent[b];
    if (p >= 0) C.weld[b] = glm::conjugate(r.bone_rest_frame[p]) * r.bone_rest_frame[b];
  }
  // The joints of two or three degrees of freedom.
  C.balls.clear();
  C.ball_of.assign(r.bone_count(), -1);
  C.slot_of.assign(r.tendon_count(), -1);
  for (int b = 0; b < r.bone_count(); ++b) {
    BallJoint j;
    if (r.bone_parent[b] < 0 || !ball_joint(r, b, j)) continue;
    C.ball_of[b] = static_cast<int>(C.balls.size());
    for (int s = 0; s < 3; ++s) {
      if (j.tendon[s] >= 0) C.slot_of[j.tendon[s]] = s;
    }
    C.balls.push_back(j);
  }
}

void World::Impl::add_bone_bodies(int c, Character& C, std::span<const BoneBody> bodies) {
  const Rig& r = C.driver->rig();
  const double scale = C.driver->body_transform().scale;
  for (int bone = 0; bone < r.bone_count(); ++bone) {
    const int i = add_raw_body();
    owner_[i] = c;
    bone_[i] = bone;
    const BoneBody& body = bodies[bone];
    b_.radius[i] = body.radius;
    b_.half_length[i] = 0.5 * r.bone_length[bone] * scale;
    b_.mass[i] = body.mass;
    b_.friction[i] = settings_.ground_friction;  // a bone's own, for both solvers' contacts
    b_.inv_inertia[i] = 1.0 / ((C.art ? 1.0 : kXpbdInertiaFactor) * body.inertia);
  }
}

void World::Impl::floor_connector_inertia(const Character& C) {
  // A short connector bone between two long ones (a ball joint split into two hinges) would
  // have a tiny inertia, and a light body between heavy ones makes Gauss-Seidel converge
  // slowly: hinges twist under impacts. Each bone gets at least a quarter of its neighbours'
  // largest inertia, which changes the motion little (the connectors are small).
  const Rig& r = C.driver->rig();
  const int n = r.bone_count();
  std::vector<double> largest(n, 0.0);
  for (int bone = 0; bone < n; ++bone) {
    const Vec3& inv = b_.inv_inertia[C.first + bone];
    largest[bone] = 1.0 / std::min({inv.x, inv.y, inv.z});
  }
  // Each bone's floor from its parent and its children, in one pass over the parent links.
  std::vector<double> floor_of(n, 0.0);
  for (int bone = 0; bone < n; ++bone) {
    const int p = r.bone_parent[bone];
    if (p < 0) continue;
    floor_of[bone] = std::max(floor_of[bone], 0.25 * largest[p]);
    floor_of[p] = std::max(floor_of[p], 0.25 * largest[bone]);
  }
  for (int bone = 0; bone < n; ++bone) {
    const double floor = floor_of[bone];
    Vec3& inv = b_.inv_inertia[C.first + bone];
    for (int k = 0; k < 3; ++k) inv[k] = std::min(inv[k], 1.0 / std::max(floor, 1.0 / inv[k]));
  }
}

void World::Impl::find_no_collide(int c) {
  // Bone pairs that never collide with each other: joined, siblings at one joint (both by the
  // rule, never_collide), or touching in the rest pose (their capsules were built overlapping or
  // touching), found by sweep and prune over the rest pose's boxes: n log n, not n^2.
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const int n = r.bone_count();
  std::vector<Vec3> lo(n), hi(n);
  for (int i = 0; i < n; ++i) {
    const int b = C.first + i;
    // Touching counts to within the contact margin: a pair that touches at rest through a
    // short bone between them (the pelvis and the chest about the spine) can move apart along
    // their normal only to second order, and a contact there would ask the articulated solver
    // for unbounded joint speeds.
    const Vec3 ext = glm::abs(half_axis(b)) + Vec3(b_.radius[b] + 0.5 * settings_.contact_margin);
    lo[i] = b_.x[b] - ext, hi[i] = b_.x[b] + ext;
  }
  C.no_collide.clear();
  std::vector<int> order;
  overlapping_pairs(lo, hi, order, [&](int i, int j) {
    const int pi = r.bone_parent[i], pj = r.bone_parent[j];
    if (pi == j || pj == i || (pi >= 0 && pi == pj)) return;  // (by the rule)
    const int bi = C.first + i, bj = C.first + j;
    Vec3 c1, c2;
    const Vec3 ai = half_axis(bi), aj = half_axis(bj);
    segments_closest(b_.x[bi] - ai, b_.x[bi] + ai, b_.x[bj] - aj, b_.x[bj] + aj, c1, c2);
    if (glm::length(c1 - c2) < b_.radius[bi] + b_.radius[bj] + settings_.contact_margin) {
      C.no_collide.push_back(static_cast<std::uint64_t>(std::min(i, j)) << 32 | static_cast<std::uint32_t>(std::max(i, j)));
    }
  });
  std::sort(C.no_collide.begin(), C.no_collide.end());
  C.no_collide.shrink_to_fit();
}

bool World::Impl::never_collide(const Character& C, int a, int b) {
  if (a == b) return true;
  const Rig& r = C.driver->rig();
  const int pa = r.bone_parent[a], pb = r.bone_parent[b];
  if (pa == b || pb == a || (pa >= 0 && pa == pb)) return true;
  const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
  return std::binary_search(C.no_collide.begin(), C.no_collide.end(), key);
}

void World::Impl::drive_characters(double dt) {
  for (int c = 0; c < character_count(); ++c) {
    Character& C = chars_[c];
    fade_tone(C, dt);
    if (C.mode == Mode::kinematic && C.velocity != Vec3(0.0)) {
      BodyTransform body = C.driver->body_transform();
      body.translation += C.velocity * dt;
      const Status ok = C.driver->set_body_transform(body);
      SINEW_ASSERT(ok.ok());
    }
    C.driver->update(dt);
    set_targets(c, false);
    // A pose that the muscles are asked to change wakes the body.
    const Rig& r = C.driver->rig();
    for (int bone = 0; bone < r.bone_count() && C.asleep; ++bone) {
      const int i = C.first + bone;
      if (b_.target_q[i] != b_.target_q0[i]) C.wake = true;
    }
    if (C.wake && C.asleep) wake_island(C.first);
    C.wake = false;
    muscle_strengths(C);
  }
}

void World::Impl::fade_tone(Character& C, double dt) const {
  if (C.tone == C.tone_target) return;
  C.wake = true;  // a fading tone keeps the body awake
  const double delta = C.tone_rate * dt;
  C.tone = C.tone < C.tone_target ? std::min(C.tone + delta, C.tone_target)
                                  : std::max(C.tone - delta, C.tone_target);
}

void World::Impl::muscle_strengths(Character& C) const {
  // This step's strongest pull of each tendon, each way: a relaxed, living muscle holds
  // postural_fraction of its strength.
  const Rig& r = C.driver->rig();
  const State& s = C.driver->state();
  std::fill(C.drive_flex.begin(), C.drive_flex.end(), 0.0);
  std::fill(C.drive_ext.begin(), C.drive_ext.end(), 0.0);
  const double pf = settings_.postural_fraction;
  for (int m = 0; m < r.muscle_count(); ++m) {
    const double tau = C.tone * C.muscle_torque[m] * (pf + (1.0 - pf) * s.activation[m]);
    (r.muscle_sign[m] > 0.0 ? C.drive_flex : C.drive_ext)[r.muscle_tendon[m]] += tau;
  }
}


void World::Impl::set_targets(int c, bool start_too) {
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const BodyTransform& body = C.driver->body_transform();
  const State& s = C.driver->state();
  const std::uint64_t version = C.driver->pose_version();
  if (!start_too && version == C.posed) {  // the driver's pose is as it was: so are the targets
    for (int bone = 0; bone < r.bone_count(); ++bone) {
      const int i = C.first + bone;
      b_.target_x0[i] = b_.target_x[i];
      b_.target_q0[i] = b_.target_q[i];
    }
    return;
  }
  C.posed = version;
  for (int bone = 0; bone < r.bone_count(); ++bone) {
    const int i = C.first + bone;
    b_.target_x0[i] = b_.target_x[i];
    b_.target_q0[i] = b_.target_q[i];
    b_.target_x[i] = body.point(0.5 * (s.start[bone] + s.end[bone]));
    b_.target_q[i] = glm::normalize(body.rotation * s.rotation[bone] * r.bone_rest_frame[bone]);
    if (start_too) {
      b_.target_x0[i] = b_.target_x[i];
      b_.target_q0[i] = b_.target_q[i];
    }
  }
}

void World::Impl::refresh_inverse_mass(int c) {
  const Character& C = chars_[c];
  for (int bone = 0; bone < C.driver->rig().bone_count(); ++bone) {
    const int i = C.first + bone;
    const bool dynamic = C.mode == Mode::physics && C.weight[bone] > 0.0 && !C.asleep;
    b_.inv_mass[i] = dynamic ? 1.0 / b_.mass[i] : 0.0;
    b_.blend[i] = C.mode == Mode::physics ? C.weight[bone] : 0.0;
    b_.articulated[i] = C.art && C.mode == Mode::physics ? 1 : 0;
    refresh_inertia(i);
  }
}

glm::dvec2 World::Impl::hinge_cos_sin(int c, int t) const {
  const Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const int p = C.first + r.tendon_start[t], e = C.first + r.tendon_end[t];
  const Vec3 a = b_.q[p] * C.axis_start[t], up = b_.q[p] * C.ref_start[t];
  const Vec3 ue = b_.q[e] * C.ref_end[t];
  return {glm::dot(up, ue), glm::dot(a, glm::cross(up, ue))};
}

double World::Impl::flexion(int c, int t) const {
  const Character& C = chars_[c];
  if (C.slot_of[t] >= 0) {
    const BallJoint& j = C.balls[C.ball_of[C.driver->rig().tendon_end[t]]];
    return ball_turns(c, j)[C.slot_of[t]];
  }
  const glm::dvec2 xy = hinge_cos_sin(c, t);
  return about_mid(std::atan2(xy.y, xy.x), C.mid[t]);
}

Quat World::Impl::joint_frame(int c, int bone) const {
  const Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const int pb = r.bone_parent[bone];
  return b_.q[C.first + pb] * glm::conjugate(r.bone_rest_frame[pb]);
}

Turns World::Impl::ball_turns(int c, const BallJoint& j) const {
  const Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const Quat rel = glm::conjugate(joint_frame(c, j.bone)) * b_.q[C.first + j.bone] *
                   glm::conjugate(r.bone_rest_frame[j.bone]);
  return decompose(j, glm::normalize(rel));
}

bool World::Impl::surely_within_limits(int c, int t) const {
  // flexion = mid + d with d in [-pi, pi] and the limits at mid -+ half the range, so inside is
  // cos d > cos(half range), and cos d = cos(raw - mid) needs no angle: (x cos mid + y sin mid)
  // over the length of (x, y), the arc tangent's arguments.
  const Character& C = chars_[c];
  const glm::dvec2 xy = hinge_cos_sin(c, t);
  const double x = xy.x, y = xy.y;
  return x * C.cos_mid[t] + y * C.sin_mid[t] > C.cos_inside[t] * std::sqrt(x * x + y * y);
}

bool World::Impl::fallen(int i, Solver solver) const {
  if (solver == Solver::xpbd) {
    return !(glm::length(rotvec(b_.target_q[i] * glm::conjugate(b_.q[i]))) < settings_.balance_angle);
  }
  const Vec3 err = rotation_vector(b_.target_q[i] * glm::conjugate(b_.q[i]));
  const double g = glm::length(settings_.gravity);
  const double drop = g > 0.0 ? glm::dot(b_.x[i] - b_.target_x[i], settings_.gravity / g) : 0.0;
  return glm::length(err) >= settings_.balance_angle || drop > settings_.balance_drop;
}

void World::Impl::write_outputs(int c) {
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const State& d = C.driver->state();
  State& s = C.state;
  const double scale = C.driver->body_transform().scale;  // (the state's units: character_body())
  s.command = d.command;
  s.activation = d.activation;
  s.target = d.target;
  for (int bone = 0; bone < r.bone_count(); ++bone) {
    const int i = C.first + bone;
    const Vec3 a = half_axis(i);
    C.segments[bone] = {b_.x[i] - a, b_.x[i] + a};
    s.start[bone] = C.segments[bone].start / scale;
    s.end[bone] = C.segments[bone].end / scale;
    s.rotation[bone] = glm::normalize(b_.q[i] * glm::conjugate(r.bone_rest_frame[bone]));
  }
  const bool articulated = C.art && b_.articulated[C.first];
  for (int t = 0; t < r.tendon_count(); ++t) {
    if (articulated) {
      s.flexion[t] = about_mid(C.art->flexion(t), C.mid[t]);
    } else if (C.slot_of[t] < 0) {
      s.flexion[t] = flexion(c, t);
    }
  }
  if (articulated) return;
  for (const BallJoint& j : C.balls) {  // each joint's turns decomposed once
    const Turns f = ball_turns(c, j);
    for (int k = 0; k < 3; ++k) {
      if (j.tendon[k] >= 0) s.flexion[j.tendon[k]] = f[k];
    }
  }
}

}  // namespace sinew
