// Continuous collision for the xpbd solver's fast bodies (docs/physics.md, "Fast bodies"): each
// substep, a body that moved more than half its thickness is swept over the substep against the
// static shapes and the bodies near its path; each first touch is a contact with the touch's
// normal, solved in every pass (a plane through the touch that the body may not cross), so that
// a fast ball stops at a thin wall or a limb instead of passing it, and pushes what it hits with
// equal and opposite impulses.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "body_math.hpp"
#include "static_contacts.hpp"
#include "world_impl.hpp"

namespace sinew {

SweptShape World::Impl::swept_shape(int i) const {
  SweptShape s;
  s.kind = b_.shape[i] == kBox ? SweptShape::Kind::box
                               : (b_.shape[i] == kSphere ? SweptShape::Kind::sphere : SweptShape::Kind::capsule);
  s.radius = b_.radius[i];
  s.half_length = b_.half_length[i];
  s.half = b_.half[i];
  s.x0 = b_.x_prev[i], s.x1 = b_.x[i];
  s.q0 = b_.q_prev[i], s.q1 = b_.q[i];
  return s;
}

double World::Impl::moved(int i) const {
  const double reach = b_.shape[i] == kBox ? glm::length(b_.half[i]) : (b_.shape[i] == kCapsule ? b_.half_length[i] : 0.0);
  return glm::length(b_.x[i] - b_.x_prev[i]) + glm::length(rotvec(b_.q[i] * glm::conjugate(b_.q_prev[i]))) * reach;
}

void World::Impl::add_swept(int i, int other, int kind, std::size_t shape, const SweptHit& hit, double friction) {
  // The touch's core points in each body's frame at the touch, so that they move with it.
  auto local = [&](int b, const Vec3& p) {
    const double t = hit.t;
    const Vec3 x = glm::mix(b_.x_prev[b], b_.x[b], t);
    const Quat q = b_.q_prev[b] == b_.q[b] ? b_.q[b] : glm::normalize(glm::slerp(b_.q_prev[b], b_.q[b], t));
    return glm::conjugate(q) * (p - x);
  };
  swept_.push_back({i, other, kind, shape, hit.normal, local(i, hit.on_a), other >= 0 ? local(other, hit.on_b) : hit.on_b,
                    friction});
}

void World::Impl::find_swept() {
  swept_.clear();
  const int count = static_cast<int>(b_.x.size());
  fast_.assign(count, 0);
  bool any = false;
  for (int i = 0; i < count; ++i) {
    if (b_.articulated[i] || sleeping(i) || (b_.inv_mass[i] == 0.0 && owner_[i] < 0)) continue;
    const double thick = b_.shape[i] == kBox ? std::min({b_.half[i].x, b_.half[i].y, b_.half[i].z}) : b_.radius[i];
    fast_[i] = moved(i) > 0.5 * thick ? 1 : 0;
    any = any || fast_[i];
  }
  // Room for every body and static shape, and 8 touches a body, taken at the first substep
  // (and after bodies are added), so that a step with fast bodies need not allocate.
  const std::size_t entries = static_cast<std::size_t>(count) + boxes_.size() + spheres_.size();
  if (swept_lo_.capacity() < entries) {
    for (auto* v : {&swept_lo_, &swept_hi_, &pair_lo_, &pair_hi_}) v->reserve(entries);
    for (auto* v : {&swept_of_, &sweep_order_, &pair_of_}) v->reserve(entries);
    swept_.reserve(8 * entries);
    for (auto* v : {&swept_pairs_, &group_pairs_, &bodies_near_}) v->reserve(8 * entries);
  }
  if (!any) return;
  // Broad phase: each moving body's box over both poses (grown by its reach) and the static
  // boxes' and spheres', by sweep and prune (n log n); the planes, unbounded, for each fast body.
  std::vector<Vec3>& lo = swept_lo_;
  std::vector<Vec3>& hi = swept_hi_;
  std::vector<int>& of = swept_of_;  // entries: a body's index, or -1 - k for static shape k
  lo.clear(), hi.clear(), of.clear();
  for (int i = 0; i < count; ++i) {
    if (b_.articulated[i]) continue;
    const double r = b_.shape[i] == kBox ? glm::length(b_.half[i]) : b_.radius[i] + b_.half_length[i];
    lo.push_back(glm::min(b_.x_prev[i], b_.x[i]) - Vec3(r));
    hi.push_back(glm::max(b_.x_prev[i], b_.x[i]) + Vec3(r));
    of.push_back(i);
  }
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    const double r = glm::length(boxes_[k].half);
    lo.push_back(boxes_[k].center - Vec3(r)), hi.push_back(boxes_[k].center + Vec3(r));
    of.push_back(-1 - static_cast<int>(k));
  }
  for (std::size_t k = 0; k < spheres_.size(); ++k) {
    const double r = spheres_[k].radius;
    lo.push_back(spheres_[k].center - Vec3(r)), hi.push_back(spheres_[k].center + Vec3(r));
    of.push_back(-1 - static_cast<int>(boxes_.size() + k));
  }
  std::vector<std::pair<int, int>>& pairs = swept_pairs_;
  pairs.clear();
  overlapping_pairs(lo, hi, sweep_order_, [&](int a, int b) {
    const int i = of[a], j = of[b];
    if ((i >= 0 && fast_[i]) || (j >= 0 && fast_[j])) pairs.emplace_back(std::max(i, j), std::min(i, j));
  });
  for (int i = 0; i < count; ++i) {
    if (fast_[i]) pairs.emplace_back(i, -1 - static_cast<int>(boxes_.size() + spheres_.size()));  // planes
  }
  // In a fixed order (by the body, then its other: the planes, the spheres and boxes from the
  // last, then the bodies), whatever order the sweep and prune found them in.
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [i, j] : pairs) {
    if (j >= 0 && !fast_[i]) {
      sweep_pair(j, i);  // (the fast one's contact)
    } else {
      sweep_pair(i, j);
    }
  }
}

