// The range of every number sinew takes in, written once: the readers (skeleton, clip, scene)
// and the API entry points (Skeleton::set_body_transform, World::add_body, add_character,
// apply_impulse) check against these, and docs/format.md states each. Every range keeps every
// quantity derived from it finite (no product of bounded values overflows a double) and the
// physics well-posed; each is generous for games and animation.
#pragma once

#include <string>

#include "sinew/core/diagnostics.hpp"

namespace sinew::limits {

// An interval of accepted values: [lo, hi], or (lo, hi] when lo_open, in units. NaN lies in none.
struct Range {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false;
  const char* units = "";  // for messages: "s", "kg", ...
  constexpr bool contains(double x) const { return (lo_open ? x > lo : x >= lo) && x <= hi; }
  // "[lo, hi] units" or "(lo, hi] units", for messages.
  std::string text() const {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]" +
           (*units != '\0' ? std::string(" ") + units : std::string());
  }
};

// --- Skeletons (model units) ---
// A bone point's coordinates lie within +-this, and bone and muscle radii are at most this: the
// solver's products of two coordinates (1e18), of a radius grown by the bulge and the body scale
// (1e15), stay far from overflow, and single-precision outputs (the crowd path, glTF) from it.
inline constexpr double kMaxCoordinate = 1e9;
inline constexpr double kMinBoneLength = 1e-9;  // shorter bones have no direction
inline constexpr Range kBulge{0.0, 1e3};        // radius gain per unit activation
// Seconds: muscle time constants, key times and clip durations, and in scenes event times, fades
// and clip starts (1e6 s is 11 days; single-precision glTF times stay exact to a tenth of a second).
inline constexpr Range kTime{0.0, 1e6, false, "s"};
inline constexpr Range kUnit{0.0, 1.0};  // commands, activations, tone, chain weights, restitution

// --- The body transform (Skeleton::set_body_transform, a scene's <character>) ---
// Translation coordinates lie within +-this, world units: as far as a model's own points reach.
inline constexpr double kMaxTranslation = kMaxCoordinate;
// Uniform scale: a metre-sized model from 1 mm to 1 km. Masses grow with its cube and inertias
// with its fifth power, 1e-15 to 1e15 of the model's: every product stays finite.
inline constexpr Range kScale{1e-3, 1e3};
inline constexpr double kMaxAngle = 1e6;  // degrees, a rotation's angle (sin, cos stay exact)

// --- Physics worlds and scenes (SI units) ---
// Metres: positions (a character's translation, projectiles, collider centres, plane offsets,
// the ground height, hit points) and a character's reach from its origin. At 1e6 m a double still
// resolves 1e-10 m, far below the contact margin (0.02 m) and joint tolerances, and squared
// distances (1e12) stay exact enough for the contact tests.
inline constexpr double kMaxPosition = 1e6;
// Kilograms of a projectile: a 1 g pellet to a 1000 t weight. Mass ratios with bones (about
// 0.01 to 50 kg) stay within 1e9, which the contact solver's effective masses resolve in double.
inline constexpr Range kMass{1e-3, 1e6, false, "kg"};
// Metres, a projectile's radius or half extents: from 1 mm (a pellet), so that its inertia
// (0.4 m r^2 >= 4e-10 kg m^2) and the ratio of its size to the contact margin stay well-posed,
// to 1 km.
inline constexpr Range kBodySize{1e-3, 1e3, false, "m"};
// Metres, a static box's half extents or a sphere's radius: 1 mm to the world's reach.
inline constexpr Range kColliderSize{1e-3, 1e6, false, "m"};
inline constexpr double kMaxGravity = 1e3;   // m/s^2, the gravity vector's length (100 g)
inline constexpr double kMaxImpulse = 1e6;   // N s, a hit's length: 1000 t stopped from 1 m/s
inline constexpr Range kFriction{0.0, 1e3};  // Coulomb coefficients
// Speeds and spins (a character's or projectile's velocity, a projectile's angular velocity)
// start within the world's runaway bounds, PhysicsSettings::max_speed and max_spin: a speed at
// most this share of max_speed (5000 m/s by default, above a rifle bullet's 1000), so that gravity
// and contacts in its first steps cannot carry a valid body past the bound; a spin at most max_spin.
inline constexpr double kStartSpeedShare = 0.5;
constexpr double max_start_speed(double max_speed) { return kStartSpeedShare * max_speed; }

}  // namespace sinew::limits
