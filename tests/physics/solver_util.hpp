// The character solver a physics test binary checks: xpbd, or articulated when built with
// SINEW_TEST_ARTICULATED. tests/CMakeLists.txt builds the world and scene tests once for each,
// so that both solvers meet the same physical checks. And the tests' view of a world's state.
#pragma once

#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sinew/physics/world.hpp"
#include "world_impl.hpp"

namespace sinew::test {

#ifdef SINEW_TEST_ARTICULATED
inline constexpr Solver kSolver = Solver::articulated;
#else
inline constexpr Solver kSolver = Solver::xpbd;
#endif

// The default settings, with the solver under test.
inline PhysicsSettings physics_settings() {
  PhysicsSettings s;
  s.solver = kSolver;
  return s;
}

// What the tests measure of a world beyond its API (World befriends it).
struct WorldAccess {
  // Linear momentum (kg m/s) of every dynamic body.
  static Vec3 momentum(const World& w) {
    const World::Impl& m = *w.impl_;
    Vec3 p(0.0);
    for (std::size_t i = 0; i < m.b_.x.size(); ++i) {
      if (m.b_.inv_mass[i] > 0.0) p += m.b_.mass[i] * m.b_.v[i];
    }
    return p;
  }
  // Sets projectile p's velocity, past any check (the runaway guard's tests).
  static void set_projectile_velocity(World& w, int p, const Vec3& v) { w.impl_->b_.v[w.impl_->proj_.at(p)] = v; }
  // Kinetic energy (J) of every dynamic body.
  static double kinetic_energy(const World& w) {
    const World::Impl& m = *w.impl_;
    double e = 0.0;
    for (std::size_t i = 0; i < m.b_.x.size(); ++i) {
      if (m.b_.inv_mass[i] == 0.0) continue;
      const Vec3 wl = glm::conjugate(m.b_.q[i]) * m.b_.w[i];
      e += 0.5 * m.b_.mass[i] * glm::dot(m.b_.v[i], m.b_.v[i]) +
           0.5 * glm::dot(wl, wl / m.b_.inv_inertia[i]);
    }
    return e;
  }
  // Passes a substep that the last substep of the last step took: settings().iterations, or
  // min_iterations (clamped) for a slow character. The first is the most of any body (0 before
  // any step, or with no bodies); the second a character's own (a touch or a wake raises it
  // mid-step; 0 before any step, and iterations for a character added since the last).
  static int last_passes(const World& w) { return w.impl_->passes_; }
  static int last_passes(const World& w, int c) {
    const World::Impl& m = *w.impl_;
    return m.steps_ > 0 ? m.group_passes_[m.group_of_[m.chars_.at(c).first]] : 0;
  }
};

// A sphere projectile of radius (m) and mass (kg) at a position, moving at a velocity.
inline BodyDef ball(double radius, double mass, const Vec3& position, const Vec3& velocity) {
  BodyDef d;
  d.radius = radius;
  d.mass = mass;
  d.position = position;
  d.velocity = velocity;
  return d;
}

// Every bone's ends and every projectile's position, velocity and spin are finite.
inline bool all_finite(const World& w) {
  const auto finite = [](const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  for (int c = 0; c < w.character_count(); ++c) {
    for (const BoneSegment& b : w.bones(c)) {
      if (!finite(b.start) || !finite(b.end)) return false;
    }
  }
  for (int p = 0; p < w.projectile_count(); ++p) {
    const World::ProjectileView v = w.projectile(p);
    if (!finite(v.position) || !finite(v.velocity) || !finite(v.angular_velocity)) return false;
  }
  return true;
}

inline Vec3 momentum(const World& w) { return WorldAccess::momentum(w); }
inline double kinetic_energy(const World& w) { return WorldAccess::kinetic_energy(w); }
inline int last_passes(const World& w) { return WorldAccess::last_passes(w); }
inline int last_passes(const World& w, int c) { return WorldAccess::last_passes(w, c); }

}  // namespace sinew::test
