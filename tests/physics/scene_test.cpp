// The bundled scenes do what their comments claim, and the scene reader reports bad scenes.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sinew/io/scene.hpp"
#include "box_util.hpp"
#include "solver_util.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

std::unique_ptr<Scene> bundled(const std::string& name) {
  Result<std::unique_ptr<Scene>> s = load_scene(test::models_dir() + "/scenes/" + name + ".xml", 0.0, test::kSolver);
  if (!s) {
    ADD_FAILURE() << format(s.errors().front());
    return nullptr;
  }
  return std::move(s.value());
}

// Degrees between the root bone's up (its rest +y) and the world's up.
double root_tilt(const World& w, int c) {
  const Vec3 up = w.bone_rotation(c, 0) * Vec3(0, 1, 0);
  return std::acos(std::clamp(up.y, -1.0, 1.0)) * kRadToDeg;
}

double lowest_point(const World& w, int c) {
  double lo = 1e300;
  for (int b = 0; b < w.skeleton(c).rig().bone_count(); ++b) {
    const BoneSegment& s = w.bones(c)[b];
    lo = std::min({lo, s.start.y - w.bone_radius(c, b), s.end.y - w.bone_radius(c, b)});
  }
  return lo;
}

double highest_point(const World& w, int c) {
  double hi = -1e300;
  for (int b = 0; b < w.skeleton(c).rig().bone_count(); ++b) {
    const BoneSegment& s = w.bones(c)[b];
    hi = std::max({hi, s.start.y + w.bone_radius(c, b), s.end.y + w.bone_radius(c, b)});
  }
  return hi;
}

TEST(BundledScenes, CliffTheLimpBodyFallsOffAndEndsBelowTheLedge) {
  auto s = bundled("cliff");
  ASSERT_TRUE(s);
  const double ledge = 2.0;  // the box's top
  // Alive, it stands on the ledge for the first 0.3 s (the pelvis about 0.95 m up).
  ASSERT_TRUE(advance_scene(*s, 0.3).ok());
  EXPECT_GT(s->world.bone_center(0, 0).y, ledge + 0.9);
  ASSERT_TRUE(advance_scene(*s, s->duration).ok());
  // Dead, it is entirely below the ledge, beyond its edge (z > 0), lying on the ground.
  EXPECT_LT(highest_point(s->world, 0), ledge);
  EXPECT_GT(s->world.bone_center(0, 0).z, 0.0);
  EXPECT_LT(lowest_point(s->world, 0), 0.05);
}

TEST(BundledScenes, WallTheHandsStopAtTheWallWhileTheBodyCarriesOn) {
  auto s = bundled("wall");
  ASSERT_TRUE(s);
  const double face = 1.2;  // the wall's face, z
  const World& w = s->world;
  const Rig& r = w.skeleton(0).rig();
  const int hand = r.bone_index.find("hand_l"), chest = r.bone_index.find("chest");
  auto front = [&](int b) { return w.bones(0)[b].end.z + w.bone_radius(0, b); };
  int contact = -1;  // step of the first touch
  double hand_at = 0.0, chest_at = 0.0, chest_max = -1e300, deepest = 0.0;
  for (int k = 1; k * w.settings().step <= s->duration; ++k) {
    ASSERT_TRUE(advance_scene(*s, k * w.settings().step).ok());
    for (int b = 0; b < r.bone_count(); ++b) deepest = std::max(deepest, front(b) - face);
    if (contact < 0 && front(hand) > face - 1e-3) {
      contact = k;
      hand_at = w.bones(0)[hand].end.z;
      chest_at = w.bone_center(0, chest).z;
    }
    if (contact >= 0) chest_max = std::max(chest_max, w.bone_center(0, chest).z);
    if (contact >= 0 && k == contact + 10) {
      // 42 ms after the touch the fingertips have stayed at the wall while the chest moved on.
      EXPECT_LT(std::abs(w.bones(0)[hand].end.z - hand_at), 2e-3);
      EXPECT_GT(w.bone_center(0, chest).z - chest_at, 0.08);
    }
  }
  ASSERT_GT(contact, 0);
  EXPECT_LT(deepest, 5e-3);  // m past the wall's face, over the whole run
  EXPECT_GT(chest_max, chest_at + 0.2);  // the torso passed where it was at the touch
}

