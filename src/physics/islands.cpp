// Islands and sleep: groups (a character, a projectile) that touched in a step form an island,
// which sleeps once all of it has been still for sleep_time, and wakes whole.
#include <algorithm>

#include <glm/geometric.hpp>

#include "body_math.hpp"
#include "narrow_phase.hpp"
#include "world_impl.hpp"

namespace sinew {

bool World::Impl::slow(int i, double factor) const {
  const double limit = factor * settings_.sleep_speed;
  return glm::length(b_.v[i]) < limit && glm::length(b_.w[i]) * 0.1 < limit;
}

void World::Impl::set_group_asleep(int g, bool asleep) {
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

void World::Impl::wake_island(int body) {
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

int World::Impl::island_find(int g) {
  while (island_root_[g] != g) g = island_root_[g] = island_root_[island_root_[g]];
  return g;
}

void World::Impl::island_unite(int a, int b) {
  const int ra = island_find(a), rb = island_find(b);
  if (ra != rb) island_root_[std::max(ra, rb)] = std::min(ra, rb);
}

void World::Impl::fall_asleep() {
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

void World::Impl::begin_islands() {
  for (std::size_t g = 0; g < island_root_.size(); ++g) island_root_[g] = static_cast<int>(g);
}

void World::Impl::wake_approached(int c, double dt) {
  // An awake projectile by a sphere about its centre; a kinematic bone by its capsule, grown by
  // how far its clip moves it this step. Only what comes within its bones' box is tested bone
  // by bone (the bones times what is near, not times everything).
  Character& C = chars_[c];
  if (!C.asleep) return;  // only a sleeper is woken: an awake character costs nothing here
  const double margin = settings_.contact_margin;
  Vec3 lo(1e300), hi(-1e300);
  for (int bone = 0; bone < C.art->bone_count(); ++bone) {
    const Vec3 r(C.art->radius(bone) + margin);
    lo = glm::min(lo, glm::min(C.art->start(bone), C.art->end(bone)) - r);
    hi = glm::max(hi, glm::max(C.art->start(bone), C.art->end(bone)) + r);
  }
  auto near = [&](const Vec3& x, double reach) { return overlap(lo, hi, x - Vec3(reach), x + Vec3(reach)); };
  std::vector<int>& near_bodies = pair_of_;  // scratch: projectiles, then kinematic bones
  std::vector<double>& reach = wake_reach_;
  near_bodies.clear(), reach.clear();
  for (std::size_t p = 0; p < proj_.size(); ++p) {
    const int j = proj_[p];
    const double size = b_.shape[j] == kBox ? glm::length(b_.half[j]) : b_.radius[j];
    const double r = size + margin + dt * glm::length(b_.v[j]);
    if (!proj_asleep_[p] && near(b_.x[j], r)) near_bodies.push_back(j), reach.push_back(r);
  }
  for (const int o : kinematic_) {
    const Character& K = chars_[o];
    for (int kb = 0; kb < K.driver->rig().bone_count(); ++kb) {
      const int j = K.first + kb;
      const double moves = glm::length(b_.target_x[j] - b_.x[j]) +
                           glm::length(rotation_vector(b_.target_q[j] * glm::conjugate(b_.q[j]))) *
                               b_.half_length[j];
      const double r = b_.radius[j] + margin + moves;
      if (near(b_.x[j], b_.half_length[j] + r)) near_bodies.push_back(j), reach.push_back(r);
    }
  }
  for (int bone = 0; bone < C.art->bone_count() && C.asleep; ++bone) {
    const Vec3 e0 = C.art->start(bone), e1 = C.art->end(bone);
    const double rad = C.art->radius(bone);
    for (std::size_t k = 0; k < near_bodies.size() && C.asleep; ++k) {
      const int j = near_bodies[k];
      double distance;
      if (owner_[j] < 0) {
        distance = glm::length(segment_point(e0, e1, b_.x[j]) - b_.x[j]);
      } else {
        const Vec3 axis = half_axis(j);
        Vec3 c1, c2;
        segments_closest(e0, e1, b_.x[j] - axis, b_.x[j] + axis, c1, c2);
        distance = glm::length(c1 - c2);
      }
      if (distance < reach[k] + rad) wake_island(C.first);
    }
  }
}

void World::Impl::count_stillness(double dt) {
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
}

}  // namespace sinew
