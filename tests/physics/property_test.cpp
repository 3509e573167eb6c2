// A property test of the physics (issue 19): random valid worlds (a seeded generator: static
// boxes, spheres and planes; the bundled models at random places, turns and velocities;
// projectiles of random shape, size, mass and speed; random hits and tone changes) run for a
// simulated second with the solver under test, and never produce a non-finite state, a bone
// length off by more than 0.5 %, a bone or projectile that moves farther in a step than
// max_speed allows, or a state hash that differs between two runs.
//
// The ranges are the documented ones (docs/format.md; the readers check the same) except for
// places and hits: positions within 4 m of the origin (accepted: 1e6 m), projectile masses 1e-3
// to 1e6 kg, sizes 1 mm to 0.5 m, speeds up to 5000 m/s (half max_speed, the fastest start
// accepted), hits up to 200 N s (accepted: 1e6; 200 N s on a centipede's leg already truly
// runs away, which the guard must report and keep within the bounds).
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "sinew/physics/world.hpp"
#include "solver_util.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

// Worlds a solver, each run twice, and kRegressions (release: 0.8 s articulated, 1.6 s xpbd,
// which costs more a world; debug with ASan and UBSan: 15 s and 25 s, on a loaded machine).
constexpr int kScenes = test::kSolver == Solver::articulated ? 20 : 6;
// Worlds found to fail once, by their k: 18, a centipede hit on a leg by 174 N s at step 3, which
// truly runs away (its step was once kept after its velocities were slowed: a 600 km jump).
constexpr int kRegressions[] = {18};
constexpr int kSteps = 240;  // one simulated second at the default rate
// No bone or projectile moves farther in a step than max_speed allows (the runaway guard's
// bound; a little over it for a bone's centre, which a joint's turn carries along an arc).
constexpr double kMostMove = 1.1;

// A small deterministic generator (the standard distributions' algorithms differ by library).
struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1p-53; }
  int below(int n) { return static_cast<int>(g() % static_cast<std::uint64_t>(n)); }
  Vec3 vec(double lo, double hi) { return Vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }
  Vec3 direction() {
    for (;;) {
      const Vec3 v = vec(-1.0, 1.0);
      const double l = glm::length(v);
      if (l > 0.1 && l <= 1.0) return v / l;
    }
  }
  Quat rotation() { return glm::angleAxis(uniform(0.0, 6.283185307179586), direction()); }
};

struct Built {
  World world;
  std::vector<int> characters;
  struct Event {
    int step, character, bone;
    bool hit;
    Vec3 impulse;
    double tone, fade;
  };
  std::vector<Event> events;
  explicit Built(const PhysicsSettings& s) : world(s) {}
};

const std::vector<std::shared_ptr<const Rig>>& models() {
  static const std::vector<std::shared_ptr<const Rig>> rigs = [] {
    std::vector<std::shared_ptr<const Rig>> r;
    for (const char* m : {"human", "dog", "arm", "centipede"}) {
      r.push_back(test::load_or_fail(test::models_dir() + "/" + m + ".xml"));
    }
    return r;
  }();
  return rigs;
}

// Uniform in the logarithm, from lo to hi (> lo > 0): each decade as likely.
double log_uniform(Rng& rng, double lo, double hi) { return std::exp(rng.uniform(std::log(lo), std::log(hi))); }

