// The xpbd solver's contacts: found and solved in each pass (the static world, then the dynamic
// pairs that the broad phase lets through), then their velocity pass (restitution, friction,
// rolling resistance).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "body_math.hpp"
#include "narrow_phase.hpp"
#include "static_contacts.hpp"
#include "world_impl.hpp"

namespace sinew {

void World::Impl::contact(int b, const Vec3& point, const Vec3& normal, double depth, double friction,
                    int other, const Vec3& other_point) {
  const Vec3 rb = point - b_.x[b];
  const Vec3 ro = other >= 0 ? other_point - b_.x[other] : Vec3(0.0);
  // The normal push only; friction acts on velocities (contact_velocities), since a positional
  // friction pass here, solved contact by contact, makes resting bodies creep.
  const double lambda = positional(other, ro, b, rb, normal * depth, 0.0);
  contacts_.push_back({b, other, rb, ro, normal, lambda, friction, bounce(b, rb, other, ro, normal), 1});
}

double World::Impl::bounce(int b, const Vec3& rb, int other, const Vec3& ro, const Vec3& n) const {
  // Müller et al. 2020, 3.6: the normal speed after the velocity pass is -e times the one
  // before the substep's solve (the velocities stay those of its start until it ends).
  const double e = std::max(b_.restitution[b], other >= 0 ? b_.restitution[other] : 0.0);
  if (e == 0.0) return 0.0;
  const double approach = glm::dot(point_velocity(b, rb) - (other >= 0 ? point_velocity(other, ro) : Vec3(0.0)), n);
  return approach < -settings_.bounce_speed ? -e * approach : 0.0;
}

void World::Impl::contact_patch(int b, int other, const Vec3& n, int count, const Vec3* on_b,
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

void World::Impl::solve_contacts(int pass) {
  // The fast bodies' swept contacts first, then the discrete ones of the others (a fast body's
  // contacts are all swept).
  solve_swept(pass);
  const int count = static_cast<int>(b_.x.size());
  for (int i = 0; i < count; ++i) {
    const bool moving = b_.inv_mass[i] > 0.0 && !b_.articulated[i] && !fast_[i];
    if (moving && pass < group_passes_[group_of_[i]]) solve_static_contacts(i);
  }
  // Dynamic pairs. Broad phase: bounding boxes of every body and of every group (a character's
  // bones, or one projectile); only overlapping groups are paired, body by body. Pairs run in a
  // fixed order (groups by index, bodies by index) for determinism. A group past its passes has
  // not moved since its last one, so its boxes stand.
  refresh_boxes(pass);
  solve_pairs(pass);
}

// Each contact is solved as it is found, so that a probe after it sees the body moved (the
// articulated solver instead gathers every candidate from one state: static_contacts()). A
// capsule's and a sphere's probes are both solvers' (static_contacts.hpp); a box's are patches.
void World::Impl::solve_static_contacts(int i) {
  if (b_.shape[i] == kBox) return solve_static_box(i);
  struct Body {  // as it is at each probe
    const Impl& w;
    int i;
    bool capsule() const { return w.b_.shape[i] == kCapsule; }
    Vec3 center() const { return w.b_.x[i]; }
    Vec3 half_axis() const { return w.half_axis(i); }
    bool start_covered() const { return false; }  // (each bone its own body: joints not exact)
    double friction(double surface) const { return static_friction(surface, w.b_.friction[i]); }
  };
  const double rad = b_.radius[i];
  for_static_candidates(Body{*this, i}, {all_planes_, boxes_, spheres_}, [&](const StaticProbe& p) {
    if (!(p.distance < rad + p.shape_radius)) return;
    contact(i, p.on_body - p.normal * rad, p.normal, rad + p.shape_radius - p.distance, p.friction,
            -1, p.surface);
  });
}

void World::Impl::solve_static_box(int i) {
  // The corners against a plane, the separating axes against a box, the nearest point to a
  // sphere's centre.
  const double mu_self = b_.friction[i];
  auto corners = [&](auto&& fn) {
    for (int k = 0; k < 8; ++k) {
      const Vec3 s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
      fn(b_.x[i] + b_.q[i] * (s * b_.half[i]));
    }
  };
  for (const PlaneShape& P : all_planes_) {  // the corners below the plane: one patch
    Vec3 on_box[8], on_plane[8];
    double depth[8];
    int below = 0;
    corners([&](const Vec3& c) {
      const double d = glm::dot(P.normal, c) - P.offset;
      if (d < 0.0) on_box[below] = c, on_plane[below] = c - P.normal * d, depth[below++] = -d;
    });
    if (below > 0) {
      contact_patch(i, -1, P.normal, below, on_box, on_plane, depth, static_friction(P.friction, mu_self));
    }
  }
  for (const BoxShape& X : boxes_) {
    BoxBoxHit bb;
    if (!box_box(X.center, X.rotation, X.half, b_.x[i], b_.q[i], b_.half[i], bb)) continue;
    contact_patch(i, -1, bb.normal, bb.count, bb.on_b, bb.on_a, bb.depth,
                  static_friction(X.friction, mu_self));
  }
  for (const SphereShape& S : spheres_) {
    const BoxHit bh = box_point(b_.x[i], b_.q[i], b_.half[i], S.center);
    if (bh.distance < S.radius) {
      const Vec3 n = -bh.normal;  // pushes the box away from the sphere
      contact(i, bh.surface, n, S.radius - bh.distance, static_friction(S.friction, mu_self), -1,
              S.center + n * S.radius);
    }
  }
}

void World::Impl::body_pairs(int g0, int g1, int h0, int h1, std::vector<std::pair<int, int>>& out) {
  // Bodies [g0, g1) against [h0, h1) (the same range: each pair once, i < j) whose boxes
  // overlap, sorted: a small product by its loops, a large one by sweep and prune (n log n).
  out.clear();
  const bool self = g0 == h0;
  const long long product = static_cast<long long>(g1 - g0) * (h1 - h0);
  if (product <= 1024) {
    for (int i = g0; i < g1; ++i) {
      for (int j = self ? i + 1 : h0; j < h1; ++j) {
        if (overlap(body_lo_[i], body_hi_[i], body_lo_[j], body_hi_[j])) out.emplace_back(i, j);
      }
    }
    return;
  }
  pair_lo_.clear(), pair_hi_.clear(), pair_of_.clear();
  auto take = [&](int a0, int a1) {
    for (int i = a0; i < a1; ++i) pair_lo_.push_back(body_lo_[i]), pair_hi_.push_back(body_hi_[i]), pair_of_.push_back(i);
  };
  take(g0, g1);
  if (!self) take(h0, h1);
  const int split = g1 - g0;  // entries from split on are h's
  overlapping_pairs(pair_lo_, pair_hi_, sweep_order_, [&](int a, int b) {
    if (!self && (a < split) == (b < split)) return;  // (both in one group)
    const int i = pair_of_[a], j = pair_of_[b];
    if (self) {
      out.emplace_back(std::min(i, j), std::max(i, j));
    } else {
      out.emplace_back(a < split ? i : j, a < split ? j : i);
    }
  });
  std::sort(out.begin(), out.end());
}

void World::Impl::solve_pairs(int pass) {
  // Broad phase: the groups whose boxes overlap, by sweep and prune, taken in the order of
  // (group, group) and, within a pair, (body, body), so that the result is that of every pair
  // in order.
  const int groups = static_cast<int>(group_first_.size());
  group_pairs_.clear();
  overlapping_pairs(group_lo_, group_hi_, sweep_order_, [&](int a, int b) {
    group_pairs_.emplace_back(std::min(a, b), std::max(a, b));
  });
  std::sort(group_pairs_.begin(), group_pairs_.end());
  std::size_t next = 0;
  for (int g = 0; g < groups; ++g) {
    const int g0 = group_first_[g], g1 = g0 + group_count_[g];
    const std::size_t first = next;
    while (next < group_pairs_.size() && group_pairs_[next].first == g) ++next;
    // An articulated character's contacts (with the static world, projectiles, animated and
    // other articulated characters, itself) are its articulation's rows (articulation_contacts).
    if (b_.articulated[g0]) continue;
    if (settings_.self_collision && owner_[g0] >= 0 && pass < group_passes_[g]) {
      const Character& C = chars_[owner_[g0]];
      body_pairs(g0, g1, g0, g1, bodies_near_);
      for (const auto& [i, j] : bodies_near_) {
        if (fast_[i] || fast_[j] || never_collide(C, bone_[i], bone_[j])) continue;
        pair_contact(i, j);
      }
    }
    for (std::size_t k = first; k < next; ++k) {
      const int h = group_pairs_[k].second;
      if (pass >= std::max(group_passes_[g], group_passes_[h]) || b_.articulated[group_first_[h]]) continue;
      const int h0 = group_first_[h], h1 = h0 + group_count_[h];
      body_pairs(g0, g1, h0, h1, bodies_near_);
      for (const auto& [i, j] : bodies_near_) {
        if (fast_[i] || fast_[j]) continue;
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

bool World::Impl::pair_contact(int i, int j, bool solve) {
  if (solve && b_.inv_mass[i] == 0.0 && b_.inv_mass[j] == 0.0) return false;  // neither moves
  const int ki = b_.shape[i], kj = b_.shape[j];
  const double mu = combined_friction(b_.friction[i], b_.friction[j]);
  if (ki != kBox && kj != kBox) {  // capsules and spheres: segments with radii
    const Vec3 ai = ki == kCapsule ? half_axis(i) : Vec3(0.0);
    const Vec3 aj = kj == kCapsule ? half_axis(j) : Vec3(0.0);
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
    const Vec3 a = half_axis(other);
    c = segment_near_box(b_.x[other] - a, b_.x[other] + a, b_.x[box], b_.q[box], b_.half[box]);
  }
  const BoxHit bh = box_point(b_.x[box], b_.q[box], b_.half[box], c);
  const double r = b_.radius[other];
  if (bh.distance >= r) return false;
  if (solve) contact(other, c - bh.normal * r, bh.normal, r - bh.distance, mu, box, bh.surface);
  return true;
}

void World::Impl::patch_velocities(const Contact* patch, int count, double h) {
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
void World::Impl::contact_velocities(double h) {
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

}  // namespace sinew