// Run on past its 2 s, the light scene's character comes to rest and sleeps: near rest a body
// takes every pass, since with one a small spin can linger in a joint (a shoulder turning at
// 0.48 rad/s kept it awake for good).
TEST(BundledScenes, ProjectileLightTheCharacterComesToRestAndSleeps) {
  auto s = bundled("projectile_light");
  ASSERT_TRUE(s);
  ASSERT_TRUE(advance_scene(*s, 8.0).ok());
  EXPECT_TRUE(s->world.asleep(0));
}

TEST(BundledScenes, ProjectileLightPushesTheArmAndLeavesTheCharacterStanding) {
  auto s = bundled("projectile_light");
  ASSERT_TRUE(s);
  const World& w = s->world;
  const Rig& r = w.skeleton(0).rig();
  std::vector<Vec3> before(r.bone_count());
  for (int b = 0; b < r.bone_count(); ++b) before[b] = w.bone_center(0, b);
  const char* chain[] = {"upper_arm_l", "forearm_l", "hand_l"};  // struck, parent, child
  std::vector<double> pushed(3, 0.0);  // furthest -x displacement along the ball's path
  while (w.time() < s->duration) {
    ASSERT_TRUE(advance_scene(*s, w.time() + 0.5 * w.settings().step + w.settings().step).ok());
    for (int k = 0; k < 3; ++k) {
      const int b = r.bone_index.find(chain[k]);
      pushed[k] = std::max(pushed[k], before[b].x - w.bone_center(0, b).x);
    }
  }
  EXPECT_GT(pushed[0], 0.01) << "the parent moves";
  EXPECT_GT(pushed[1], 0.03) << "the struck forearm moves along the ball's path";
  EXPECT_GT(pushed[2], 0.03) << "the child moves";
  EXPECT_LT(root_tilt(w, 0), 15.0);
  EXPECT_GT(w.bone_center(0, 0).y, 0.85);  // still standing
}

TEST(BundledScenes, ProjectileHeavyKnocksTheCharacterOver) {
  auto s = bundled("projectile_heavy");
  ASSERT_TRUE(s);
  ASSERT_TRUE(advance_scene(*s, s->duration).ok());
  EXPECT_GT(root_tilt(s->world, 0), 60.0);
  EXPECT_LT(s->world.bone_center(0, 0).y, 0.4);
}