// The world of one seed, the same each time it is built.
void build(std::uint64_t seed, Built& b) {
  Rng rng(seed);
  World& w = b.world;
  for (int k = rng.below(4); k > 0; --k) {
    w.add_box({Vec3(rng.uniform(-3, 3), rng.uniform(-0.5, 1.5), rng.uniform(-3, 3)), rng.rotation(),
               rng.vec(0.05, 1.0), rng.uniform(0.0, 1.5)});
  }
  for (int k = rng.below(3); k > 0; --k) {
    w.add_sphere({Vec3(rng.uniform(-3, 3), rng.uniform(-0.5, 1.0), rng.uniform(-3, 3)), rng.uniform(0.05, 1.0),
                  rng.uniform(0.0, 1.5)});
  }
  if (rng.below(2) == 0) {  // a slope under the ground's level, tilted up to 30 degrees
    const Vec3 n = glm::normalize(Vec3(rng.uniform(-0.5, 0.5), 1.0, rng.uniform(-0.5, 0.5)));
    w.add_plane({n, rng.uniform(-1.0, -0.01), rng.uniform(0.0, 1.5)});
  }
  for (int k = 1 + rng.below(2); k > 0; --k) {
    CharacterDef def;
    def.body.translation = Vec3(rng.uniform(-2, 2), rng.uniform(0.03, 2.0), rng.uniform(-2, 2));
    def.body.rotation = rng.below(2) == 0 ? Quat(1, 0, 0, 0) : rng.rotation();
    def.velocity = rng.direction() * rng.uniform(0.0, 5.0);
    def.tone = rng.uniform(0.0, 1.0);
    def.mode = rng.below(6) == 0 ? Mode::kinematic : Mode::physics;
    const auto& rig = models()[static_cast<std::size_t>(rng.below(static_cast<int>(models().size())))];
    Result<int> c = w.add_character(rig, def);
    if (c) b.characters.push_back(c.value());  // (a rig with two roots is xpbd's only)
  }
  for (int k = rng.below(5); k > 0; --k) {
    BodyDef d;
    d.kind = rng.below(2) == 0 ? BodyDef::Kind::sphere : BodyDef::Kind::box;
    d.radius = log_uniform(rng, 1e-3, 0.5);
    d.half = Vec3(log_uniform(rng, 1e-3, 0.5), log_uniform(rng, 1e-3, 0.5), log_uniform(rng, 1e-3, 0.5));
    d.mass = log_uniform(rng, 1e-3, 1e6);
    d.position = Vec3(rng.uniform(-4, 4), rng.uniform(0.3, 3.0), rng.uniform(-4, 4));
    d.rotation = rng.rotation();
    // Most aimed at a character's root, a third from up to 5000 m/s.
    const double speed = rng.below(3) == 0 ? rng.uniform(0.0, 5000.0) : rng.uniform(0.0, 30.0);
    Vec3 dir = rng.direction();
    if (!b.characters.empty() && rng.below(3) != 0) {
      const Vec3 to = w.bone_center(b.characters[0], 0) - d.position;
      if (glm::length(to) > 1e-6) dir = glm::normalize(to);
    }
    d.velocity = dir * speed;
    d.angular_velocity = rng.direction() * rng.uniform(0.0, 50.0);
    d.friction = rng.uniform(0.0, 1.5);
    d.restitution = rng.uniform(0.0, 1.0);
    ASSERT_TRUE(w.add_body(d).ok());
  }
  for (int k = rng.below(4); k > 0 && !b.characters.empty(); --k) {
    const int c = b.characters[static_cast<std::size_t>(rng.below(static_cast<int>(b.characters.size())))];
    const int bone = rng.below(w.skeleton(c).rig().bone_count());
    const bool hit = rng.below(2) == 0;
    b.events.push_back({rng.below(kSteps), c, bone, hit, rng.direction() * rng.uniform(0.0, 200.0),
                        rng.uniform(0.0, 1.0), rng.uniform(0.0, 0.5)});
  }
}

// Worst relative error of a bone's length against its rest length (at the character's scale).
double worst_length_error(const World& w) {
  double worst = 0.0;
  for (int c = 0; c < w.character_count(); ++c) {
    const Rig& r = w.skeleton(c).rig();
    const double scale = w.character_body(c).scale;
    for (int b = 0; b < r.bone_count(); ++b) {
      const double rest = scale * glm::length(r.bone_rest_end[b] - r.bone_rest_start[b]);
      const BoneSegment& s = w.bones(c)[b];
      worst = std::max(worst, std::abs(glm::length(s.end - s.start) - rest) / rest);
    }
  }
  return worst;
}

// The centres of the simulated characters' bones (a kinematic one follows its driver, and may
// jump with it), then the projectiles' centres.
void positions(const World& w, std::vector<Vec3>& out) {
  out.clear();
  for (int c = 0; c < w.character_count(); ++c) {
    if (w.mode(c) != Mode::physics) continue;
    for (int b = 0; b < w.skeleton(c).rig().bone_count(); ++b) out.push_back(w.bone_center(c, b));
  }
  for (int p = 0; p < w.projectile_count(); ++p) out.push_back(w.projectile(p).position);
}

