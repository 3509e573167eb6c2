// Corners of box projectiles, for the physics tests.
#pragma once

#include <algorithm>

#include <glm/geometric.hpp>

#include "sinew/physics/world.hpp"

namespace sinew::test {

// Corner k (0-7: one bit per axis, set for +) of a box projectile, world space.
inline Vec3 box_corner(const World::ProjectileView& box, int k) {
  const Vec3 s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
  return box.position + box.rotation * (s * box.half);
}

// How deep the corners of box b reach into box a, m (0 when none is inside).
inline double corner_depth(const World::ProjectileView& a, const World::ProjectileView& b) {
  double worst = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 local = glm::conjugate(a.rotation) * (box_corner(b, k) - a.position);
    const Vec3 gap = a.half - glm::abs(local);
    worst = std::max(worst, std::min({gap.x, gap.y, gap.z}));
  }
  return worst;
}

}  // namespace sinew::test