void World::Impl::sweep_pair(int i, int j) {
  // Body i, fast, against body j, or static shape -1 - j (boxes, then spheres, then every plane).
  const SweptShape a = swept_shape(i);
  const double mu_self = b_.friction[i];
  auto tol = [&](double other_thickness) {
    return std::min(0.25 * std::min(a.thickness(), other_thickness), settings_.contact_margin);
  };
  SweptHit hit;
  if (j < 0) {
    const std::size_t k = static_cast<std::size_t>(-1 - j);
    if (k < boxes_.size()) {
      SweptShape s;
      s.kind = SweptShape::Kind::box, s.half = boxes_[k].half;
      s.x0 = s.x1 = boxes_[k].center, s.q0 = s.q1 = boxes_[k].rotation;
      if (sweep(a, s, tol(s.thickness()), hit)) add_swept(i, -1, 1, k, hit, static_friction(boxes_[k].friction, mu_self));
    } else if (k < boxes_.size() + spheres_.size()) {
      const std::size_t m = k - boxes_.size();
      SweptShape s;
      s.kind = SweptShape::Kind::sphere, s.radius = spheres_[m].radius;
      s.x0 = s.x1 = spheres_[m].center;
      if (sweep(a, s, tol(s.radius), hit)) add_swept(i, -1, 2, m, hit, static_friction(spheres_[m].friction, mu_self));
    } else {
      for (std::size_t m = 0; m < all_planes_.size(); ++m) {
        SweptShape p;
        p.kind = SweptShape::Kind::plane, p.normal = all_planes_[m].normal, p.offset = all_planes_[m].offset;
        if (sweep(a, p, tol(1e300), hit)) add_swept(i, -1, 0, m, hit, static_friction(all_planes_[m].friction, mu_self));
      }
    }
    return;
  }
  // Neither moves: nothing to solve, unless one sleeps (its mass set aside), which a touch wakes.
  if (b_.inv_mass[i] == 0.0 && b_.inv_mass[j] == 0.0 && sleeping(i) == sleeping(j)) return;
  if (owner_[i] >= 0 && owner_[i] == owner_[j] &&
      (!settings_.self_collision || never_collide(chars_[owner_[i]], bone_[i], bone_[j]))) {
    return;
  }
  const SweptShape s = swept_shape(j);
  if (!sweep(a, s, tol(s.thickness()), hit)) return;
  if (sleeping(i) != sleeping(j)) wake_island(sleeping(i) ? i : j);
  const int g = group_of_[i], h = group_of_[j];
  if (g != h) {
    island_unite(g, h);
    group_passes_[g] = group_passes_[h] = std::max(group_passes_[g], group_passes_[h]);
  }
  add_swept(i, j, -1, 0, hit, combined_friction(b_.friction[i], b_.friction[j]));
}

void World::Impl::solve_swept(int pass) {
  for (const SweptContact& k : swept_) {
    const int i = k.body, o = k.other;
    if (pass >= std::max(group_passes_[group_of_[i]], o >= 0 ? group_passes_[group_of_[o]] : 0)) continue;
    const Vec3& n = k.normal;
    // Each side's point that the plane of the touch holds apart: a box's farthest toward the
    // other, a round shape's core point of the touch less its radius.
    const Vec3 on_i = b_.shape[i] == kBox ? box_support(b_.x[i], b_.q[i], b_.half[i], -n)
                                          : b_.x[i] + b_.q[i] * k.on_body - n * b_.radius[i];
    Vec3 on_o;
    if (o >= 0) {
      on_o = b_.shape[o] == kBox ? box_support(b_.x[o], b_.q[o], b_.half[o], n)
                                 : b_.x[o] + b_.q[o] * k.on_other + n * b_.radius[o];
    } else if (k.kind == 0) {
      on_o = on_i - n * (glm::dot(n, on_i) - all_planes_[k.shape].offset);
    } else {
      on_o = k.kind == 2 ? k.on_other + n * spheres_[k.shape].radius : k.on_other;  // (a box's surface point)
    }
    const double depth = glm::dot(on_o - on_i, n);
    if (depth > 0.0) contact(i, on_i, n, depth, k.friction, o, on_o);
  }
}

}  // namespace sinew