// The farthest that a bone or a projectile moved in the step, from its centre before.
struct Jump {
  double distance = 0.0;
  std::string what;
};
Jump farthest_move(const World& w, const std::vector<Vec3>& before) {
  std::vector<Vec3> now;
  positions(w, now);
  Jump j;
  std::size_t k = 0;
  for (int c = 0; c < w.character_count(); ++c) {
    if (w.mode(c) != Mode::physics) continue;
    for (int b = 0; b < w.skeleton(c).rig().bone_count(); ++b, ++k) {
      const double d = glm::length(now[k] - before[k]);
      if (d > j.distance) j = {d, "bone " + std::to_string(b) + " of character " + std::to_string(c)};
    }
  }
  for (int p = 0; p < w.projectile_count(); ++p, ++k) {
    const double d = glm::length(now[k] - before[k]);
    if (d > j.distance) j = {d, "projectile " + std::to_string(p)};
  }
  return j;
}

// Runs seed's world for a second; the state's hash at the end.
std::uint64_t run(std::uint64_t seed) {
  Built b(test::physics_settings());
  build(seed, b);
  World& w = b.world;
  std::vector<Vec3> before;
  for (int step = 0; step < kSteps; ++step) {
    positions(w, before);
    for (const Built::Event& e : b.events) {
      if (e.step != step) continue;
      if (e.hit) {
        const Status s = w.apply_impulse(e.character, e.bone, w.bone_center(e.character, e.bone), e.impulse);
        EXPECT_TRUE(s.ok()) << "seed " << seed << ", step " << step << ": "
                            << (s.ok() ? "" : s.errors().front().message);
      } else {
        EXPECT_TRUE(w.set_tone(e.character, e.tone, e.fade).ok());
      }
    }
    (void)w.step();  // (a runaway's report is allowed; its state must stay finite)
    if (!test::all_finite(w)) {
      ADD_FAILURE() << "seed " << seed << ": a non-finite state at step " << step;
      return 0;
    }
    const double err = worst_length_error(w);
    if (err > 0.005) {
      ADD_FAILURE() << "seed " << seed << ": a bone's length off by " << err * 100 << " % at step " << step;
      return 0;
    }
    const Jump j = farthest_move(w, before);
    if (j.distance > kMostMove * w.settings().max_speed * w.settings().step) {
      ADD_FAILURE() << "seed " << seed << ": " << j.what << " moved " << j.distance << " m at step " << step
                    << " (max_speed allows " << w.settings().max_speed * w.settings().step << " m a step)";
      return 0;
    }
  }
  return w.state_hash();
}

TEST(PhysicsProperty, RandomWorldsStayFiniteRigidAndDeterministic) {
  std::vector<int> worlds;
  for (int k = 0; k < kScenes; ++k) worlds.push_back(k);
  for (const int k : kRegressions) {
    if (k >= kScenes) worlds.push_back(k);
  }
  for (const int k : worlds) {
    const std::uint64_t seed = 0x5eed0000u + static_cast<std::uint64_t>(k);
    const std::uint64_t first = run(seed);
    EXPECT_EQ(first, run(seed)) << "seed " << seed << ": two runs differ";
  }
}

// A true runaway (a hit of 1e5 N s on a human's last bone: thousands of times max_speed) is
// reported, and no bone moves farther in the step than max_speed allows.
TEST(PhysicsProperty, ARunawayIsReportedAndMovesNoFartherThanTheBound) {
  World w(test::physics_settings());
  CharacterDef def;
  def.body.translation = Vec3(0.0, 0.03, 0.0);
  const Result<int> c = w.add_character(models()[0], def);
  ASSERT_TRUE(c.ok());
  const int bone = w.skeleton(c.value()).rig().bone_count() - 1;
  std::vector<Vec3> before;
  positions(w, before);
  ASSERT_TRUE(w.apply_impulse(c.value(), bone, w.bone_center(c.value(), bone), Vec3(1e5, 0.0, 0.0)).ok());
  const Status s = w.step();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.errors().front().message.find("ran away"), std::string::npos) << s.errors().front().message;
  EXPECT_EQ(w.last_runaway().character, c.value());
  EXPECT_TRUE(test::all_finite(w));
  const Jump j = farthest_move(w, before);
  EXPECT_LE(j.distance, kMostMove * w.settings().max_speed * w.settings().step) << j.what;
}

}  // namespace
}  // namespace sinew
