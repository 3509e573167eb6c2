// The broad phase: bounding boxes of xpbd's bodies and groups, refreshed each pass, and each
// articulated character's reach box for the step.
#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "world_impl.hpp"

namespace sinew {

double World::Impl::fastest_point_speed(int i) const {
  return glm::length(b_.v[i]) + glm::length(b_.w[i]) * (b_.half_length[i] + b_.radius[i]);
}

double World::Impl::swept(double fast, double h) const {
  return 2.0 * h * (fast + h * glm::length(settings_.gravity));
}

void World::Impl::refresh_boxes(int pass) {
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
}

void World::Impl::reach_boxes(double dt) {
  kinematic_.clear();
  reach_.clear();
  for (int c = 0; c < character_count(); ++c) {
    Character& C = chars_[c];
    if (C.mode == Mode::kinematic) kinematic_.push_back(c);
    C.stepped = false;
    C.box = -1;
    if (!C.art || C.mode != Mode::physics) continue;
    // Its bones' box, and as far again as their speeds (twice over) and gravity take them.
    Vec3 lo(1e300), hi(-1e300);
    for (int bone = 0; bone < C.art->bone_count(); ++bone) {
      const int i = C.first + bone;
      const Vec3 ext = glm::abs(bone_axis_world(i)) * b_.half_length[i] +
                       Vec3(b_.radius[i] + settings_.contact_margin + swept(fastest_point_speed(i), dt));
      lo = glm::min(lo, b_.x[i] - ext);
      hi = glm::max(hi, b_.x[i] + ext);
    }
    C.box = static_cast<int>(reach_.size());
    reach_.push_back({lo, hi, c});
  }
  // The pairs of those boxes that meet, by sweep and prune (n log n): each box's list of the
  // characters it meets, in character order (meet_others).
  pair_lo_.clear(), pair_hi_.clear(), swept_pairs_.clear();
  for (const CharacterBox& b : reach_) pair_lo_.push_back(b.lo), pair_hi_.push_back(b.hi);
  overlapping_pairs(pair_lo_, pair_hi_, sweep_order_, [&](int a, int b) {
    swept_pairs_.emplace_back(a, reach_[b].character);
    swept_pairs_.emplace_back(b, reach_[a].character);
  });
  reach_near_.build(static_cast<int>(reach_.size()), swept_pairs_);
}

}  // namespace sinew
