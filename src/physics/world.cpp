#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "articulation.hpp"
#include "sinew/physics/world.hpp"

namespace sinew {
namespace {

constexpr int kCapsule = 0, kSphere = 1, kBox = 2;
constexpr double kTiny = 1e-12;

// An angle measured from the middle of its range, so that the far side of the range is where it
// wraps: mid + (angle - mid) into [-pi, pi].
double about_mid(double angle, double mid) {
  double d = angle - mid;  // (std::remainder is slower; one wrap is usual)
  while (d > kPi) d -= 2.0 * kPi;
  while (d < -kPi) d += 2.0 * kPi;
  return mid + d;
}

Vec3 rotvec(const Quat& dq) {  // small rotation vector of a unit quaternion
  const Vec3 v(dq.x, dq.y, dq.z);
  return dq.w < 0.0 ? -2.0 * v : 2.0 * v;
}

// The rotation vector dw that turn() took to get from q0 to q1 = dq q0: dq is (1, dw/2)
// normalised, so dw = 2 v / w. Inverting turn exactly, a free body's spin survives the substep's
// integrate-then-derive cycle (2 v alone, the sine of the half angle, loses (w h)^2 / 8 of it
// each substep: 0.6 % in 2 s at 7 rad/s).
Vec3 turn_rate(const Quat& dq) {
  const Vec3 v(dq.x, dq.y, dq.z);
  const double c = std::abs(dq.w);
  // Past cos(half angle) 0.9, a turn of 0.97 rad or more in one substep (a snap to an
  // animation, or a fast spin at a coarse substep), the true angle instead: 2 v / w grows without
  // bound toward a half turn.
  if (c >= 0.9) return (2.0 / dq.w) * v;
  const double s = glm::length(v);
  if (s <= kTiny) return Vec3(0.0);
  const double angle = 2.0 * std::atan2(s, c);
  return (dq.w < 0.0 ? -angle : angle) / s * v;
}

void turn(Quat& q, const Vec3& dw) {  // q advanced by the small rotation dw, renormalised
  // q + (0, dw/2) q, written out: the solver's most frequent operation.
  const double hx = 0.5 * dw.x, hy = 0.5 * dw.y, hz = 0.5 * dw.z;
  const double w = q.w - hx * q.x - hy * q.y - hz * q.z;
  const double x = q.x + hx * q.w + hy * q.z - hz * q.y;
  const double y = q.y + hy * q.w + hz * q.x - hx * q.z;
  const double z = q.z + hz * q.w + hx * q.y - hy * q.x;
  const double n2 = w * w + x * x + y * y + z * z;
  double inv;
  if (std::abs(n2 - 1.0) < 1e-4) {
    // A small turn leaves |q|^2 near 1: one Newton step of 1/sqrt from 1 is then exact to
    // (3/8)(n2 - 1)^2 < 4e-9, without the square root and division.
    inv = 1.5 - 0.5 * n2;
  } else if (n2 > 0.0) {
    inv = 1.0 / std::sqrt(n2);
  } else {  // as glm::normalize: a degenerate quaternion becomes the identity
    q = Quat(1, 0, 0, 0);
    return;
  }
  q = Quat(w * inv, x * inv, y * inv, z * inv);
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// An articulated bone's contact at on_bone, a point on its axis (its capsule's surface point is
// a radius rad along -normal), appended to out.
ArticulationContact& add_contact(std::vector<ArticulationContact>& out, int bone, double rad,
                                 const Vec3& on_bone, const Vec3& normal, double gap,
                                 double friction, const Vec3& other_point, std::uint64_t key) {
  ArticulationContact& k = out.emplace_back();
  k.bone = bone;
  k.point = on_bone - normal * rad;
  k.normal = normal;
  k.gap = gap;
  k.friction = friction;
  k.other_point = other_point;
  k.key = key;
  return k;
}

// Closest point to p on segment a-b, as the fraction along it.
double segment_param(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const double dd = glm::dot(d, d);
  return dd > kTiny ? std::clamp(glm::dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
}

// Closest points of segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9).
void segments_closest(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2, Vec3& c1,
                      Vec3& c2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) {
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = p1 + s * d1;
  c2 = p2 + t * d2;
}

// A point against a box: the nearest surface point, the outward normal there and the signed
// distance (negative inside).
struct BoxHit {
  Vec3 surface, normal;
  double distance;
};
BoxHit box_point(const Vec3& center, const Quat& rot, const Vec3& half, const Vec3& p) {
  const Vec3 local = glm::conjugate(rot) * (p - center);
  const Vec3 clamped = glm::clamp(local, -half, half);
  if (clamped != local) {
    const Vec3 d = local - clamped;
    const double len = glm::length(d);
    return {center + rot * clamped, rot * (d / len), len};
  }
  // Inside: leave through the nearest face.
  int axis = 0;
  double best = half.x - std::abs(local.x);
  for (int k = 1; k < 3; ++k) {
    const double gap = half[k] - std::abs(local[k]);
    if (gap < best) best = gap, axis = k;
  }
  Vec3 n(0.0), s = local;
  n[axis] = local[axis] < 0.0 ? -1.0 : 1.0;
  s[axis] = n[axis] * half[axis];
  return {center + rot * s, rot * n, -best};
}

// The point of segment a-b nearest a box, by alternating projections (they converge for two
// convex sets); a few rounds suffice for contact.
Vec3 segment_near_box(const Vec3& a, const Vec3& b, const Vec3& center, const Quat& rot,
                      const Vec3& half) {
  Vec3 s = 0.5 * (a + b);
  for (int k = 0; k < 4; ++k) {
    const Vec3 local = glm::clamp(glm::conjugate(rot) * (s - center), -half, half);
    s = a + segment_param(a, b, center + rot * local) * (b - a);
  }
  return s;
}

// Two boxes that touch: the contact normal (unit, from a toward b) and up to eight points, each
// a point of b's that lies inside a, the matching point on a's surface and the depth.
struct BoxBoxHit {
  Vec3 normal{0.0};
  int count = 0;
  Vec3 on_b[8], on_a[8];
  double depth[8];
};

// The separating-axis test over the 15 axes of two boxes (3 + 3 face normals and the 9 cross
// products of their edges; Gottschalk et al. 1996, "OBBTree"). The axis of least overlap names
// the contact: a face of one box, whose neighbour's nearest face is clipped to it (as the
// reference and incident faces of Box2D's and ODE's box solvers), or a pair of edges, whose
// closest points touch. Face axes win near-ties (within 5 % and 0.1 mm), so that resting boxes keep one
// reference face from step to step.
bool box_box(const Vec3& ca, const Quat& qa, const Vec3& ha, const Vec3& cb, const Quat& qb,
             const Vec3& hb, BoxBoxHit& hit) {
  const glm::dmat3 Ra = glm::mat3_cast(qa), Rb = glm::mat3_cast(qb);  // columns: the axes
  const Vec3 d = cb - ca;
  auto extent = [](const glm::dmat3& R, const Vec3& h, const Vec3& L) {
    return h.x * std::abs(glm::dot(R[0], L)) + h.y * std::abs(glm::dot(R[1], L)) +
           h.z * std::abs(glm::dot(R[2], L));
  };
  // Faces: a's (0-2), then b's (3-5).
  double face_overlap = 1e300;
  int face = -1;
  for (int k = 0; k < 6; ++k) {
    const Vec3 L = k < 3 ? Ra[k] : Rb[k - 3];
    const double o = extent(Ra, ha, L) + extent(Rb, hb, L) - std::abs(glm::dot(d, L));
    if (o < 0.0) return false;
    // b's face only when clearly better: a steady choice between near-equal faces.
    const bool better = k < 3 ? o < face_overlap : o < 0.95 * face_overlap - 1e-4;
    if (better) face_overlap = o, face = k;
  }
  double edge_overlap = 1e300;
  int edge_a = -1, edge_b = -1;
  Vec3 edge_axis(0.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Vec3 L = glm::cross(Ra[i], Rb[j]);
      const double len = glm::length(L);
      // Nearly parallel edges (within about 0.06 degrees): the face axes cover them, and their
      // closest points are ill-conditioned.
      if (len < 1e-3) continue;
      L /= len;
      const double o = extent(Ra, ha, L) + extent(Rb, hb, L) - std::abs(glm::dot(d, L));
      if (o < 0.0) return false;
      if (o < edge_overlap) edge_overlap = o, edge_a = i, edge_b = j, edge_axis = L;
    }
  }
  hit.count = 0;
  if (edge_a >= 0 && edge_overlap < 0.95 * face_overlap - 1e-4) {
    const Vec3 n = glm::dot(d, edge_axis) < 0.0 ? -edge_axis : edge_axis;
    // Each box's edge along its axis that lies furthest toward the other box.
    Vec3 pa = ca, pb = cb;
    for (int k = 0; k < 3; ++k) {
      if (k != edge_a) pa += (glm::dot(Ra[k], n) > 0.0 ? ha[k] : -ha[k]) * Ra[k];
      if (k != edge_b) pb += (glm::dot(Rb[k], n) < 0.0 ? hb[k] : -hb[k]) * Rb[k];
    }
    const Vec3 ea = ha[edge_a] * Ra[edge_a], eb = hb[edge_b] * Rb[edge_b];
    Vec3 on_a, on_b;
    segments_closest(pa - ea, pa + ea, pb - eb, pb + eb, on_a, on_b);
    hit.normal = n;
    hit.on_a[0] = on_a;
    hit.on_b[0] = on_b;
    hit.depth[0] = edge_overlap;
    hit.count = 1;
    return true;
  }
  // A face: the reference box's face toward the other (incident) box.
  const bool a_ref = face < 3;
  const glm::dmat3& R = a_ref ? Ra : Rb;
  const glm::dmat3& I = a_ref ? Rb : Ra;
  const Vec3 &cr = a_ref ? ca : cb, &ci = a_ref ? cb : ca;
  const Vec3 &hr = a_ref ? ha : hb, &hi = a_ref ? hb : ha;
  const int k = face % 3;
  const Vec3 n_ref = glm::dot(ci - cr, R[k]) < 0.0 ? -R[k] : R[k];  // toward the incident box
  // The incident face: the incident box's face most nearly against n_ref.
  int j = 0;
  for (int m = 1; m < 3; ++m) {
    if (std::abs(glm::dot(I[m], n_ref)) > std::abs(glm::dot(I[j], n_ref))) j = m;
  }
  const Vec3 face_center = ci + (glm::dot(I[j], n_ref) > 0.0 ? -hi[j] : hi[j]) * I[j];
  const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
  const Vec3 u = hi[j1] * I[j1], v = hi[j2] * I[j2];
  Vec3 poly[8] = {face_center + u + v, face_center - u + v, face_center - u - v,
                  face_center + u - v};
  int count = 4;
  // Sutherland-Hodgman against the four sides of the reference face.
  for (int side = 0; side < 4 && count > 0; ++side) {
    const Vec3 axis = (side & 1 ? -1.0 : 1.0) * R[(k + 1 + side / 2) % 3];
    const double limit = hr[(k + 1 + side / 2) % 3] + glm::dot(axis, cr);
    Vec3 out[8];
    int kept = 0;
    for (int m = 0; m < count; ++m) {
      const Vec3 &p = poly[m], &q = poly[(m + 1) % count];
      const double dp = glm::dot(axis, p) - limit, dq = glm::dot(axis, q) - limit;
      if (dp <= 0.0 && kept < 8) out[kept++] = p;
      if (((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) && kept < 8) {
        out[kept++] = p + (dp / (dp - dq)) * (q - p);
      }
    }
    count = kept;
    for (int m = 0; m < count; ++m) poly[m] = out[m];
  }
  const double plane = glm::dot(n_ref, cr) + hr[k];
  hit.normal = a_ref ? n_ref : -n_ref;
  for (int m = 0; m < count; ++m) {
    const double depth = plane - glm::dot(n_ref, poly[m]);
    if (depth <= 0.0) continue;
    const Vec3 on_ref = poly[m] + depth * n_ref;
    hit.on_b[hit.count] = a_ref ? poly[m] : on_ref;
    hit.on_a[hit.count] = a_ref ? on_ref : poly[m];
    hit.depth[hit.count] = depth;
    ++hit.count;
  }
  return hit.count > 0;
}

}  // namespace

World::World(const PhysicsSettings& settings) : settings_(settings) {
  SINEW_ASSERT(settings.step > 0.0 && settings.substeps >= 1 && settings.iterations >= 1);
}

int World::add_plane(const PlaneShape& p) {
  planes_.push_back(p);
  return static_cast<int>(planes_.size()) - 1;
}
int World::add_box(const BoxShape& b) {
  boxes_.push_back(b);
  return static_cast<int>(boxes_.size()) - 1;
}
int World::add_sphere(const SphereShape& s) {
  spheres_.push_back(s);
  return static_cast<int>(spheres_.size()) - 1;
}

void World::add_group(int first, int count) {
  // Room for 8 contacts a body and pass (a box has 8 corners; a capsule seldom touches more than
  // a few things at once), so that steps do not allocate as bodies pile up.
  contacts_.reserve(contacts_.capacity() + static_cast<std::size_t>(8 * count * settings_.iterations));
  const int g = static_cast<int>(group_first_.size());
  group_of_.resize(b_.x.size(), g);
  sleep_island_.push_back(-1);
  island_root_.push_back(g);
  island_ready_.push_back(0);
  group_first_.push_back(first);
  group_count_.push_back(count);
  group_lo_.emplace_back(0.0);
  group_hi_.emplace_back(0.0);
  group_passes_.push_back(settings_.iterations);
}

int World::add_raw_body() {
  body_lo_.emplace_back(0.0);
  body_hi_.emplace_back(0.0);
  Bodies& B = b_;
  B.x.emplace_back(0.0);
  B.v.emplace_back(0.0);
  B.w.emplace_back(0.0);
  B.x_prev.emplace_back(0.0);
  B.q.emplace_back(1, 0, 0, 0);
  B.q_prev.emplace_back(1, 0, 0, 0);
  B.inv_mass.push_back(0.0);
  B.mass.push_back(0.0);
  B.inv_inertia.emplace_back(0.0);
  B.inv_inertia_world.emplace_back(0.0);
  B.shape.push_back(kCapsule);
  B.radius.push_back(0.0);
  B.half_length.push_back(0.0);
  B.half.emplace_back(0.0);
  B.friction.push_back(0.5);
  B.restitution.push_back(0.0);
  B.blend.push_back(1.0);
  B.target_x.emplace_back(0.0);
  B.target_x0.emplace_back(0.0);
  B.target_q.emplace_back(1, 0, 0, 0);
  B.target_q0.emplace_back(1, 0, 0, 0);
  B.articulated.push_back(0);
  owner_.push_back(-1);
  bone_.push_back(-1);
  return static_cast<int>(B.x.size()) - 1;
}

Result<int> World::add_body(const BodyDef& d) {
  const double qn = std::sqrt(d.rotation.w * d.rotation.w + d.rotation.x * d.rotation.x +
                              d.rotation.y * d.rotation.y + d.rotation.z * d.rotation.z);
  const bool size_ok = d.kind == BodyDef::Kind::sphere
                           ? d.radius > 0.0 && std::isfinite(d.radius)
                           : d.half.x > 0.0 && d.half.y > 0.0 && d.half.z > 0.0 && finite(d.half);
  if (!size_ok) return Diagnostic{"", {}, "a projectile needs a finite size > 0"};
  if (!(d.mass > 0.0 && std::isfinite(d.mass))) {
    return Diagnostic{"", {}, "a projectile needs a finite mass > 0"};
  }
  if (!finite(d.position) || !finite(d.velocity) || !finite(d.angular_velocity) ||
      !(std::abs(qn - 1.0) < 1e-6) || !(d.friction >= 0.0 && std::isfinite(d.friction))) {
    return Diagnostic{"", {}, "a projectile needs finite position and velocities, a unit rotation "
                              "and a friction >= 0"};
  }
  if (!(d.restitution >= 0.0 && d.restitution <= 1.0)) {
    return Diagnostic{"", {}, "a projectile's restitution must lie in [0, 1]"};
  }
  const int i = add_raw_body();
  Bodies& B = b_;
  B.x[i] = B.x_prev[i] = d.position;
  B.q[i] = B.q_prev[i] = glm::normalize(d.rotation);
  B.v[i] = d.velocity;
  B.w[i] = d.angular_velocity;
  B.mass[i] = d.mass;
  B.inv_mass[i] = 1.0 / d.mass;
  B.friction[i] = d.friction;
  B.restitution[i] = d.restitution;
  if (d.kind == BodyDef::Kind::sphere) {
    B.shape[i] = kSphere;
    B.radius[i] = d.radius;
    B.inv_inertia[i] = Vec3(1.0 / (0.4 * d.mass * d.radius * d.radius));
  } else {
    B.shape[i] = kBox;
    B.half[i] = d.half;
    const Vec3 e = 2.0 * d.half, e2 = e * e;
    B.inv_inertia[i] = Vec3(12.0 / (d.mass * (e2.y + e2.z)), 12.0 / (d.mass * (e2.x + e2.z)),
                            12.0 / (d.mass * (e2.x + e2.y)));
  }
  refresh_inertia(i);
  bone_[i] = static_cast<int>(proj_.size());
  proj_.push_back(i);
  proj_asleep_.push_back(0);
  proj_still_.push_back(0.0);
  add_group(i, 1);
  return static_cast<int>(proj_.size()) - 1;
}

Result<int> World::add_character(std::shared_ptr<const Rig> rig, const CharacterDef& def) {
  SINEW_ASSERT(rig != nullptr);
  Character ch;
  ch.driver = std::make_unique<Skeleton>(rig);
  ch.driver->set_muscle_outputs(false);  // the bodies are drawn (character_state()), not these
  if (Status s = ch.driver->set_body_transform(def.body); !s) return s.errors();
  if (!finite(def.velocity)) return Diagnostic{"", {}, "character velocity must be finite"};
  if (!(def.tone >= 0.0 && def.tone <= 1.0)) {
    return Diagnostic{"", {}, "tone must lie in [0, 1]"};
  }
  const Rig& r = *rig;
  const int n = r.bone_count();
  ch.first = static_cast<int>(b_.x.size());
  ch.mode = def.mode;
  ch.scale = def.body.scale;
  ch.velocity = def.velocity;
  ch.tone = ch.tone_target = def.tone;
  ch.weight.assign(n, 1.0);
  ch.state = make_state(r);
  ch.segments.resize(n);
  ch.drive_flex.assign(r.tendon_count(), 0.0);
  ch.drive_ext.assign(r.tendon_count(), 0.0);

  // Capsule radius: the scene's, else the model's (a bone's radius attribute), else the bone's
  // thickest relaxed muscle, else a neighbour's.
  auto radius = capsule_radii(r, def.radius, ch.scale);
  if (!radius) return radius.errors();
  const std::vector<BoneBody> bodies = capsule_bodies(r, ch.scale, radius.value(), settings_.density);
  if (settings_.solver == Solver::articulated) {
    auto art = Articulation::build(r, ch.scale, bodies);
    if (!art) {
      return Diagnostic{"", {}, art.errors()[0].message + " (the articulated solver needs a "
                                                          "single tree; the xpbd solver takes any)"};
    }
    ch.art = std::make_unique<Articulation>(std::move(art.value()));
    // The characters step one after another: one set of working arrays stays in the cache.
    for (Character& other : chars_) {
      if (other.art) {
        ch.art->share_work(*other.art);
        break;
      }
    }
    ch.drives.assign(r.tendon_count(), JointDrive{});
  }

  // Torque a muscle gives at full activation: stress * cross section * a lever of a fifth of the
  // mean attachment distance (the paper's tendons have no lever at a straight joint; a fifth
  // gives the knee about 4 cm, near the patellar tendon's).
  ch.muscle_torque.assign(r.muscle_count(), 0.0);
  for (int m = 0; m < r.muscle_count(); ++m) {
    const int t = r.muscle_tendon[m];
    const double rad = r.muscle_radius[m] * ch.scale;
    const double lever = 0.1 * (r.tendon_a[t] + r.tendon_b[t]) * ch.scale;
    ch.muscle_torque[m] = settings_.muscle_stress * kPi * rad * rad * lever;
  }
  ch.ref.resize(r.tendon_count());
  ch.mid.resize(r.tendon_count());
  ch.axis_start.resize(r.tendon_count());
  ch.axis_end.resize(r.tendon_count());
  ch.ref_start.resize(r.tendon_count());
  ch.ref_end.resize(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) {
    ch.ref[t] = any_perpendicular(r.tendon_axis[t]);
    ch.mid[t] = r.tendon_rest_angle[t] - 0.5 * (r.tendon_min_angle[t] + r.tendon_max_angle[t]);
    const Quat to_start = glm::conjugate(r.bone_rest_frame[r.tendon_start[t]]);
    const Quat to_end = glm::conjugate(r.bone_rest_frame[r.tendon_end[t]]);
    ch.axis_start[t] = to_start * r.tendon_axis[t];
    ch.axis_end[t] = to_end * r.tendon_axis[t];
    ch.ref_start[t] = to_start * ch.ref[t];
    ch.ref_end[t] = to_end * ch.ref[t];
    const double half_range = 0.5 * (r.tendon_max_angle[t] - r.tendon_min_angle[t]) - 1e-6;
    ch.cos_mid.push_back(std::cos(ch.mid[t]));
    ch.sin_mid.push_back(std::sin(ch.mid[t]));
    ch.cos_inside.push_back(half_range >= kPi ? -2.0 : std::cos(std::max(half_range, 0.0)));
  }
  ch.weld.assign(n, Quat(1, 0, 0, 0));
  for (int b = 0; b < n; ++b) {
    const int p = r.bone_parent[b];
    if (p >= 0) ch.weld[b] = glm::conjugate(r.bone_rest_frame[p]) * r.bone_rest_frame[b];
  }

  const int c = static_cast<int>(chars_.size());
  for (int bone = 0; bone < n; ++bone) {
    const int i = add_raw_body();
    owner_[i] = c;
    bone_[i] = bone;
    const BoneBody& body = bodies[bone];
    b_.radius[i] = body.radius;
    b_.half_length[i] = 0.5 * r.bone_length[bone] * ch.scale;
    b_.mass[i] = body.mass;
    b_.friction[i] = settings_.ground_friction;
    // The capsule's solid-cylinder inertia, doubled for XPBD: slightly slower spins for a joint
    // solve that converges under impacts (measured: hinges and limits within 1 degree in a
    // 20 m/s wall slam at the default 8 x 3 passes). The articulation needs no such help.
    b_.inv_inertia[i] = 1.0 / ((ch.art ? 1.0 : 2.0) * body.inertia);
  }
  // A short connector bone between two long ones (a ball joint split into two hinges) would
  // have a tiny inertia, and a light body between heavy ones makes Gauss-Seidel converge
  // slowly: hinges twist under impacts. Each bone gets at least a quarter of its neighbours'
  // largest inertia, which changes the motion little (the connectors are small).
  std::vector<double> largest(n, 0.0);
  for (int bone = 0; bone < n; ++bone) {
    const Vec3& inv = b_.inv_inertia[ch.first + bone];
    largest[bone] = 1.0 / std::min({inv.x, inv.y, inv.z});
  }
  for (int bone = 0; bone < n && !ch.art; ++bone) {
    double floor = 0.0;
    for (int other = 0; other < n; ++other) {
      if (r.bone_parent[other] == bone || r.bone_parent[bone] == other) {
        floor = std::max(floor, 0.25 * largest[other]);
      }
    }
    Vec3& inv = b_.inv_inertia[ch.first + bone];
    for (int k = 0; k < 3; ++k) inv[k] = std::min(inv[k], 1.0 / std::max(floor, 1.0 / inv[k]));
  }
  chars_.push_back(std::move(ch));
  kinematic_.reserve(chars_.size());  // (so that a step need not allocate for it)
  Character& C = chars_.back();
  add_group(C.first, n);

  // Bone pairs that never collide with each other: joined, siblings at one joint, or touching
  // in the rest pose (their capsules were built overlapping or touching).
  C.no_collide.assign(static_cast<std::size_t>(n) * n, 0);
  reset_pose(c);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int pi = r.bone_parent[i], pj = r.bone_parent[j];
      bool skip = i == j || pi == j || pj == i || (pi >= 0 && pi == pj);
      if (!skip) {
        const int bi = C.first + i, bj = C.first + j;
        Vec3 c1, c2;
        const Vec3 ai = bone_axis_world(bi) * b_.half_length[bi];
        const Vec3 aj = bone_axis_world(bj) * b_.half_length[bj];
        segments_closest(b_.x[bi] - ai, b_.x[bi] + ai, b_.x[bj] - aj, b_.x[bj] + aj, c1, c2);
        // Touching counts to within the articulated solver's contact margin: a pair that
        // touches at rest through a short bone between them (the pelvis and the chest about the
        // spine) can move apart along their normal only to second order, and a contact there
        // would ask for unbounded joint speeds.
        skip = glm::length(c1 - c2) < b_.radius[bi] + b_.radius[bj] + ArticulationSettings{}.contact_margin;
      }
      C.no_collide[static_cast<std::size_t>(i) * n + j] = skip ? 1 : 0;
    }
  }
  return c;
}

Skeleton& World::skeleton(int c) { return *chars_.at(c).driver; }
const Skeleton& World::skeleton(int c) const { return *chars_.at(c).driver; }
Mode World::mode(int c) const { return chars_.at(c).mode; }
bool World::asleep(int c) const { return chars_.at(c).asleep; }
int World::last_passes(int c) const { return steps_ > 0 ? group_passes_[group_of_[chars_.at(c).first]] : 0; }
double World::tone(int c) const { return chars_.at(c).tone; }

void World::set_targets(int c, bool start_too) {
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

void World::reset_pose(int c) {
  Character& C = chars_.at(c);
  if (C.asleep) wake_island(C.first);  // what rests on it wakes, before it moves away
  set_targets(c, true);
  for (int bone = 0; bone < C.driver->rig().bone_count(); ++bone) {
    const int i = C.first + bone;
    b_.x[i] = b_.x_prev[i] = b_.target_x[i];
    b_.q[i] = b_.q_prev[i] = b_.target_q[i];
    b_.v[i] = C.velocity;
    b_.w[i] = Vec3(0.0);
  }
  refresh_inverse_mass(c);
  to_articulation(c);
  write_outputs(c);
}

void World::refresh_inverse_mass(int c) {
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

void World::set_mode(int c, Mode mode) {
  Character& C = chars_.at(c);
  if (C.mode == mode) return;
  if (mode == Mode::kinematic) {
    // The skeleton's body goes where the physical root is, so the root does not jump.
    const Rig& r = C.driver->rig();
    const State& s = C.driver->state();
    BodyTransform body = C.driver->body_transform();
    const int i = C.first;
    const Quat world = glm::normalize(b_.q[i] * glm::conjugate(r.bone_rest_frame[0]));
    body.rotation = glm::normalize(world * glm::conjugate(s.rotation[0]));
    body.translation = b_.x[i] - body.rotation * (body.scale * 0.5 * (s.start[0] + s.end[0]));
    const Status ok = C.driver->set_body_transform(body);
    SINEW_ASSERT(ok.ok());
    C.velocity = Vec3(0.0);
    // Blend from where the bodies are now to the animation over the next step, which moves
    // these targets to its start (set_targets) before it sets the clip's.
    for (int bone = 0; bone < r.bone_count(); ++bone) {
      b_.target_x[C.first + bone] = b_.x[C.first + bone];
      b_.target_q[C.first + bone] = b_.q[C.first + bone];
    }
    C.posed = ~std::uint64_t{0};  // (not the driver's pose: the next step sets them from it)
  }
  C.mode = mode;
  if (C.asleep) wake_island(C.first);
  C.still_for = 0.0;
  refresh_inverse_mass(c);
  to_articulation(c);
}

Status World::set_tone(int c, double value, double seconds) {
  Character& C = chars_.at(c);
  if (!(value >= 0.0 && value <= 1.0)) return Diagnostic{"", {}, "tone must lie in [0, 1]"};
  if (!(seconds >= 0.0 && std::isfinite(seconds))) {
    return Diagnostic{"", {}, "a tone fade must last a finite number of seconds >= 0"};
  }
  C.tone_target = value;
  C.wake = true;
  if (seconds == 0.0) {
    C.tone = value;
    C.tone_rate = 0.0;
  } else {
    C.tone_rate = std::abs(value - C.tone) / seconds;
  }
  return {};
}

Status World::set_chain_weight(int c, int bone, double weight) {
  Character& C = chars_.at(c);
  const Rig& r = C.driver->rig();
  if (bone < 0 || bone >= r.bone_count()) return Diagnostic{"", {}, "no such bone"};
  if (!(weight >= 0.0 && weight <= 1.0)) {
    return Diagnostic{"", {}, "a chain weight must lie in [0, 1]"};
  }
  // A subtree: the bone and every bone whose parent chain reaches it (parents come first).
  std::vector<char> in(r.bone_count(), 0);
  in[bone] = 1;
  for (int b = bone; b < r.bone_count(); ++b) {
    if (b == bone || (r.bone_parent[b] >= 0 && in[r.bone_parent[b]])) {
      in[b] = 1;
      C.weight[b] = weight;
    }
  }
  if (C.asleep) wake_island(C.first);
  C.still_for = 0.0;
  refresh_inverse_mass(c);
  return {};
}

Status World::apply_impulse(int c, int bone, const Vec3& point, const Vec3& impulse) {
  Character& C = chars_.at(c);
  if (bone < 0 || bone >= C.driver->rig().bone_count()) return Diagnostic{"", {}, "no such bone"};
  if (!finite(point) || !finite(impulse)) {
    return Diagnostic{"", {}, "an impulse needs a finite point and value"};
  }
  if (C.asleep) wake_island(C.first);
  C.still_for = 0.0;
  const int i = C.first + bone;
  if (b_.inv_mass[i] == 0.0) return {};
  if (b_.articulated[i]) {
    prescribe_animated(c);  // (a chain weight may have changed since the last step)
    C.art->apply_impulse(bone, point, impulse);
    from_articulation(c);
    return {};
  }
  b_.v[i] += impulse * b_.inv_mass[i];
  b_.w[i] += inv_inertia_times(i, glm::cross(point - b_.x[i], impulse));
  return {};
}

Vec3 World::bone_axis_world(int i) const { return b_.q[i] * Vec3(1.0, 0.0, 0.0); }

Vec3 World::inv_inertia_times(int i, const Vec3& v) const {
  // The orientation of the substep's start: XPBD's usual linearisation, and one matrix product.
  return b_.inv_inertia_world[i] * v;
}

void World::refresh_inertia(int i) {
  if (b_.inv_mass[i] == 0.0) {
    b_.inv_inertia_world[i] = glm::dmat3(0.0);
    return;
  }
  const glm::dmat3 R = glm::mat3_cast(b_.q[i]);
  glm::dmat3 D(0.0);
  D[0][0] = b_.inv_inertia[i].x, D[1][1] = b_.inv_inertia[i].y, D[2][2] = b_.inv_inertia[i].z;
  b_.inv_inertia_world[i] = R * D * glm::transpose(R);
}

double World::generalized_inv_mass(int i, const Vec3& r, const Vec3& n) const {
  if (i < 0 || b_.inv_mass[i] == 0.0) return 0.0;
  const Vec3 rn = glm::cross(r, n);
  return b_.inv_mass[i] + glm::dot(rn, inv_inertia_times(i, rn));
}

double World::angular_inv_mass(int i, const Vec3& n) const {
  if (i < 0 || b_.inv_mass[i] == 0.0) return 0.0;
  return glm::dot(n, inv_inertia_times(i, n));
}

double World::positional(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& corr,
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

double World::angular(int b1, int b2, const Vec3& corr, double alpha, double max_lambda) {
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

double World::flexion(int c, int t) const {
  const Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const int p = C.first + r.tendon_start[t], e = C.first + r.tendon_end[t];
  const Vec3 a = b_.q[p] * C.axis_start[t], up = b_.q[p] * C.ref_start[t];
  const Vec3 ue = b_.q[e] * C.ref_end[t];
  return about_mid(std::atan2(glm::dot(a, glm::cross(up, ue)), glm::dot(up, ue)), C.mid[t]);
}

bool World::surely_within_limits(int c, int t) const {
  // flexion = mid + d with d in [-pi, pi] and the limits at mid -+ half the range, so inside is
  // cos d > cos(half range), and cos d = cos(raw - mid) needs no angle: (x cos mid + y sin mid)
  // over the length of (x, y), the arc tangent's arguments.
  const Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const int p = C.first + r.tendon_start[t], e = C.first + r.tendon_end[t];
  const Vec3 a = b_.q[p] * C.axis_start[t], up = b_.q[p] * C.ref_start[t];
  const Vec3 ue = b_.q[e] * C.ref_end[t];
  const double y = glm::dot(a, glm::cross(up, ue)), x = glm::dot(up, ue);
  return x * C.cos_mid[t] + y * C.sin_mid[t] > C.cos_inside[t] * std::sqrt(x * x + y * y);
}

void World::solve_character(int c, double h, bool springs, bool backward) {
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
      const double alpha = wgt / (1.0 - wgt) * 1e-4 / h2;
      positional(-1, Vec3(0.0), i, Vec3(0.0), b_.target_x[i] - b_.x[i], alpha);
      angular(-1, i, rotvec(b_.target_q[i] * glm::conjugate(b_.q[i])), alpha);
    }
    const int pb = r.bone_parent[bone];
    if (pb < 0) {
      // Balance, the "hand of god" of game ragdolls: a living body's root turns toward the
      // animated root, with a torque that a hard enough hit overcomes; past balance_angle the
      // body has fallen and stops trying.
      const double tau = C.tone * settings_.balance_torque;
      if (springs && tau > 0.0 && wgt == 1.0 && b_.inv_mass[i] > 0.0) {
        const Vec3 err = rotvec(b_.target_q[i] * glm::conjugate(b_.q[i]));
        if (glm::length(err) < settings_.balance_angle) {
          angular(-1, i, err, settings_.drive_angle / (tau * h2), tau * h2);
        }
      }
      continue;
    }
    const int p = C.first + pb;
    if (b_.inv_mass[i] == 0.0 && b_.inv_mass[p] == 0.0) continue;
    // The joint: the child's start stays on the parent's end.
    const Vec3 rp = bone_axis_world(p) * b_.half_length[p];
    const Vec3 rc = -bone_axis_world(i) * b_.half_length[i];
    positional(p, rp, i, rc, (b_.x[p] + rp) - (b_.x[i] + rc), 0.0);
    const int t = r.bone_tendon[bone];
    if (t < 0) {  // no tendon: a rigid joint
      angular(p, i, rotvec(b_.q[p] * C.weld[bone] * glm::conjugate(b_.q[i])), 0.0);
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

bool World::fallen(int i) const {
  const Vec3 err = rotation_vector(b_.target_q[i] * glm::conjugate(b_.q[i]));
  const double g = glm::length(settings_.gravity);
  const double drop = g > 0.0 ? glm::dot(b_.x[i] - b_.target_x[i], settings_.gravity / g) : 0.0;
  return glm::length(err) >= settings_.balance_angle || drop > settings_.balance_drop;
}

void World::contact(int b, const Vec3& point, const Vec3& normal, double depth, double friction,
                    int other, const Vec3& other_point) {
  const Vec3 rb = point - b_.x[b];
  const Vec3 ro = other >= 0 ? other_point - b_.x[other] : Vec3(0.0);
  // The normal push only; friction acts on velocities (contact_velocities), since a positional
  // friction pass here, solved contact by contact, makes resting bodies creep.
  const double lambda = positional(other, ro, b, rb, normal * depth, 0.0);
  contacts_.push_back({b, other, rb, ro, normal, lambda, friction, bounce(b, rb, other, ro, normal), 1});
}

double World::bounce(int b, const Vec3& rb, int other, const Vec3& ro, const Vec3& n) const {
  // Müller et al. 2020, 3.6: the normal speed after the velocity pass is -e times the one
  // before the substep's solve (the velocities stay those of its start until it ends).
  const double e = std::max(b_.restitution[b], other >= 0 ? b_.restitution[other] : 0.0);
  if (e == 0.0) return 0.0;
  const double approach = glm::dot(point_velocity(b, rb) - (other >= 0 ? point_velocity(other, ro) : Vec3(0.0)), n);
  return approach < -settings_.bounce_speed ? -e * approach : 0.0;
}

void World::contact_patch(int b, int other, const Vec3& n, int count, const Vec3* on_b,
                          const Vec3* on_other, const double* depth, double friction) {
  // Jacobi within the patch: every point's multiplier from the same state, each applied at
  // 1/count (the points share one push; Gauss-Seidel point by point would turn a box that was
  // hit squarely).
  SINEW_ASSERT(count >= 1 && count <= 8);
  const bool move_b = b_.inv_mass[b] > 0.0, move_o = other >= 0 && b_.inv_mass[other] > 0.0;
  Vec3 push(0.0), turn_b(0.0), turn_o(0.0);
  for (int k = 0; k < count; ++k) {
    const Vec3 rb = on_b[k] - b_.x[b];
    const Vec3 ro = other >= 0 ? on_other[k] - b_.x[other] : Vec3(0.0);
    const double w = generalized_inv_mass(b, rb, n) + generalized_inv_mass(other, ro, n);
    const double lambda = w > 0.0 ? depth[k] / w / count : 0.0;
    push += lambda * n;
    turn_b += lambda * glm::cross(rb, n);
    turn_o += lambda * glm::cross(ro, n);
    contacts_.push_back({b, other, rb, ro, n, lambda, friction, bounce(b, rb, other, ro, n), count - k});
  }
  if (move_b) {
    b_.x[b] += push * b_.inv_mass[b];
    turn(b_.q[b], inv_inertia_times(b, turn_b));
  }
  if (move_o) {
    b_.x[other] -= push * b_.inv_mass[other];
    turn(b_.q[other], -inv_inertia_times(other, turn_o));
  }
}

void World::solve_contacts(int pass) {
  const int count = static_cast<int>(b_.x.size());
  const bool ground = settings_.ground;
  const PlaneShape ground_plane{Vec3(0, 1, 0), settings_.ground_height, settings_.ground_friction};
  const int plane_count = static_cast<int>(planes_.size()) + (ground ? 1 : 0);
  for (int i = 0; i < count; ++i) {
    const int kind = b_.shape[i];
    const double rad = b_.radius[i];
    const bool moving = b_.inv_mass[i] > 0.0 && !b_.articulated[i];
    if (!moving || pass >= group_passes_[group_of_[i]]) continue;
    const double mu_self = b_.friction[i];
    // Probe points: a capsule's two end centres, a sphere's centre, a box's corners.
    auto for_probe = [&](auto&& fn) {
      if (kind == kCapsule) {
        const Vec3 a = bone_axis_world(i) * b_.half_length[i];
        fn(b_.x[i] - a, rad);
        fn(b_.x[i] + a, rad);
      } else if (kind == kSphere) {
        fn(b_.x[i], rad);
      } else {
        for (int k = 0; k < 8; ++k) {
          const Vec3 s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
          fn(b_.x[i] + b_.q[i] * (s * b_.half[i]), 0.0);
        }
      }
    };
    for (int pl = 0; pl < plane_count; ++pl) {
      const PlaneShape& P = pl < static_cast<int>(planes_.size()) ? planes_[pl] : ground_plane;
      const double mu = std::sqrt(P.friction * mu_self);
      if (kind == kBox) {  // the corners below the plane: one patch, as on a box
        Vec3 on_box[8], on_plane[8];
        double depth[8];
        int below = 0;
        for_probe([&](const Vec3& c, double) {
          const double d = glm::dot(P.normal, c) - P.offset;
          if (d < 0.0) on_box[below] = c, on_plane[below] = c - P.normal * d, depth[below++] = -d;
        });
        if (below > 0) contact_patch(i, -1, P.normal, below, on_box, on_plane, depth, mu);
        continue;
      }
      for_probe([&](const Vec3& c, double r) {
        const double d = glm::dot(P.normal, c) - P.offset;
        if (d < r) {
          const Vec3 pt = c - P.normal * r;
          contact(i, pt, P.normal, r - d, mu, -1, pt);
        }
      });
    }
    for (const BoxShape& X : boxes_) {
      auto hit = [&](const Vec3& c, double r) {
        const BoxHit bh = box_point(X.center, X.rotation, X.half, c);
        if (bh.distance < r) {
          contact(i, c - bh.normal * r, bh.normal, r - bh.distance,
                  std::sqrt(X.friction * mu_self), -1, bh.surface);
        }
      };
      if (kind == kBox) {  // box against box: the separating axes, as between two bodies
        BoxBoxHit bb;
        if (!box_box(X.center, X.rotation, X.half, b_.x[i], b_.q[i], b_.half[i], bb)) continue;
        contact_patch(i, -1, bb.normal, bb.count, bb.on_b, bb.on_a, bb.depth,
                      std::sqrt(X.friction * mu_self));
        continue;
      }
      for_probe(hit);
      if (kind == kCapsule) {
        const Vec3 a = bone_axis_world(i) * b_.half_length[i];
        hit(segment_near_box(b_.x[i] - a, b_.x[i] + a, X.center, X.rotation, X.half), rad);
      }
    }
    for (const SphereShape& S : spheres_) {
      auto hit = [&](const Vec3& c, double r) {
        const Vec3 d = c - S.center;
        const double len = glm::length(d);
        if (len < r + S.radius && len > kTiny) {
          const Vec3 n = d / len;
          contact(i, c - n * r, n, r + S.radius - len, std::sqrt(S.friction * mu_self), -1,
                  S.center + n * S.radius);
        }
      };
      if (kind == kCapsule) {
        const Vec3 a = bone_axis_world(i) * b_.half_length[i];
        const Vec3 e0 = b_.x[i] - a, e1 = b_.x[i] + a;
        hit(e0 + segment_param(e0, e1, S.center) * (e1 - e0), rad);
      } else if (kind == kSphere) {
        hit(b_.x[i], rad);
      } else {
        const BoxHit bh = box_point(b_.x[i], b_.q[i], b_.half[i], S.center);
        if (bh.distance < S.radius) {
          const Vec3 n = -bh.normal;  // pushes the box away from the sphere
          contact(i, bh.surface, n, S.radius - bh.distance, std::sqrt(S.friction * mu_self), -1,
                  S.center + n * S.radius);
        }
      }
    }
  }

  // Dynamic pairs. Broad phase: bounding boxes of every body and of every group (a character's
  // bones, or one projectile); only overlapping groups are paired, body by body. Pairs run in a
  // fixed order (groups by index, bodies by index) for determinism. A group past its passes has
  // not moved since its last one, so its boxes stand.
  const int groups = static_cast<int>(group_first_.size());
  for (int g = 0; g < groups; ++g) {
    if (pass >= group_passes_[g]) continue;
    Vec3 lo(1e300), hi(-1e300);
    for (int i = group_first_[g]; i < group_first_[g] + group_count_[g]; ++i) {
      Vec3 ext = Vec3(b_.radius[i]);
      if (b_.shape[i] == kCapsule) ext += glm::abs(bone_axis_world(i)) * b_.half_length[i];
      if (b_.shape[i] == kBox) {
        const glm::dmat3 R = glm::mat3_cast(b_.q[i]);  // columns: the box's axes
        ext = glm::abs(R[0]) * b_.half[i].x + glm::abs(R[1]) * b_.half[i].y + glm::abs(R[2]) * b_.half[i].z;
      }
      body_lo_[i] = b_.x[i] - ext;
      body_hi_[i] = b_.x[i] + ext;
      lo = glm::min(lo, body_lo_[i]);
      hi = glm::max(hi, body_hi_[i]);
    }
    group_lo_[g] = lo;
    group_hi_[g] = hi;
  }
  auto overlap = [](const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
    return alo.x <= bhi.x && blo.x <= ahi.x && alo.y <= bhi.y && blo.y <= ahi.y && alo.z <= bhi.z &&
           blo.z <= ahi.z;
  };
  for (int g = 0; g < groups; ++g) {
    const int g0 = group_first_[g], g1 = g0 + group_count_[g];
    // An articulated character's contacts (with the static world, projectiles, animated and
    // other articulated characters, itself) are its articulation's rows (articulation_contacts).
    if (b_.articulated[g0]) continue;
    if (settings_.self_collision && owner_[g0] >= 0 && pass < group_passes_[g]) {
      const Character& C = chars_[owner_[g0]];
      const std::size_t n = C.weight.size();
      for (int i = g0; i < g1; ++i) {
        for (int j = i + 1; j < g1; ++j) {
          if (C.no_collide[static_cast<std::size_t>(bone_[i]) * n + bone_[j]]) continue;
          if (!overlap(body_lo_[i], body_hi_[i], body_lo_[j], body_hi_[j])) continue;
          pair_contact(i, j);
        }
      }
    }
    for (int h = g + 1; h < groups; ++h) {
      if (pass >= std::max(group_passes_[g], group_passes_[h]) || b_.articulated[group_first_[h]]) continue;
      if (!overlap(group_lo_[g], group_hi_[g], group_lo_[h], group_hi_[h])) continue;
      const int h0 = group_first_[h], h1 = h0 + group_count_[h];
      for (int i = g0; i < g1; ++i) {
        for (int j = h0; j < h1; ++j) {
          if (!overlap(body_lo_[i], body_hi_[i], body_lo_[j], body_hi_[j])) continue;
          // An awake body touching a sleeping island wakes it before the touch is solved, so
          // that the hit is shared from the first pass (an island sleeps only as a whole, so an
          // awake body touching a sleeper has just arrived or just woken).
          if (sleeping(i) != sleeping(j) && pair_contact(i, j, false)) {
            wake_island(sleeping(i) ? i : j);
          }
          if (!pair_contact(i, j)) continue;
          island_unite(g, h);
          // Touching, both take the passes of the one with more (a hit on a still body).
          group_passes_[g] = group_passes_[h] = std::max(group_passes_[g], group_passes_[h]);
        }
      }
    }
  }
}

bool World::slow(int i, double factor) const {
  const double limit = factor * settings_.sleep_speed;
  return glm::length(b_.v[i]) < limit && glm::length(b_.w[i]) * 0.1 < limit;
}

void World::set_group_asleep(int g, bool asleep) {
  const int first = group_first_[g];
  if (owner_[first] >= 0) {
    const int c = owner_[first];
    Character& C = chars_[c];
    C.asleep = asleep;
    C.still_for = 0.0;
    if (asleep) {
      for (int bone = 0; bone < group_count_[g]; ++bone) b_.v[first + bone] = b_.w[first + bone] = Vec3(0.0);
    }
    refresh_inverse_mass(c);
    to_articulation(c);
  } else {
    proj_asleep_[bone_[first]] = asleep ? 1 : 0;
    proj_still_[bone_[first]] = 0.0;
    if (asleep) b_.v[first] = b_.w[first] = Vec3(0.0);
    b_.inv_mass[first] = asleep ? 0.0 : 1.0 / b_.mass[first];
    refresh_inertia(first);
  }
  sleep_island_[g] = asleep ? sleep_island_[g] : -1;
}

void World::wake_island(int body) {
  const int island = sleep_island_[group_of_[body]];
  if (island < 0) return;
  // Woken mid-step (touched), the island may be a stack or be hit: it takes every pass for the
  // rest of the step. (Woken between steps, the next step's start decides.)
  for (std::size_t g = 0; g < sleep_island_.size(); ++g) {
    if (sleep_island_[g] != island) continue;
    set_group_asleep(static_cast<int>(g), false);
    if (stepping_) group_passes_[g] = passes_ = settings_.iterations;
  }
}

int World::island_find(int g) {
  while (island_root_[g] != g) g = island_root_[g] = island_root_[island_root_[g]];
  return g;
}

void World::island_unite(int a, int b) {
  const int ra = island_find(a), rb = island_find(b);
  if (ra != rb) island_root_[std::max(ra, rb)] = std::min(ra, rb);
}

void World::fall_asleep() {
  // Islands: the groups that touched this step, united as they touched (island_unite). One
  // sleeps when each of its groups may sleep (a physical character or a projectile, awake) and
  // has been still for sleep_time. Its id is its root group's index, which no other sleeping
  // island can hold (the root sleeps in it), and two sleeping islands never touch (a touch
  // wakes).
  const int groups = static_cast<int>(group_first_.size());
  for (int g = 0; g < groups; ++g) island_ready_[g] = 1;
  auto ready = [&](int g) {
    const int first = group_first_[g];
    if (owner_[first] < 0) {
      return proj_asleep_[bone_[first]] == 0 && proj_still_[bone_[first]] >= settings_.sleep_time;
    }
    const Character& C = chars_[owner_[first]];
    return C.mode == Mode::physics && !C.asleep && C.still_for >= settings_.sleep_time;
  };
  for (int g = 0; g < groups; ++g) {
    if (!ready(g)) island_ready_[island_find(g)] = 0;
  }
  for (int g = 0; g < groups; ++g) {
    const int r = island_find(g);
    if (!island_ready_[r]) continue;
    set_group_asleep(g, true);
    sleep_island_[g] = r;
  }
}

bool World::pair_contact(int i, int j, bool solve) {
  if (solve && b_.inv_mass[i] == 0.0 && b_.inv_mass[j] == 0.0) return false;  // neither moves
  const int ki = b_.shape[i], kj = b_.shape[j];
  const double mu = std::sqrt(b_.friction[i] * b_.friction[j]);
  if (ki != kBox && kj != kBox) {  // capsules and spheres: segments with radii
    const Vec3 ai = ki == kCapsule ? bone_axis_world(i) * b_.half_length[i] : Vec3(0.0);
    const Vec3 aj = kj == kCapsule ? bone_axis_world(j) * b_.half_length[j] : Vec3(0.0);
    Vec3 ci, cj;
    segments_closest(b_.x[i] - ai, b_.x[i] + ai, b_.x[j] - aj, b_.x[j] + aj, ci, cj);
    const Vec3 d = cj - ci;
    const double len = glm::length(d), sum = b_.radius[i] + b_.radius[j];
    if (!(len < sum && len > kTiny)) return false;
    const Vec3 n = d / len;  // from i toward j
    if (solve) contact(j, cj - n * b_.radius[j], n, sum - len, mu, i, ci + n * b_.radius[i]);
    return true;
  }
  if (ki == kBox && kj == kBox) {
    BoxBoxHit hit;
    if (!box_box(b_.x[i], b_.q[i], b_.half[i], b_.x[j], b_.q[j], b_.half[j], hit)) return false;
    if (solve) contact_patch(j, i, hit.normal, hit.count, hit.on_b, hit.on_a, hit.depth, mu);
    return true;
  }
  const int box = ki == kBox ? i : j, other = ki == kBox ? j : i;
  Vec3 c = b_.x[other];
  if (b_.shape[other] == kCapsule) {
    const Vec3 a = bone_axis_world(other) * b_.half_length[other];
    c = segment_near_box(b_.x[other] - a, b_.x[other] + a, b_.x[box], b_.q[box], b_.half[box]);
  }
  const BoxHit bh = box_point(b_.x[box], b_.q[box], b_.half[box], c);
  const double r = b_.radius[other];
  if (bh.distance >= r) return false;
  if (solve) contact(other, c - bh.normal * r, bh.normal, r - bh.distance, mu, box, bh.surface);
  return true;
}

Vec3 World::point_velocity(int i, const Vec3& r) const { return b_.v[i] + glm::cross(b_.w[i], r); }

void World::velocity_impulse(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& p) {
  if (b2 >= 0 && b_.inv_mass[b2] > 0.0) {
    b_.v[b2] += p * b_.inv_mass[b2];
    b_.w[b2] += inv_inertia_times(b2, glm::cross(r2, p));
  }
  if (b1 >= 0 && b_.inv_mass[b1] > 0.0) {
    b_.v[b1] -= p * b_.inv_mass[b1];
    b_.w[b1] -= inv_inertia_times(b1, glm::cross(r1, p));
  }
}

void World::patch_velocities(const Contact* patch, int count, double h) {
  // As contact_velocities, but the patch's points are solved together: sequential impulses over
  // its points, swept until they settle (a symmetric hit then ends symmetric, which one sweep
  // would not give), each point accumulating its normal impulse and a friction impulse held
  // within mu times its net normal impulse. No rolling resistance: a flat patch does not roll.
  SINEW_ASSERT(count >= 1 && count <= 8);
  double normal[8];
  Vec3 tangential[8];
  for (int m = 0; m < count; ++m) normal[m] = 0.0, tangential[m] = Vec3(0.0);
  auto relative = [&](const Contact& k) {
    return point_velocity(k.body, k.rb) - (k.other >= 0 ? point_velocity(k.other, k.ro) : Vec3(0.0));
  };
  for (int sweep = 0; sweep < 16; ++sweep) {
    double change = 0.0;  // the sweep's largest change of a point's speed, m/s
    for (int m = 0; m < count; ++m) {
      const Contact& k = patch[m];
      const double w = generalized_inv_mass(k.other, k.ro, k.normal) +
                       generalized_inv_mass(k.body, k.rb, k.normal);
      if (w <= 0.0) continue;
      const double dn = (k.bounce - glm::dot(relative(k), k.normal)) / w;
      normal[m] += dn;
      velocity_impulse(k.other, k.ro, k.body, k.rb, dn * k.normal);
      change = std::max(change, std::abs(dn) * w);
      const Vec3 vr = relative(k);
      const Vec3 vt = vr - k.normal * glm::dot(vr, k.normal);
      const double speed = glm::length(vt);
      Vec3 want = tangential[m];
      if (speed > kTiny) {
        const Vec3 t = vt / speed;
        const double wt =
            generalized_inv_mass(k.other, k.ro, t) + generalized_inv_mass(k.body, k.rb, t);
        want -= (speed / wt) * t;
      }
      const double limit = k.friction * std::max(k.lambda / h + normal[m], 0.0);
      const double size = glm::length(want);
      if (size > limit) want *= limit / size;
      const Vec3 dt = want - tangential[m];
      tangential[m] = want;
      velocity_impulse(k.other, k.ro, k.body, k.rb, dt);
      change = std::max(change, glm::length(dt) * w);
    }
    if (change < 1e-9) break;
  }
  // Static friction: when every point held (friction below its limit), the patch stuck, and the
  // substep's slip of its centre along the surface (gravity's pull on a slope, which friction on
  // velocities alone leaves behind as a creep of g sin(a) h^2 a substep) is undone as well.
  bool stuck = true;
  Vec3 rb(0.0), ro(0.0);
  for (int m = 0; m < count && stuck; ++m) {
    const Contact& k = patch[m];
    const double limit = k.friction * std::max(k.lambda / h + normal[m], 0.0);
    stuck = glm::length(tangential[m]) < limit;
    rb += k.rb / static_cast<double>(count);
    ro += k.ro / static_cast<double>(count);
  }
  if (!stuck) return;
  const Contact& k = patch[0];
  auto slip_of = [&](int i, const Vec3& r) {
    if (i < 0) return Vec3(0.0);
    return (b_.x[i] + r) - (b_.x_prev[i] + b_.q_prev[i] * (glm::conjugate(b_.q[i]) * r));
  };
  const Vec3 slip = slip_of(k.body, rb) - slip_of(k.other, ro);
  const Vec3 along = slip - k.normal * glm::dot(slip, k.normal);
  positional(k.other, ro, k.body, rb, -along, 0.0);
}

// Müller et al. 2020, 3.6: contacts end with the normal speed their restitution gives (none
// by default), removing both the approach that the position pass left and the push-out it
// added; then Coulomb friction stops the sliding as far as the normal impulse allows.
void World::contact_velocities(double h) {
  for (std::size_t index = 0; index < contacts_.size(); ++index) {
    const Contact& k = contacts_[index];
    if (k.patch > 1) {
      patch_velocities(&k, k.patch, h);
      index += static_cast<std::size_t>(k.patch) - 1;
      continue;
    }
    auto relative = [&] {
      return point_velocity(k.body, k.rb) -
             (k.other >= 0 ? point_velocity(k.other, k.ro) : Vec3(0.0));
    };
    const double vn = glm::dot(relative(), k.normal);
    const double w = generalized_inv_mass(k.other, k.ro, k.normal) +
                     generalized_inv_mass(k.body, k.rb, k.normal);
    if (w <= 0.0) continue;
    const double jn = (k.bounce - vn) / w;
    velocity_impulse(k.other, k.ro, k.body, k.rb, jn * k.normal);
    const Vec3 vr = relative();
    const Vec3 vt = vr - k.normal * glm::dot(vr, k.normal);
    const double speed = glm::length(vt);
    if (speed < kTiny) continue;
    const Vec3 t = vt / speed;
    const double wt =
        generalized_inv_mass(k.other, k.ro, t) + generalized_inv_mass(k.body, k.rb, t);
    // The contact's net normal impulse this substep: the position pass's push, less what the
    // velocity pass took back of the speed that push left.
    const double normal_impulse = std::max(k.lambda / h + jn, 0.0);
    const double jt = std::min(speed / wt, k.friction * normal_impulse);
    velocity_impulse(k.other, k.ro, k.body, k.rb, -jt * t);
    // Rolling resistance (a round capsule on a plane would roll for ever): a torque against
    // the rolling of up to rolling_friction * radius * the normal force.
    Vec3 roll = b_.w[k.body] - (k.other >= 0 ? b_.w[k.other] : Vec3(0.0));
    roll -= k.normal * glm::dot(roll, k.normal);
    const double rate = glm::length(roll);
    if (rate < kTiny) continue;
    const Vec3 axis = roll / rate;
    const double wr = angular_inv_mass(k.body, axis) + angular_inv_mass(k.other, axis);
    if (wr <= 0.0) continue;
    const double jr = std::min(rate / wr, settings_.rolling_friction * b_.radius[k.body] * normal_impulse);
    b_.w[k.body] -= inv_inertia_times(k.body, jr * axis);
    if (k.other >= 0) b_.w[k.other] += inv_inertia_times(k.other, jr * axis);
  }
}

void World::damp(double h) {
  for (int c = 0; c < character_count(); ++c) {
    const Character& C = chars_[c];
    if (C.art) continue;  // its drives damp in its articulation
    const Rig& r = C.driver->rig();
    for (int t = 0; t < r.tendon_count(); ++t) {
      const int p = C.first + r.tendon_start[t], e = C.first + r.tendon_end[t];
      const Vec3 a = b_.q[p] * C.axis_start[t];
      const double w = angular_inv_mass(p, a) + angular_inv_mass(e, a);
      if (w <= 0.0) continue;
      // Joint friction plus the muscles' own damping (a tenth of a second at their stiffness).
      const double k = std::max(C.drive_flex[t], C.drive_ext[t]) / settings_.drive_angle;
      const double d = settings_.joint_damping + 0.05 * k;
      const double rel = glm::dot(b_.w[e] - b_.w[p], a);
      // Implicit, so that any damping only ever slows the joint: impulse <= what stops it.
      const double J = -rel * (d * h / (1.0 + d * h * w));
      b_.w[e] += inv_inertia_times(e, J * a);
      b_.w[p] -= inv_inertia_times(p, J * a);
    }
  }
}

void World::gyroscopic(int i, double h) {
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

void World::substep(double h, double s) {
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
  contacts_.clear();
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
  for (int i = 0; i < count; ++i) {
    if (b_.articulated[i]) continue;
    b_.v[i] = (b_.x[i] - b_.x_prev[i]) / h;
    b_.w[i] = turn_rate(b_.q[i] * glm::conjugate(b_.q_prev[i])) / h;
  }
  contact_velocities(h);
  damp(h);
  for (int i = 0; i < count; ++i) {
    if (b_.articulated[i]) continue;
    if (!finite(b_.x[i]) || !finite(b_.v[i]) || !finite(b_.w[i]) ||
        !std::isfinite(b_.q[i].w)) {
      b_.x[i] = b_.x_prev[i];
      b_.q[i] = b_.q_prev[i];
      b_.v[i] = b_.w[i] = Vec3(0.0);
      if (runaway_body_ < 0) runaway_body_ = i;
      continue;
    }
    const double speed = glm::length(b_.v[i]);
    if (speed > settings_.max_speed) {
      b_.v[i] *= settings_.max_speed / speed;
      // An animated bone may jump (a switch to kinematic mode snaps it to the clip): only a
      // simulated one running away is an error.
      if (runaway_body_ < 0 && b_.inv_mass[i] > 0.0) runaway_body_ = i;
    }
    const double spin = glm::length(b_.w[i]);
    const double max_spin = 1000.0;  // rad/s
    if (spin > max_spin) b_.w[i] *= max_spin / spin;
  }
}

bool World::slow_group(int g, double dt) const {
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

Status World::step() {
  const double dt = settings_.step;
  for (int c = 0; c < character_count(); ++c) {
    Character& C = chars_[c];
    if (C.tone != C.tone_target) {
      C.wake = true;  // a fading tone keeps the body awake
      const double delta = C.tone_rate * dt;
      C.tone = C.tone < C.tone_target ? std::min(C.tone + delta, C.tone_target)
                                      : std::max(C.tone - delta, C.tone_target);
    }
    if (C.mode == Mode::kinematic && C.velocity != Vec3(0.0)) {
      BodyTransform body = C.driver->body_transform();
      body.translation += C.velocity * dt;
      const Status ok = C.driver->set_body_transform(body);
      SINEW_ASSERT(ok.ok());
    }
    C.driver->update(dt);
    set_targets(c, false);
    // A pose that the muscles are asked to change wakes the body.
    const Rig& rr = C.driver->rig();
    for (int bone = 0; bone < rr.bone_count() && C.asleep; ++bone) {
      const int i = C.first + bone;
      if (b_.target_q[i] != b_.target_q0[i]) C.wake = true;
    }
    if (C.wake && C.asleep) wake_island(C.first);
    C.wake = false;
    // This step's strongest pull of each tendon, each way.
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
  runaway_body_ = -1;
  // Each group's passes: the fewest if it is slow (raised mid-step by a touch or a wake).
  const int most = settings_.iterations, least = std::clamp(settings_.min_iterations, 1, most);
  passes_ = 0;
  for (std::size_t g = 0; g < group_first_.size(); ++g) {
    group_passes_[g] = least < most && slow_group(static_cast<int>(g), dt) ? least : most;
    passes_ = std::max(passes_, group_passes_[g]);
  }
  for (std::size_t g = 0; g < island_root_.size(); ++g) island_root_[g] = static_cast<int>(g);
  stepping_ = true;
  // Articulated characters first, in order, pushing the projectiles they touch (which the
  // substeps then move; those are skipped when nothing else moves: every body articulated, or
  // asleep) and the articulated characters after them that they touch.
  kinematic_.clear();
  reach_.clear();
  // The static planes and the ground, their frictions combined with a bone's, for every
  // articulated character's contacts this step (static_contacts).
  all_planes_.assign(planes_.begin(), planes_.end());
  if (settings_.ground) {
    all_planes_.push_back({Vec3(0, 1, 0), settings_.ground_height, settings_.ground_friction});
  }
  for (PlaneShape& p : all_planes_) p.friction = std::sqrt(p.friction * settings_.ground_friction);
  const double reach_margin = ArticulationSettings{}.contact_margin;
  for (int c = 0; c < character_count(); ++c) {
    Character& C = chars_[c];
    if (C.mode == Mode::kinematic) kinematic_.push_back(c);
    C.stepped = false;
    C.box = -1;
    if (!C.art || C.mode != Mode::physics) continue;
    // Its bones' box, and as far again as their speeds (twice over) and gravity take them.
    Vec3 lo(1e300), hi(-1e300);
    const double g = glm::length(settings_.gravity);
    for (int bone = 0; bone < C.art->bone_count(); ++bone) {
      const int i = C.first + bone;
      const double fast = fastest_point_speed(i);
      const Vec3 ext = glm::abs(bone_axis_world(i)) * b_.half_length[i] +
                       Vec3(b_.radius[i] + reach_margin + 2.0 * dt * (fast + dt * g));
      lo = glm::min(lo, b_.x[i] - ext);
      hi = glm::max(hi, b_.x[i] + ext);
    }
    C.box = static_cast<int>(reach_.size());
    reach_.push_back({lo, hi, c});
  }
  for (int c = 0; c < character_count(); ++c) {
    Character& C = chars_[c];
    if (!C.art || C.mode != Mode::physics) continue;
    // A sleeping one wakes when an awake projectile (a sphere about its centre) or a kinematic
    // character's bone (its capsule) comes within reach this step: the substeps do not see it.
    const double margin = ArticulationSettings{}.contact_margin;
    for (int bone = 0; bone < C.art->bone_count() && C.asleep; ++bone) {
      const Vec3 e0 = C.art->start(bone), e1 = C.art->end(bone);
      const double rad = C.art->radius(bone);
      for (std::size_t p = 0; p < proj_.size() && C.asleep; ++p) {
        const int j = proj_[p];
        if (proj_asleep_[p]) continue;
        const double size = b_.shape[j] == kBox ? glm::length(b_.half[j]) : b_.radius[j];
        const Vec3 on = e0 + segment_param(e0, e1, b_.x[j]) * (e1 - e0);
        if (glm::length(on - b_.x[j]) < size + rad + margin + dt * glm::length(b_.v[j])) wake_island(C.first);
      }
      for (const int o : kinematic_) {
        const Character& K = chars_[o];
        for (int kb = 0; kb < K.driver->rig().bone_count() && C.asleep; ++kb) {
          const int j = K.first + kb;
          const Vec3 axis = bone_axis_world(j) * b_.half_length[j];
          Vec3 c1, c2;
          segments_closest(e0, e1, b_.x[j] - axis, b_.x[j] + axis, c1, c2);
          const double moves = glm::length(b_.target_x[j] - b_.x[j]) +
                               glm::length(rotation_vector(b_.target_q[j] * glm::conjugate(b_.q[j]))) *
                                   b_.half_length[j];
          if (glm::length(c1 - c2) < b_.radius[j] + rad + margin + moves) wake_island(C.first);
        }
      }
    }
    // (An undone step leaves its pairs to the other's step.)
    if (!C.asleep) C.stepped = articulation_step(c, dt);
  }
  bool substeps = false;
  for (std::size_t i = 0; i < b_.x.size(); ++i) {
    substeps = substeps || (!b_.articulated[i] && !sleeping(static_cast<int>(i)) &&
                            (b_.inv_mass[i] > 0.0 || owner_[i] >= 0));
  }
  const int n = settings_.substeps;
  const double h = dt / n;
  for (int k = 1; k <= n && substeps; ++k) substep(h, static_cast<double>(k) / n);
  stepping_ = false;
  ++steps_;
  for (int c = 0; c < character_count(); ++c) {
    Character& C = chars_[c];
    if (C.mode == Mode::physics && !C.asleep) {
      bool still = true;
      for (int bone = 0; bone < C.driver->rig().bone_count() && still; ++bone) still = slow(C.first + bone);
      C.still_for = still ? C.still_for + dt : 0.0;
    }
  }
  for (std::size_t p = 0; p < proj_.size(); ++p) {
    const int i = proj_[p];
    if (proj_asleep_[p]) continue;
    proj_still_[p] = slow(i) ? proj_still_[p] + dt : 0.0;
  }
  fall_asleep();
  for (int c = 0; c < character_count(); ++c) write_outputs(c);
  if (runaway_body_ >= 0) {
    const int i = runaway_body_;
    std::string what = owner_[i] >= 0 ? "bone '" + chars_[owner_[i]].driver->rig().bone_id[bone_[i]] +
                                            "' of character " + std::to_string(owner_[i])
                                      : "projectile " + std::to_string(bone_[i]);
    return Diagnostic{"", {}, what + " ran away at t = " + format_number(time()) +
                                  " s (a non-finite or faster than " +
                                  format_number(settings_.max_speed) +
                                  " m/s velocity); it was stopped or slowed. Use smaller "
                                  "velocities or impulses, or more substeps"};
  }
  return {};
}

void World::write_outputs(int c) {
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  const State& d = C.driver->state();
  State& s = C.state;
  s.command = d.command;
  s.activation = d.activation;
  s.target = d.target;
  for (int bone = 0; bone < r.bone_count(); ++bone) {
    const int i = C.first + bone;
    const Vec3 a = bone_axis_world(i) * b_.half_length[i];
    C.segments[bone] = {b_.x[i] - a, b_.x[i] + a};
    s.start[bone] = C.segments[bone].start / C.scale;
    s.end[bone] = C.segments[bone].end / C.scale;
    s.rotation[bone] = glm::normalize(b_.q[i] * glm::conjugate(r.bone_rest_frame[bone]));
  }
  const bool articulated = C.art && b_.articulated[C.first];
  for (int t = 0; t < r.tendon_count(); ++t) {
    s.flexion[t] = articulated ? about_mid(C.art->flexion(t), C.mid[t]) : flexion(c, t);
  }
}

void World::to_articulation(int c) {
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
    rates[t] = glm::dot(b_.w[e] - b_.w[p], b_.q[p] * C.axis_start[t]);
  }
  C.art->set_pose(b_.x[i], b_.q[i], flex);
  C.art->set_velocity(b_.v[i], b_.w[i], rates);
  // The bodies' velocities as the articulation holds them (the joints' share of the motion);
  // their poses stay, equal to its own to rounding, so that a switch does not move a bone.
  for (int bone = 0; bone < C.art->bone_count(); ++bone) {
    b_.v[C.first + bone] = C.art->velocity(bone);
    b_.w[C.first + bone] = C.art->spin(bone);
  }
}

void World::from_articulation(int c) {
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

double World::fastest_point_speed(int i) const {
  return glm::length(b_.v[i]) + glm::length(b_.w[i]) * (b_.half_length[i] + b_.radius[i]);
}

std::uint64_t World::static_keys(int bones) const {
  return (2 * all_planes_.size() + 3 * boxes_.size() + spheres_.size()) * static_cast<std::size_t>(bones);
}

void World::static_contacts(int c, double h, std::vector<ArticulationContact>& out) {
  const Character& C = chars_[c];
  const Articulation& a = *C.art;
  const int n = a.bone_count();
  const double margin = ArticulationSettings{}.contact_margin;
  const double gravity = glm::length(settings_.gravity);
  const double mu_self = settings_.ground_friction;
  // Candidates: gaps that the bodies' speeds might close this step (twice over, for safety); for
  // the planes, the fastest bone's.
  std::vector<double>& slack = slack_;
  slack.resize(n);
  double widest = 0.0;
  for (int bone = 0; bone < n; ++bone) {
    const int i = C.first + bone;
    const double fast = fastest_point_speed(i);
    slack[bone] = margin + 2.0 * h * (fast + h * gravity);
    widest = std::max(widest, slack[bone]);
  }
  plane_contacts(a, all_planes_, out, widest);
  const std::uint64_t planes = 2 * all_planes_.size() * static_cast<std::size_t>(n);
  const std::uint64_t spheres = planes + 3 * boxes_.size() * static_cast<std::size_t>(n);
  for (int bone = 0; bone < n && (!boxes_.empty() || !spheres_.empty()); ++bone) {
    const double rad = a.radius(bone);
    const Vec3 e0 = a.start(bone), e1 = a.end(bone);
    auto add = [&](const Vec3& on_bone, const Vec3& normal, double gap, double friction,
                   const Vec3& other_point, std::uint64_t key) {
      add_contact(out, bone, rad, on_bone, normal, gap, friction, other_point, key);
    };
    for (std::size_t x = 0; x < boxes_.size(); ++x) {
      const BoxShape& X = boxes_[x];
      const Vec3 probes[3] = {e0, e1, segment_near_box(e0, e1, X.center, X.rotation, X.half)};
      for (int k = 0; k < 3; ++k) {
        const BoxHit bh = box_point(X.center, X.rotation, X.half, probes[k]);
        if (bh.distance - rad > slack[bone]) continue;
        add(probes[k], bh.normal, bh.distance - rad, std::sqrt(X.friction * mu_self), bh.surface,
            planes + 3 * (x * n + bone) + k);
      }
    }
    for (std::size_t k = 0; k < spheres_.size(); ++k) {
      const SphereShape& S = spheres_[k];
      const Vec3 on = e0 + segment_param(e0, e1, S.center) * (e1 - e0);
      const Vec3 d = on - S.center;
      const double len = glm::length(d);
      if (!(len > kTiny) || len - rad - S.radius > slack[bone]) continue;
      add(on, d / len, len - rad - S.radius, std::sqrt(S.friction * mu_self),
          S.center + d / len * S.radius, spheres + k * n + bone);
    }
  }
}

void World::articulation_contacts(int c, double h) {
  Character& C = chars_[c];
  const Articulation& a = *C.art;
  const int n = a.bone_count();
  C.contacts.clear();
  C.free.clear();
  C.free_of.clear();
  C.free_predicted.clear();
  const double margin = ArticulationSettings{}.contact_margin;
  const double gravity = glm::length(settings_.gravity);
  const double mu_self = settings_.ground_friction;
  others_.assign(kinematic_.begin(), kinematic_.end());
  const CharacterBox& mine = reach_[C.box];
  for (const CharacterBox& box : reach_) {
    const int o = box.character;
    if (o == c || glm::any(glm::lessThan(mine.hi, box.lo)) || glm::any(glm::lessThan(box.hi, mine.lo))) continue;
    if (!chars_[o].stepped) others_.push_back(o);
  }
  // Candidates: gaps that the bodies' speeds might close this step (twice over, for safety).
  static_contacts(c, h, C.contacts);
  // Keys, each kind in its own range (a body's index never changes, so that a key names its
  // contact from step to step): the static world's below static_keys(n), and these.
  constexpr std::uint64_t kProjectileKeys = 1ull << 56, kBoneKeys = 2ull << 56,
                          kSelfKeys = 3ull << 56, kSupportKeys = 4ull << 56;
  for (int bone = 0; bone < n; ++bone) {
    const int i = C.first + bone;
    const double rad = a.radius(bone);
    const Vec3 e0 = a.start(bone), e1 = a.end(bone);
    const double slack = slack_[bone];  // (static_contacts' own, of this same state)
    auto add = [&](const Vec3& on_bone, const Vec3& normal, double gap, double friction,
                   const Vec3& other_point, std::uint64_t key) {
      return &add_contact(C.contacts, bone, rad, on_bone, normal, gap, friction, other_point, key);
    };
    for (std::size_t p = 0; p < proj_.size(); ++p) {
      const int j = proj_[p];
      const double reach_j = b_.shape[j] == kBox ? glm::length(b_.half[j]) : b_.radius[j];
      const double slack_j = slack + 2.0 * h * (fastest_point_speed(j) + h * gravity);
      // Broad phase: the projectile's bounding sphere against the bone's.
      if (glm::length(b_.x[j] - a.center(bone)) > reach_j + rad + b_.half_length[i] + slack_j) continue;
      Vec3 on, normal, surface;
      double gap;
      if (b_.shape[j] == kBox) {
        on = segment_near_box(e0, e1, b_.x[j], b_.q[j], b_.half[j]);
        const BoxHit bh = box_point(b_.x[j], b_.q[j], b_.half[j], on);
        normal = bh.normal, surface = bh.surface, gap = bh.distance - rad;
      } else {
        on = e0 + segment_param(e0, e1, b_.x[j]) * (e1 - e0);
        const Vec3 d = on - b_.x[j];
        const double len = glm::length(d);
        if (!(len > kTiny)) continue;
        normal = d / len, surface = b_.x[j] + normal * b_.radius[j], gap = len - rad - b_.radius[j];
      }
      if (gap > slack_j) continue;
      // A touch wakes a sleeping projectile before it is solved, and joins the two's islands.
      if (gap <= margin) {
        if (sleeping(j)) wake_island(j);
        island_unite(group_of_[C.first], group_of_[j]);
      }
      const int f = free_body(c, j, h);
      ArticulationContact* k = add(on, normal, gap, std::sqrt(b_.friction[j] * mu_self), surface,
                                   kProjectileKeys + p * n + bone);
      k->body = f;
      // Restitution, as between bodies (bounce()): the projectile's, of a fast enough approach.
      const Vec3 rel = a.velocity(bone) + glm::cross(a.spin(bone), k->point - a.center(bone)) -
                       (C.free[f].velocity + glm::cross(b_.w[j], surface - b_.x[j]));
      const double approach = glm::dot(rel, normal);
      if (b_.restitution[j] > 0.0 && approach < -settings_.bounce_speed) {
        k->bounce = -b_.restitution[j] * approach;
      }
    }
    // Other characters' bones: a kinematic one's are moving obstacles, never pushed (they follow
    // their clips); an articulated one's are its articulation's free bodies (the pair's contacts
    // are solved in the step of whichever of the two steps first).
    for (const int o : others_) {
      const Character& K = chars_[o];
      for (int kb = 0; kb < K.driver->rig().bone_count(); ++kb) {
        const int j = K.first + kb;
        const double slack_j = slack + 2.0 * h * fastest_point_speed(j);
        const double reach = b_.half_length[j] + b_.radius[j] + b_.half_length[i] + rad + slack_j;
        if (glm::length(b_.x[j] - a.center(bone)) > reach) continue;
        const Vec3 axis = bone_axis_world(j) * b_.half_length[j];
        Vec3 c1, c2;
        segments_closest(e0, e1, b_.x[j] - axis, b_.x[j] + axis, c1, c2);
        const Vec3 d = c1 - c2;
        const double len = glm::length(d), gap = len - rad - b_.radius[j];
        if (!(len > kTiny) || gap > slack_j) continue;
        // Touching, a sleeping character wakes before the touch is solved, and the two's islands
        // join (a kinematic one's never sleeps, as with xpbd).
        if (gap <= margin) {
          if (sleeping(j)) wake_island(j);
          island_unite(group_of_[C.first], group_of_[j]);
        }
        const int f = free_body(c, j, h);
        ArticulationContact* k = add(c1, d / len, gap, mu_self, c2 + d / len * b_.radius[j],
                                     kBoneKeys + static_cast<std::size_t>(j) * n + bone);
        k->body = f;
      }
    }
    if (!settings_.self_collision) continue;
    for (int other = bone + 1; other < n; ++other) {
      if (C.no_collide[static_cast<std::size_t>(bone) * n + other]) continue;
      Vec3 c1, c2;
      segments_closest(e0, e1, a.start(other), a.end(other), c1, c2);
      const Vec3 d = c1 - c2;
      const double len = glm::length(d);
      const double gap = len - rad - a.radius(other);
      if (!(len > kTiny) || gap > slack + 2.0 * h * fastest_point_speed(C.first + other)) continue;
      ArticulationContact* k = add(c1, d / len, gap, mu_self, c2 + d / len * a.radius(other),
                                   kSelfKeys + static_cast<std::size_t>(bone) * n + other);
      k->other_bone = other;
    }
  }
  // Another articulated character touched: its own contacts with the static world, under the
  // bones touched and their neighbours, join this step's solve (bone -1 rows), so that what holds
  // it up holds it here too (what lies on it is held up as the ground holds it, and the ground's
  // friction holds it as it is rubbed).
  const std::uint64_t stride = static_keys(1);
  for (const int o : others_) {
    const Character& K = chars_[o];
    if (!K.art || K.mode != Mode::physics) continue;  // (a kinematic one needs no support)
    // The touched bones and their neighbours' supports (those that carry most of the push).
    const Rig& r = K.driver->rig();
    near_.assign(r.bone_count(), 0);
    bool touched = false;
    for (const int j : C.free_of) {
      if (owner_[j] != o) continue;
      touched = true;
      const int b = bone_[j];
      near_[b] = 1;
      if (r.bone_parent[b] >= 0) near_[r.bone_parent[b]] = 1;
    }
    if (!touched) continue;
    for (int b = 0; b < r.bone_count(); ++b) {
      if (r.bone_parent[b] >= 0 && near_[r.bone_parent[b]] == 1 && !near_[b]) near_[b] = 2;  // children
    }
    support_.clear();
    static_contacts(o, h, support_);
    for (ArticulationContact k : support_) {
      if (!near_[k.bone]) continue;
      const int j = K.first + k.bone;
      k.key = kSupportKeys + static_cast<std::uint64_t>(K.first) * stride + k.key;
      k.body = free_body(c, j, h);
      k.bone = -1;
      k.normal = -k.normal;
      std::swap(k.point, k.other_point);  // (other_point: on the body's capsule)
      C.contacts.push_back(k);
    }
  }
  // Another articulated character's bones fall as they will this step if it is to step after
  // this one (awake, with a free root, later in the order; woken by now, or not).
  for (std::size_t f = 0; f < C.free.size(); ++f) {
    const int o = owner_[C.free_of[f]];
    if (o < 0 || !C.free[f].tree) continue;
    if (o > c && !chars_[o].asleep && chars_[o].weight[0] != 0.0) C.free[f].velocity += h * settings_.gravity;
  }
  // A projectile registered asleep and woken by a later touch (its own or an island-mate's)
  // moves this step: its free body again, as it is now.
  for (std::size_t f = 0; f < C.free.size(); ++f) {
    const int j = C.free_of[f];
    if (owner_[j] >= 0 || C.free[f].inv_mass == b_.inv_mass[j]) continue;
    C.free[f] = free_body_now(j, h);
    C.free_predicted[f] = C.free[f].velocity;
  }
}

int World::free_body(int c, int j, double h) {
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

FreeBody World::free_body_now(int j, double h) const {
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

void World::prescribe_animated(int c) {
  // Chains of weight 0 follow the clip exactly: their joints' angles, and the root's pose.
  Character& C = chars_[c];
  const Rig& r = C.driver->rig();
  for (int t = 0; t < r.tendon_count(); ++t) {
    C.art->prescribe(t, C.weight[r.tendon_end[t]] == 0.0, C.driver->state().flexion[t]);
  }
  C.art->prescribe_root(C.weight[0] == 0.0, b_.target_x[C.first], b_.target_q[C.first]);
}

bool World::articulation_step(int c, double h) {
  Character& C = chars_[c];
  Articulation& a = *C.art;
  const Rig& r = C.driver->rig();
  const State& s = C.driver->state();
  // The muscles: a spring toward the driver's angle, as strong as they are each way, damped by
  // the joint's friction and, short of their full strength, the muscles' own damping (a
  // twentieth of a second at their stiffness, as the xpbd solver's). A partly animated chain
  // (weight below 1) is pulled toward its clip as well, with the xpbd solver's stiffness,
  // (1 - weight) / weight x 1e4 N m/rad, however strong its muscles.
  for (int t = 0; t < r.tendon_count(); ++t) {
    JointDrive& d = C.drives[t];
    const double k = std::max(C.drive_flex[t], C.drive_ext[t]) / settings_.drive_angle;
    d.target = s.flexion[t];
    d.stiffness = k;
    d.flex_max = C.drive_flex[t];
    d.ext_max = C.drive_ext[t];
    d.damping = settings_.joint_damping;
    d.spring_damping = 0.05 * k;
    const double w = C.weight[r.tendon_end[t]];
    if (w > 0.0 && w < 1.0) {
      const double animated = (1.0 - w) / std::max(w, 1e-3) * 1e4;
      d.stiffness += animated;
      d.spring_damping += 0.05 * animated;
      d.flex_max = d.ext_max = std::numeric_limits<double>::infinity();
    }
  }
  // The root: balance (the xpbd solver's "hand of god", a torque of at most tone x
  // balance_torque toward the animated root's rotation, given up once fallen), or a
  // partly animated root's pull toward its clip.
  Articulation::RootDrive root;
  const int i0 = C.first;
  root.center = b_.target_x[i0];
  root.rotation = b_.target_q[i0];
  const double w0 = C.weight[0];
  const double tau = C.tone * settings_.balance_torque;
  if (w0 > 0.0 && w0 < 1.0) {
    const double animated = (1.0 - w0) / std::max(w0, 1e-3) * 1e4 * r.bone_count();
    root.stiffness = root.angular_stiffness = animated;
    root.damping = root.angular_damping = 0.05 * animated;
  } else if (tau > 0.0 && !fallen(i0)) {
    root.angular_stiffness = tau / settings_.drive_angle;
    root.angular_damping = 0.05 * root.angular_stiffness;
    root.max_torque = tau;
  }
  a.set_root_drive(root);
  prescribe_animated(c);
  articulation_contacts(c, h);
  ArticulationSettings set;
  set.gravity = settings_.gravity;
  // The state before, for a step that runs away.
  const Vec3 x0 = b_.x[i0];
  const Quat q0 = b_.q[i0];
  std::vector<double>& before = C.flexion_before;
  before.resize(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) before[t] = a.flexion(t);
  a.step(h, set, C.drives, C.contacts, C.free);
  // Runaways: a non-finite step is undone and stopped; a simulated bone faster than max_speed
  // (or spinning faster than 1000 rad/s) slows the body's simulated motion by the same factor.
  // An animated bone may jump (a chain weight of 0 snaps it to the clip), as with xpbd.
  bool ok = true;
  double factor = 1.0;
  int worst = 0;  // the bone to name
  const double max_speed2 = settings_.max_speed * settings_.max_speed;
  constexpr double max_spin = 1000.0;  // rad/s
  for (int bone = 0; bone < a.bone_count(); ++bone) {
    const Vec3 v = a.velocity(bone), w = a.spin(bone), x = a.center(bone);
    if (!finite(v) || !finite(w) || !finite(x)) {
      if (ok) worst = bone;
      ok = false;
    }
    if (C.weight[bone] == 0.0) continue;
    // (Well inside both bounds, as nearly every bone is, it cannot slow the body: no roots.)
    if (glm::dot(v, v) < 0.98 * max_speed2 && glm::dot(w, w) < 0.98 * max_spin * max_spin) continue;
    const double speed = glm::length(v), spin = glm::length(w);
    const double slower = std::min(settings_.max_speed / speed, max_spin / spin);
    if (slower < factor) factor = slower, worst = ok ? bone : worst;
  }
  std::vector<double>& rates = C.rates;
  rates.resize(r.tendon_count());
  if (!ok) {
    std::fill(rates.begin(), rates.end(), 0.0);
    a.set_pose(x0, q0, before);
    a.set_velocity(Vec3(0.0), Vec3(0.0), rates);
  } else if (factor < 1.0) {
    const std::span<const double> u = a.velocities();
    for (int t = 0; t < r.tendon_count(); ++t) {
      rates[t] = u[6 + t] * (C.weight[r.tendon_end[t]] == 0.0 ? 1.0 : factor);
    }
    const double f0 = C.weight[0] == 0.0 ? 1.0 : factor;
    a.set_velocity(f0 * Vec3(u[0], u[1], u[2]), f0 * Vec3(u[3], u[4], u[5]), rates);
  }
  if ((!ok || factor < 1.0) && runaway_body_ < 0) runaway_body_ = C.first + worst;
  from_articulation(c);
  for (std::size_t f = 0; f < C.free.size() && ok; ++f) {  // (an undone step pushed nothing)
    const int j = C.free_of[f];
    if (owner_[j] >= 0 || b_.inv_mass[j] == 0.0) continue;  // a bone, or asleep
    b_.v[j] += C.free[f].velocity - C.free_predicted[f];
    b_.w[j] = C.free[f].spin;
  }
  // Other articulated characters take the impulses this step gave their bones, each at once
  // (equal and opposite to this one's: momentum is kept). A push wakes a sleeper.
  for (std::size_t f = 0; f < C.free.size() && ok; ++f) {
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
  return ok;
}

const State& World::character_state(int c) const { return chars_.at(c).state; }
BodyTransform World::character_body(int c) const {
  BodyTransform b;
  b.scale = chars_.at(c).scale;
  return b;
}
std::span<const BoneSegment> World::bones(int c) const { return chars_.at(c).segments; }
double World::bone_radius(int c, int bone) const { return b_.radius[chars_.at(c).first + bone]; }
double World::bone_mass(int c, int bone) const { return b_.mass[chars_.at(c).first + bone]; }
Vec3 World::bone_velocity(int c, int bone) const { return b_.v[chars_.at(c).first + bone]; }
Vec3 World::bone_angular_velocity(int c, int bone) const { return b_.w[chars_.at(c).first + bone]; }
Vec3 World::bone_center(int c, int bone) const { return b_.x[chars_.at(c).first + bone]; }
Quat World::bone_rotation(int c, int bone) const {
  return chars_.at(c).state.rotation.at(bone);
}

World::ProjectileView World::projectile(int index) const {
  const int i = proj_.at(index);
  return {b_.shape[i] == kSphere ? BodyDef::Kind::sphere : BodyDef::Kind::box,
          b_.radius[i], b_.half[i], b_.mass[i], b_.x[i], b_.v[i], b_.w[i], b_.q[i],
          proj_asleep_[index] != 0, b_.restitution[i]};
}

Vec3 World::momentum() const {
  Vec3 p(0.0);
  for (std::size_t i = 0; i < b_.x.size(); ++i) {
    if (b_.inv_mass[i] > 0.0) p += b_.mass[i] * b_.v[i];
  }
  return p;
}

double World::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < b_.x.size(); ++i) {
    if (b_.inv_mass[i] == 0.0) continue;
    const Vec3 wl = glm::conjugate(b_.q[i]) * b_.w[i];
    e += 0.5 * b_.mass[i] * glm::dot(b_.v[i], b_.v[i]) +
         0.5 * glm::dot(wl, wl / b_.inv_inertia[i]);
  }
  return e;
}

std::uint64_t World::state_hash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto bytes = [&h](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ c[k]) * 1099511628211ull;
  };
  auto number = [&bytes](double x) { bytes(&x, sizeof x); };
  auto vec = [&number](const Vec3& v) { number(v.x), number(v.y), number(v.z); };
  bytes(&steps_, sizeof steps_);
  for (std::size_t i = 0; i < b_.x.size(); ++i) {
    vec(b_.x[i]);
    number(b_.q[i].w), number(b_.q[i].x), number(b_.q[i].y), number(b_.q[i].z);
    vec(b_.v[i]);
    vec(b_.w[i]);
  }
  for (const Character& C : chars_) number(C.tone);
  for (std::size_t g = 0; g < group_first_.size(); ++g) {
    const int first = group_first_[g];
    const bool asleep = sleeping(first);
    const unsigned char flag = asleep ? 1 : 0;
    bytes(&flag, 1);
    number(owner_[first] >= 0 ? chars_[owner_[first]].still_for : proj_still_[bone_[first]]);
    const std::int32_t island = sleep_island_[g];
    bytes(&island, sizeof island);
  }
  return h;
}

}  // namespace sinew
