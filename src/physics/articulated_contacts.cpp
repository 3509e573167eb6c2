// An articulated character's contact candidates for its step (the narrow phase's solver-neutral
// list, ArticulationContact): the static world, projectiles, other characters' bones, itself,
// and the supports of the articulated characters it touches.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "body_math.hpp"
#include "narrow_phase.hpp"
#include "static_contacts.hpp"
#include "world_impl.hpp"

namespace sinew {
namespace {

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

// Keys, each kind in its own range (a body's index never changes, so that a key names its
// contact from step to step): the static world's below static_keys(bones), and these.
constexpr std::uint64_t kProjectileKeys = 1ull << 56, kBoneKeys = 2ull << 56,
                        kSelfKeys = 3ull << 56, kSupportKeys = 4ull << 56;

}  // namespace

std::uint64_t World::Impl::static_keys(int bones) const {
  return (2 * all_planes_.size() + 3 * boxes_.size() + spheres_.size()) * static_cast<std::size_t>(bones);
}

void World::Impl::static_contacts(int c, double h, std::vector<ArticulationContact>& out) {
  const Character& C = chars_[c];
  const Articulation& a = *C.art;
  const int n = a.bone_count();
  const std::span<const double> friction(b_.friction.data() + C.first, n);  // (bones) their own
  // Candidates: gaps that the bodies' speeds might close this step; for the planes, the fastest
  // bone's.
  std::vector<double>& slack = slack_;
  slack.resize(n);
  double widest = 0.0;
  for (int bone = 0; bone < n; ++bone) {
    const int i = C.first + bone;
    slack[bone] = settings_.contact_margin + swept(fastest_point_speed(i), h);
    widest = std::max(widest, slack[bone]);
  }
  // The planes plane by plane, then each bone's boxes and spheres (static_contacts.hpp's probes).
  plane_contacts(a, all_planes_, out, widest, friction);
  const std::uint64_t planes = 2 * all_planes_.size() * static_cast<std::size_t>(n);
  const std::uint64_t spheres = planes + 3 * boxes_.size() * static_cast<std::size_t>(n);
  const StaticWorld world{{}, boxes_, spheres_};
  for (int bone = 0; bone < n && (!boxes_.empty() || !spheres_.empty()); ++bone) {
    const double rad = a.radius(bone);
    for_static_candidates(ArticulationProbeBody{a, bone, friction}, world, [&](const StaticProbe& p) {
      const double gap = p.distance - rad - p.shape_radius;
      if (gap > slack[bone]) return;
      const std::uint64_t key = p.kind == StaticKind::box ? planes + 3 * (p.shape * n + bone) + p.probe
                                                          : spheres + p.shape * n + bone;
      add_contact(out, bone, rad, p.on_body, p.normal, gap, p.friction, p.surface, key);
    });
  }
}

void World::Impl::NearLists::build(int bones, std::vector<std::pair<int, int>>& pairs) {
  std::sort(pairs.begin(), pairs.end());
  start.assign(bones + 1, 0);
  items.clear();
  for (const auto& [bone, item] : pairs) ++start[bone + 1], items.push_back(item);
  for (int b = 0; b < bones; ++b) start[b + 1] += start[b];
  all = false;
}

void World::Impl::near_candidates(int c, double h) {
  // Broad phase for the bone-by-bone tests below, when they would be many (a large product of
  // bones and projectiles, other characters' bones, or its own bones): each of c's bones' box
  // (its capsule grown by its reach this step, slack_), the others' likewise, paired by sweep and
  // prune (n log n); each list is in the order the tests take their candidates, so that the
  // contacts are those of every candidate in order. Small products test every candidate.
  const Character& C = chars_[c];
  const Articulation& a = *C.art;
  const int n = a.bone_count();
  near_proj_.all = near_bones_.all = near_self_.all = true;
  std::size_t other_bones = 0;
  for (const int o : others_) other_bones += static_cast<std::size_t>(chars_[o].driver->rig().bone_count());
  const bool many_proj = static_cast<std::size_t>(n) * proj_.size() > 1024;
  const bool many_bones = static_cast<std::size_t>(n) * other_bones > 1024;
  const bool many_self = settings_.self_collision && static_cast<std::size_t>(n) * n > 2048;
  if (!many_proj && !many_bones && !many_self) return;
  auto bone_box = [&](int bone, double grow) {
    const int i = C.first + bone;
    const Vec3 ext = Vec3(b_.half_length[i] + a.radius(bone) + slack_[bone] + grow);
    pair_lo_.push_back(a.center(bone) - ext), pair_hi_.push_back(a.center(bone) + ext);
  };
  auto pairs_of = [&](int split, auto&& fn) {  // entries [0, split) are c's bones
    swept_pairs_.clear();
    overlapping_pairs(pair_lo_, pair_hi_, sweep_order_, [&](int x, int y) {
      if ((x < split) == (y < split)) return;
      fn(std::min(x, y), std::max(x, y) - split);
    });
  };
  if (many_proj) {
    pair_lo_.clear(), pair_hi_.clear();
    for (int bone = 0; bone < n; ++bone) bone_box(bone, 0.0);
    for (const int j : proj_) {
      const double reach = (b_.shape[j] == kBox ? glm::length(b_.half[j]) : b_.radius[j]) + swept(fastest_point_speed(j), h);
      pair_lo_.push_back(b_.x[j] - Vec3(reach)), pair_hi_.push_back(b_.x[j] + Vec3(reach));
    }
    pairs_of(n, [&](int bone, int p) { swept_pairs_.emplace_back(bone, p); });
    near_proj_.build(n, swept_pairs_);
  }
  if (many_bones) {
    pair_lo_.clear(), pair_hi_.clear(), near_body_.clear();
    for (int bone = 0; bone < n; ++bone) bone_box(bone, 0.0);
    for (const int o : others_) {  // (in the tests' order: others_, then bone by bone)
      const Character& K = chars_[o];
      for (int kb = 0; kb < K.driver->rig().bone_count(); ++kb) {
        const int j = K.first + kb;
        const Vec3 ext = Vec3(b_.half_length[j] + b_.radius[j] + 2.0 * h * fastest_point_speed(j));
        pair_lo_.push_back(b_.x[j] - ext), pair_hi_.push_back(b_.x[j] + ext);
        near_body_.push_back(j);
      }
    }
    pairs_of(n, [&](int bone, int k) { swept_pairs_.emplace_back(bone, k); });
    near_bones_.build(n, swept_pairs_);
  }
  if (many_self) {
    pair_lo_.clear(), pair_hi_.clear();
    for (int bone = 0; bone < n; ++bone) bone_box(bone, 2.0 * h * fastest_point_speed(C.first + bone));
    swept_pairs_.clear();
    overlapping_pairs(pair_lo_, pair_hi_, sweep_order_,
                      [&](int x, int y) { swept_pairs_.emplace_back(std::min(x, y), std::max(x, y)); });
    near_self_.build(n, swept_pairs_);
  }
}

void World::Impl::articulation_contacts(int c, double h) {
  Character& C = chars_[c];
  C.contacts.clear();
  C.free.clear();
  C.free_of.clear();
  C.free_predicted.clear();
  meet_others(c);
  static_contacts(c, h, C.contacts);
  near_candidates(c, h);
  for (int bone = 0; bone < C.art->bone_count(); ++bone) {
    projectile_contacts(c, bone, h);
    character_contacts(c, bone, h);
    if (settings_.self_collision) self_contacts(c, bone, h);
  }
  support_contacts(c, h);
  predict_free_bodies(c, h);
}

void World::Impl::meet_others(int c) {
  // The kinematic characters, and the articulated ones whose reach boxes meet c's that have not
  // stepped yet (a pair's contacts are solved in the step of whichever of the two steps first).
  others_.assign(kinematic_.begin(), kinematic_.end());
  const int mine = chars_[c].box;
  for (int k = 0; k < reach_near_.size(mine); ++k) {  // (the boxes that meet, reach_boxes)
    const int o = reach_near_.item(mine, k);
    if (!chars_[o].stepped) others_.push_back(o);
  }
}

void World::Impl::touch(int c, int j, double gap) {
  // Touching, a sleeper wakes before the touch is solved, and the two's islands join (a
  // kinematic character never sleeps, as with xpbd).
  if (!(gap <= settings_.contact_margin)) return;
  if (sleeping(j)) wake_island(j);
  island_unite(group_of_[chars_[c].first], group_of_[j]);
}

void World::Impl::projectile_contacts(int c, int bone, double h) {
  Character& C = chars_[c];
  const Articulation& a = *C.art;
  const int n = a.bone_count();
  const int i = C.first + bone;
  const double rad = a.radius(bone);
  const Vec3 e0 = a.start(bone), e1 = a.end(bone);
  const double slack = slack_[bone];  // (static_contacts' own, of this same state)
  const std::size_t count = near_proj_.all ? proj_.size() : static_cast<std::size_t>(near_proj_.size(bone));
  for (std::size_t m = 0; m < count; ++m) {
    const std::size_t p = near_proj_.all ? m : static_cast<std::size_t>(near_proj_.item(bone, static_cast<int>(m)));
    const int j = proj_[p];
    const double reach_j = b_.shape[j] == kBox ? glm::length(b_.half[j]) : b_.radius[j];
    const double slack_j = slack + swept(fastest_point_speed(j), h);
    // Broad phase: the projectile's bounding sphere against the bone's.
    if (glm::length(b_.x[j] - a.center(bone)) > reach_j + rad + b_.half_length[i] + slack_j) continue;
    Vec3 on, normal, surface;
    double gap;
    // A fast pair (its relative motion over the step more than half the thinner one's
    // thickness) is swept first, both moving at their present velocities: one that passes by
    // is no contact, however near its path; a ball that hits is held at the plane of its first
    // touch (docs/physics.md, "Fast bodies").
    const SweptShape bone_path = body_swept(i, a.velocity(bone), a.spin(bone), h);
    const Vec3 vj = b_.v[j] + (b_.inv_mass[j] > 0.0 ? h * settings_.gravity : Vec3(0.0));
    const SweptShape path_j = body_swept(j, vj, b_.w[j], h);
    bool swept_touch = false;
    if (fast_pair(bone_path, path_j)) {
      SweptHit hit;
      const double tol = std::min(0.25 * std::min(rad, path_j.thickness()), settings_.contact_margin);
      if (!sweep(bone_path, path_j, tol, hit)) continue;
      if (b_.shape[j] != kBox) {
        // The touch's point of the bone's axis, where it is now, and the ball's centre.
        const Quat qt = bone_path.rotation(hit.t);
        on = b_.x[i] + b_.q[i] * (glm::conjugate(qt) * (hit.on_a - bone_path.center(hit.t)));
        normal = hit.normal;
        surface = b_.x[j] + normal * b_.radius[j];
        gap = glm::dot(on - b_.x[j], normal) - rad - b_.radius[j];
        swept_touch = true;
      }
    }
    if (!swept_touch && b_.shape[j] == kBox) {
      on = segment_near_box(e0, e1, b_.x[j], b_.q[j], b_.half[j]);
      const BoxHit bh = box_point(b_.x[j], b_.q[j], b_.half[j], on);
      normal = bh.normal, surface = bh.surface, gap = bh.distance - rad;
    } else if (!swept_touch) {
      on = segment_point(e0, e1, b_.x[j]);
      const SphereHit sh = sphere_point(b_.x[j], b_.radius[j], on);
      if (!(sh.distance > kTiny)) continue;
      normal = sh.normal, surface = sh.surface, gap = sh.distance - rad - b_.radius[j];
    }
    if (!swept_touch && gap > slack_j) continue;
    touch(c, j, gap);
    const int f = free_body(c, j, h);
    ArticulationContact& k = add_contact(C.contacts, bone, rad, on, normal, gap,
                                         combined_friction(b_.friction[j], b_.friction[i]),
                                         surface, kProjectileKeys + p * n + bone);
    k.body = f;
    // Restitution, as between bodies (bounce()): the projectile's, of a fast enough approach.
    const Vec3 rel = a.velocity(bone) + glm::cross(a.spin(bone), k.point - a.center(bone)) -
                     (C.free[f].velocity + glm::cross(b_.w[j], surface - b_.x[j]));
    const double approach = glm::dot(rel, normal);
    if (b_.restitution[j] > 0.0 && approach < -settings_.bounce_speed) {
      k.bounce = -b_.restitution[j] * approach;
    }
  }
}

void World::Impl::character_contacts(int c, int bone, double h) {
  // A kinematic character's bones are moving obstacles, never pushed (they follow their clips);
  // an articulated one's are its articulation's free bodies.
  Character& C = chars_[c];
  const Articulation& a = *C.art;
  const int n = a.bone_count();
  const int i = C.first + bone;
  const double rad = a.radius(bone);
  const Vec3 e0 = a.start(bone), e1 = a.end(bone);
  const double slack = slack_[bone];
  const double mu = settings_.ground_friction;  // bone on bone
  auto test = [&](int j) {
    const double slack_j = slack + 2.0 * h * fastest_point_speed(j);
    const double reach = b_.half_length[j] + b_.radius[j] + b_.half_length[i] + rad + slack_j;
    if (glm::length(b_.x[j] - a.center(bone)) > reach) return;
    const Vec3 axis = half_axis(j);
    Vec3 c1, c2;
    segments_closest(e0, e1, b_.x[j] - axis, b_.x[j] + axis, c1, c2);
    const Vec3 d = c1 - c2;
    const double len = glm::length(d), gap = len - rad - b_.radius[j];
    if (!(len > kTiny) || gap > slack_j) return;
    touch(c, j, gap);
    const int f = free_body(c, j, h);
    add_contact(C.contacts, bone, rad, c1, d / len, gap, mu, c2 + d / len * b_.radius[j],
                kBoneKeys + static_cast<std::size_t>(j) * n + bone)
        .body = f;
  };
  if (!near_bones_.all) {
    for (int k = 0; k < near_bones_.size(bone); ++k) test(near_body_[near_bones_.item(bone, k)]);
    return;
  }
  for (const int o : others_) {
    const Character& K = chars_[o];
    for (int kb = 0; kb < K.driver->rig().bone_count(); ++kb) test(K.first + kb);
  }
}

void World::Impl::self_contacts(int c, int bone, double h) {
  Character& C = chars_[c];
  const Articulation& a = *C.art;
  const int n = a.bone_count();
  const double rad = a.radius(bone);
  const Vec3 e0 = a.start(bone), e1 = a.end(bone);
  const double slack = slack_[bone];
  const int count = near_self_.all ? n - bone - 1 : near_self_.size(bone);
  for (int k = 0; k < count; ++k) {
    const int other = near_self_.all ? bone + 1 + k : near_self_.item(bone, k);
    if (never_collide(C, bone, other)) continue;
    Vec3 c1, c2;
    segments_closest(e0, e1, a.start(other), a.end(other), c1, c2);
    const Vec3 d = c1 - c2;
    const double len = glm::length(d);
    const double gap = len - rad - a.radius(other);
    if (!(len > kTiny) || gap > slack + 2.0 * h * fastest_point_speed(C.first + other)) continue;
    add_contact(C.contacts, bone, rad, c1, d / len, gap, settings_.ground_friction,
                c2 + d / len * a.radius(other), kSelfKeys + static_cast<std::size_t>(bone) * n + other)
        .other_bone = other;
  }
}

void World::Impl::support_contacts(int c, double h) {
  // Another articulated character touched: its own contacts with the static world, under the
  // bones touched and their neighbours, join this step's solve (bone -1 rows), so that what holds
  // it up holds it here too (what lies on it is held up as the ground holds it, and the ground's
  // friction holds it as it is rubbed).
  Character& C = chars_[c];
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
}

void World::Impl::predict_free_bodies(int c, double h) {
  Character& C = chars_[c];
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

}  // namespace sinew