TEST(BundledScenes, StairsTumbleEndsAtTheFootWithoutSinkingIntoSteps) {
  auto s = bundled("stairs");
  ASSERT_TRUE(s);
  const World& w = s->world;
  double worst = 0.0;  // deepest that any capsule end sinks into a step top
  while (w.time() < s->duration) {
    ASSERT_TRUE(advance_scene(*s, w.time() + 1.5 * w.settings().step).ok());
    for (const BoxShape& box : w.boxes()) {
      const double top = box.center.y + box.half.y;
      for (int b = 0; b < w.skeleton(0).rig().bone_count(); ++b) {
        for (const Vec3& p : {w.bones(0)[b].start, w.bones(0)[b].end}) {
          const Vec3 d = glm::abs(p - box.center);
          if (d.x < box.half.x && d.z < box.half.z - 0.05 && p.y < top + 0.01) {
            worst = std::max(worst, top - (p.y - w.bone_radius(0, b)));
          }
        }
      }
    }
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(w.bone_center(0, 0).z, 1.5);  // past the last step
  EXPECT_LT(w.bone_center(0, 0).y, 0.3);  // lying at the bottom
}

TEST(BundledScenes, CratesTheStackStandsUntilHitThenTumblesToTheGround) {
  auto s = bundled("crates");
  ASSERT_TRUE(s);
  const World& w = s->world;
  ASSERT_EQ(w.projectile_count(), 3);
  std::vector<Vec3> start;
  for (int p = 0; p < 3; ++p) start.push_back(w.projectile(p).position);
  // Before the hands arrive (about 0.25 s) the stack stands still, each crate on the one below.
  ASSERT_TRUE(advance_scene(*s, 0.2).ok());
  for (int p = 0; p < 3; ++p) {
    EXPECT_LT(glm::length(w.projectile(p).position - start[p]), 1e-3) << p;
    EXPECT_LT(glm::length(w.projectile(p).velocity), 0.01) << p;
  }
  ASSERT_TRUE(advance_scene(*s, s->duration).ok());
  for (int p = 0; p < 3; ++p) {
    const World::ProjectileView v = w.projectile(p);
    EXPECT_GT(v.position.z, start[p].z + 0.3) << p;  // pushed on, away from the body
    // At rest: slower than the world's sleep speed. Not necessarily asleep, since a crate's
    // island sleeps only with the body when they touch, and the body may still be sliding off
    // one (a throw 1e-6 m/s faster or slower settles seconds apart).
    EXPECT_LT(glm::length(v.velocity), w.settings().sleep_speed) << p;
    // On the ground: its lowest corner within 2 mm of it.
    double lowest = 1e300;
    for (int k = 0; k < 8; ++k) lowest = std::min(lowest, test::box_corner(v, k).y);
    EXPECT_NEAR(lowest, 0.0, 2e-3) << p;
    for (int q = 0; q < 3; ++q) {
      if (q != p) {
        EXPECT_LT(test::corner_depth(v, w.projectile(q)), 2e-3) << p << " " << q;
      }
    }
  }
}

TEST(BundledScenes, TheSameSceneGivesTheSameHash) {
  auto a = bundled("stairs"), b = bundled("stairs");
  ASSERT_TRUE(a && b);
  ASSERT_TRUE(advance_scene(*a, 1.0).ok());
  ASSERT_TRUE(advance_scene(*b, 1.0).ok());
  EXPECT_EQ(a->world.state_hash(), b->world.state_hash());
}

// Each bundled scene's state after a second is the one recorded in tests/golden/scene_hashes.txt,
// to the bit, in every build of this code (release, and under the sanitizers): a change that
// moves any body shows. A change meant to alter the motion records the new hashes with
// scripts/update-goldens.sh.
TEST(BundledScenes, EachGivesItsRecordedHash) {
  const std::string path = std::string(SINEW_GOLDEN_DIR) + "/scene_hashes.txt";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  const std::string solver = test::kSolver == Solver::xpbd ? "xpbd" : "articulated";
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string which, scene, recorded;
    ASSERT_TRUE(fields >> which >> scene >> recorded) << path << ": " << line;
    if (which != solver) continue;
    auto s = bundled(scene);
    ASSERT_TRUE(s);
    ASSERT_TRUE(advance_scene(*s, 1.0).ok()) << scene;
    char hash[32];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, s->world.state_hash());
    EXPECT_EQ(hash, recorded) << scene << " with " << solver
                              << ": if the change means to alter the motion, run "
                                 "scripts/update-goldens.sh";
    ++checked;
  }
  EXPECT_EQ(checked, 6);  // the six bundled scenes
}

Diagnostics scene_errors(const std::string& xml) {
  Result<std::unique_ptr<Scene>> s = parse_scene(xml, "s.xml", test::models_dir() + "/scenes");
  return s ? Diagnostics{} : s.errors();
}

TEST(SceneReader, ReportsEveryErrorInFileOrderWithPlaces) {
  const Diagnostics d = scene_errors(R"(<scene version="1">
  <box center="0 1" half="1 1 1"/>
  <character id="a" model="../human.xml" tone="2"/>
  <projectile shape="sphere" radius="0.1" mass="-1" position="0 0 0"/>
  <hit time="1" character="b" bone="chest" impulse="0 0 1"/>
  <tone time="0" character="a" value="0.5" fadee="1"/>
  <spere center="0 0 0"/>
  <gravity value="0 -9.81 nope"/>
</scene>)");
  ASSERT_EQ(d.size(), 7u);
  EXPECT_EQ(d[0].loc.line, 2);
  EXPECT_NE(d[0].message.find("not a vector"), std::string::npos);
  EXPECT_EQ(d[1].loc.line, 3);
  EXPECT_NE(d[1].message.find("tone=\"2\" is out of range"), std::string::npos);
  EXPECT_EQ(d[2].loc.line, 4);
  EXPECT_NE(d[2].message.find("mass"), std::string::npos);
  EXPECT_EQ(d[3].loc.line, 5);
  EXPECT_NE(d[3].message.find("unknown character 'b'"), std::string::npos);
  EXPECT_EQ(d[4].loc.line, 6);
  EXPECT_NE(d[4].message.find("did you mean 'fade'"), std::string::npos);
  EXPECT_EQ(d[5].loc.line, 7);
  EXPECT_NE(d[5].message.find("did you mean 'sphere'"), std::string::npos);
  EXPECT_EQ(d[6].loc.line, 8);
  for (const Diagnostic& x : d) {
    EXPECT_EQ(x.file, "s.xml");
    EXPECT_GT(x.loc.column, 0);
  }
}

TEST(SceneReader, ErrorsInAModelNameTheModelFile) {
  const Diagnostics d = scene_errors(R"(<scene><character id="a" model="missing.xml"/></scene>)");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("missing.xml"), std::string::npos);
  const Diagnostics m = scene_errors(R"(<scene>
  <character id="a" model="../human.xml"><contract muscle="bicep_l"/><bone id="head" radius="0.1"/></character>
</scene>)");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].message.find("did you mean 'biceps_l'"), std::string::npos);
}

TEST(SceneReader, ARestitutionOutsideZeroToOneIsAnError) {
  const Diagnostics d = scene_errors(R"(<scene>
  <projectile radius="0.1" mass="1" position="0 1 0" restitution="1.5"/>
</scene>)");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].loc.line, 2);
  EXPECT_NE(d[0].message.find("restitution=\"1.5\" is out of range"), std::string::npos) << d[0].message;
}

TEST(SceneReader, PassCountsMustBeWholeAndInOrder) {
  const Diagnostics d = scene_errors(R"(<scene iterations="2" min_iterations="3"/>)");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].loc.line, 1);
  EXPECT_EQ(d[0].loc.column, 39);  // the value of min_iterations
  EXPECT_NE(d[0].message.find("min_iterations (3) is more than iterations (2)"), std::string::npos) << d[0].message;
  const Diagnostics e = scene_errors(R"(<scene min_iterations="1.5" slow_speed="-1"/>)");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].message.find("min_iterations must be a whole number"), std::string::npos) << e[0].message;
  EXPECT_NE(e[1].message.find("slow_speed=\"-1\" is out of range"), std::string::npos) << e[1].message;
  // The solver is one of two, named where it is given.
  const Diagnostics g = scene_errors(R"(<scene solver="featherstone"/>)");
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NE(g[0].message.find("xpbd"), std::string::npos) << g[0].message;
  EXPECT_EQ(g[0].loc.line, 1);
  EXPECT_EQ(g[0].loc.column, 16);  // the value
  // A bad iterations is one error, not also an order error against it.
  const Diagnostics f = scene_errors(R"(<scene iterations="1.5" min_iterations="2"/>)");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].message.find("iterations must be a whole number"), std::string::npos) << f[0].message;
}

TEST(SceneReader, ReadsEverySetting) {
  Result<std::unique_ptr<Scene>> s = parse_scene(R"(<scene name="all" duration="1.5" rate="120" substeps="4" iterations="3" min_iterations="2" slow_speed="0.25" self_collision="true" solver="articulated">
  <gravity value="0 -1.62 0"/>
  <ground height="-1" friction="0.3"/>
  <plane normal="0 0 -2" offset="-3"/>
  <sphere center="5 0 0" radius="1"/>
  <character id="arm" model="../arm.xml" translate="0 1 0" rotate="0 1 0 90" scale="2" mode="kinematic" tone="0.5">
    <bone id="forearm" radius="0.02" weight="0.5"/>
  </character>
  <projectile id="brick" shape="box" half="0.1 0.05 0.05" mass="2" position="0 3 0" angular_velocity="0 90 0" restitution="0.6"/>
  <mode time="0.5" character="arm" value="physics"/>
  <contract time="0.2" character="arm" muscle="biceps" value="0.5"/>
</scene>)", "s.xml", test::models_dir() + "/scenes");
  ASSERT_TRUE(s) << format(s.errors().front());
  const Scene& sc = *s.value();
  EXPECT_EQ(sc.name, "all");
  EXPECT_EQ(sc.duration, 1.5);
  EXPECT_DOUBLE_EQ(sc.world.settings().step, 1.0 / 120);
  EXPECT_EQ(sc.world.settings().substeps, 4);
  EXPECT_EQ(sc.world.settings().iterations, 3);
  EXPECT_EQ(sc.world.settings().min_iterations, 2);
  EXPECT_EQ(sc.world.settings().slow_speed, 0.25);
  EXPECT_TRUE(sc.world.settings().self_collision);
  EXPECT_EQ(sc.world.settings().solver, Solver::articulated);
  EXPECT_EQ(sc.world.settings().gravity, Vec3(0, -1.62, 0));
  EXPECT_EQ(sc.world.settings().ground_height, -1.0);
  ASSERT_EQ(sc.world.planes().size(), 1u);
  EXPECT_EQ(sc.world.planes()[0].normal, Vec3(0, 0, -1));
  EXPECT_EQ(sc.world.spheres().size(), 1u);
  EXPECT_EQ(sc.world.mode(0), Mode::kinematic);
  EXPECT_EQ(sc.world.tone(0), 0.5);
  EXPECT_DOUBLE_EQ(sc.world.bone_radius(0, 1), 0.04);  // 0.02 model units at scale 2
  EXPECT_NEAR(glm::length(sc.world.projectile(0).angular_velocity - Vec3(0, kPi / 2, 0)), 0, 1e-12);
  EXPECT_EQ(sc.world.projectile(0).restitution, 0.6);
  ASSERT_EQ(sc.events.size(), 2u);  // sorted by time
  EXPECT_EQ(sc.events[0].kind, SceneEvent::Kind::contract);
  EXPECT_EQ(sc.events[1].kind, SceneEvent::Kind::mode);
}

// A runaway is reported at the scene's element of the body that ran away, by its id: a bone of
// a character hit with the largest accepted impulse, and a projectile set moving past max_speed
// (by the test's hand: no accepted input starts one so fast).
TEST(SceneRunaway, IsReportedAtTheElementOfTheBodyThatRanAway) {
  Result<std::unique_ptr<Scene>> s = parse_scene(R"(<scene version="1">
  <character id="victim" model="../human.xml" translate="0 0.03 0"/>
  <hit time="0.01" character="victim" bone="forearm_l" impulse="1000000 0 0"/>
</scene>)", "s.xml", test::models_dir() + "/scenes", 0.0, test::kSolver);
  ASSERT_TRUE(s.ok()) << format(s.errors()[0]);
  const Status st = advance_scene(*s.value(), 0.1);
  ASSERT_FALSE(st.ok());
  const Diagnostic& d = st.errors()[0];
  EXPECT_EQ(d.loc.line, 2);
  EXPECT_EQ(d.loc.column, 3);
  EXPECT_NE(d.message.find("of character 'victim' ran away at t = "), std::string::npos) << d.message;
  EXPECT_EQ(d.message.rfind("bone '", 0), 0u) << d.message;
}

TEST(SceneRunaway, AProjectileIsNamedByItsIdAtItsElement) {
  Scene sc(test::physics_settings());
  sc.source = "p.xml";
  BodyDef b;
  b.radius = 0.05;
  b.mass = 1.0;
  b.position = Vec3(0.0, 5.0, 0.0);
  ASSERT_TRUE(sc.world.add_body(b).ok());
  sc.projectile_id.push_back("ball");
  sc.projectile_loc.push_back({7, 5});
  test::WorldAccess::set_projectile_velocity(sc.world, 0, Vec3(2.0 * sc.world.settings().max_speed, 0, 0));
  const Status st = advance_scene(sc, sc.world.settings().step);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.errors()[0].loc.line, 7);
  EXPECT_EQ(st.errors()[0].loc.column, 5);
  EXPECT_EQ(st.errors()[0].message.rfind("projectile 'ball' ran away at t = ", 0), 0u) << st.errors()[0].message;
}

}  // namespace
}  // namespace sinew
