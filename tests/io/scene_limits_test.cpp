// The ranges of sinew/core/limits.hpp as the readers and the API apply them: every bounded number
// just outside its range is an error at its place, just inside it reads and runs to a finite
// state; and every reader rejects, with its place, an element or text it would not use.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sinew/core/limits.hpp"
#include "sinew/io/scene.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

// Line 1 opens the scene, line 2 declares character "c" (the arm), line 3 is the case's.
std::string scene_with(const std::string& line) {
  return "<scene name=\"t\" version=\"1\" duration=\"0.05\">\n"
         "  <character id=\"c\" model=\"arm.xml\" translate=\"0 1 0\"/>\n  " +
         line + "\n</scene>\n";
}

Result<std::unique_ptr<Scene>> read(const std::string& xml) {
  return parse_scene(xml, "t.xml", test::models_dir());
}

std::string all(const Diagnostics& d) {
  std::string out;
  for (const Diagnostic& x : d) out += format(x) + "\n";
  return out;
}

// Every body of the world is finite after a few steps (the runaway guard may report, but keeps
// the state finite).
void expect_finite_after_steps(Scene& scene, const std::string& what) {
  for (int i = 0; i < 5; ++i) (void)scene.world.step();
  const World& w = scene.world;
  for (int c = 0; c < w.character_count(); ++c) {
    for (const BoneSegment& s : w.bones(c)) {
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(std::isfinite(s.start[k]) && std::isfinite(s.end[k])) << what;
      }
    }
  }
  for (int p = 0; p < w.projectile_count(); ++p) {
    const World::ProjectileView v = w.projectile(p);
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(v.position[k]) && std::isfinite(v.velocity[k]) &&
                  std::isfinite(v.angular_velocity[k]))
          << what;
    }
  }
}

struct Bounded {
  const char* name;
  std::string line;  // the case's element, with $ for the value
  std::string outside, inside;
  std::string message;  // a regular expression the error at line 3 must contain
};
void PrintTo(const Bounded& c, std::ostream* os) { *os << c.name; }

std::string with(std::string line, const std::string& value) {
  line.replace(line.find('$'), 1, value);
  return line;
}

class SceneRangeTest : public ::testing::TestWithParam<Bounded> {};

TEST_P(SceneRangeTest, OutsideIsAnErrorAtItsPlaceInsideRunsFinite) {
  const Bounded& c = GetParam();
  Result<std::unique_ptr<Scene>> bad = read(scene_with(with(c.line, c.outside)));
  ASSERT_FALSE(bad) << c.name << "=" << c.outside << " was accepted";
  ASSERT_EQ(bad.errors().size(), 1u) << all(bad.errors());
  const Diagnostic& d = bad.errors().front();
  EXPECT_EQ(d.file, "t.xml");
  EXPECT_EQ(d.loc.line, 3) << format(d);
  // The column is that of the attribute's value (after the two spaces the line starts with).
  const std::size_t quote = c.line.rfind('"', c.line.find('$'));
  EXPECT_EQ(d.loc.column, static_cast<int>(quote) + 4) << format(d);
  EXPECT_TRUE(::testing::Matches(::testing::ContainsRegex(c.message))(d.message)) << format(d);
  EXPECT_NE(d.message.find("must"), std::string::npos) << "no fix in: " << d.message;

  Result<std::unique_ptr<Scene>> good = read(scene_with(with(c.line, c.inside)));
  ASSERT_TRUE(good) << c.name << "=" << c.inside << ":\n" << all(good.errors());
  expect_finite_after_steps(*good.value(), c.name);
}

const PhysicsSettings kSet;
const std::string kMaxSpeed = format_number(limits::max_start_speed(kSet.max_speed));
const std::string kOverSpeed = format_number(limits::max_start_speed(kSet.max_speed) * (1 + 1e-9));
const std::string kMaxSpin = format_number(kSet.max_spin * kRadToDeg * (1 - 1e-12));
const std::string kOverSpin = format_number(kSet.max_spin * kRadToDeg * (1 + 1e-9));
const std::string kBall = "<projectile radius=\"0.1\" mass=\"1\" position=\"0 3 0\" ";

INSTANTIATE_TEST_SUITE_P(
    Scene, SceneRangeTest,
    ::testing::Values(
        Bounded{"translate_far", "<character id=\"d\" model=\"arm.xml\" translate=\"$ 0 0\"/>", "1e308", "1e6", "translate=.* each coordinate must lie in \\[-1000000, 1000000\\] m"},
        Bounded{"translate_just_past", "<character id=\"d\" model=\"arm.xml\" translate=\"0 $ 0\"/>", "-1000000.001", "-1000000", "translate="},
        Bounded{"scale_small", "<character id=\"d\" model=\"arm.xml\" scale=\"$\"/>", "0.000999", "0.001", "scale=.* must lie in \\[0.001, 1000\\]"},
        Bounded{"scale_large", "<character id=\"d\" model=\"arm.xml\" scale=\"$\"/>", "1000.001", "1000", "scale="},
        Bounded{"character_speed", "<character id=\"d\" model=\"arm.xml\" velocity=\"$ 0 0\"/>", kOverSpeed, kMaxSpeed, "velocity=.* its length must be at most " + kMaxSpeed + " m/s"},
        Bounded{"tone", "<character id=\"d\" model=\"arm.xml\" tone=\"$\"/>", "1.0000001", "1", "tone="},
        Bounded{"clip_start", "<character id=\"d\" model=\"arm.xml\" clip_start=\"$\"/>", "1000000.1", "1000000", "clip_start=.*\\[0, 1000000\\]"},
        Bounded{"rotate_angle", "<character id=\"d\" model=\"arm.xml\" rotate=\"0 1 0 $\"/>", "1000001", "-1000000", "angle must lie in"},
        Bounded{"bone_radius", "<character id=\"d\" model=\"arm.xml\"><bone id=\"forearm\" radius=\"$\"/></character>", "0", "0.01", "radius=.*\\(0, 1000000000\\]"},
        Bounded{"bone_weight", "<character id=\"d\" model=\"arm.xml\"><bone id=\"forearm\" weight=\"$\"/></character>", "-0.001", "0", "weight="},
        Bounded{"contract_value", "<character id=\"d\" model=\"arm.xml\"><contract muscle=\"biceps\" value=\"$\"/></character>", "1.5", "0.5", "value="},
        Bounded{"projectile_radius_degenerate", "<projectile mass=\"1\" position=\"0 3 0\" radius=\"$\"/>", "1e-200", "0.001", "radius=.* must lie in \\[0.001, 1000\\]"},
        Bounded{"projectile_radius_huge", "<projectile mass=\"1\" position=\"0 3000 0\" radius=\"$\"/>", "1000.1", "1000", "radius="},
        Bounded{"projectile_mass_degenerate", "<projectile radius=\"0.1\" position=\"0 3 0\" mass=\"$\"/>", "4.9e-324", "0.001", "mass=.* must lie in \\[0.001, 1000000\\]"},
        Bounded{"projectile_mass_huge", "<projectile radius=\"0.1\" position=\"0 3 0\" mass=\"$\"/>", "1000000.1", "1000000", "mass="},
        Bounded{"projectile_half", "<projectile shape=\"box\" mass=\"1\" position=\"0 3 0\" half=\"0.1 $ 0.1\"/>", "0.0009", "0.001", "half must be three numbers in \\[0.001, 1000\\]"},
        Bounded{"projectile_position", "<projectile radius=\"0.1\" mass=\"1\" position=\"$ 3 0\"/>", "1000000.5", "1000000", "position="},
        Bounded{"projectile_speed", kBall + "velocity=\"0 0 $\"/>", kOverSpeed, kMaxSpeed, "velocity=.*at most " + kMaxSpeed},
        Bounded{"projectile_spin", kBall + "angular_velocity=\"$ 0 0\"/>", kOverSpin, kMaxSpin, "angular_velocity=.*degrees/s"},
        Bounded{"projectile_friction", kBall + "friction=\"$\"/>", "1000.5", "1000", "friction="},
        Bounded{"projectile_restitution", kBall + "restitution=\"$\"/>", "-0.01", "1", "restitution="},
        Bounded{"hit_impulse", "<hit character=\"c\" bone=\"forearm\" impulse=\"0 0 $\"/>", "1000000.1", "1000000", "impulse=.*at most 1000000 N s"},
        Bounded{"hit_point", "<hit character=\"c\" bone=\"forearm\" impulse=\"0 0 1\" point=\"0 $ 0\"/>", "2e6", "-1e6", "point="},
        Bounded{"hit_time", "<hit character=\"c\" bone=\"forearm\" impulse=\"0 0 1\" time=\"$\"/>", "-1", "1000000", "time="},
        Bounded{"tone_fade", "<tone character=\"c\" value=\"0\" fade=\"$\"/>", "1e7", "1000000", "fade="},
        Bounded{"gravity", "<gravity value=\"0 $ 0\"/>", "-1000.001", "-1000", "value=.*at most 1000 m/s\\^2"},
        Bounded{"ground_height", "<ground height=\"$\"/>", "1000001", "-1000000", "height="},
        Bounded{"ground_friction", "<ground friction=\"$\"/>", "-1", "0", "friction="},
        Bounded{"plane_offset", "<plane normal=\"0 1 0\" offset=\"$\"/>", "-1000000.5", "-10", "offset="},
        Bounded{"box_center", "<box center=\"$ 0 0\" half=\"1 1 1\"/>", "1e300", "1e6", "center="},
        Bounded{"box_half", "<box center=\"5 0 0\" half=\"$ 1 1\"/>", "1e-200", "0.001", "half must be three numbers in \\[0.001, 1000000\\]"},
        Bounded{"sphere_radius", "<sphere center=\"5 0 0\" radius=\"$\"/>", "1000000.5", "1000000", "radius="},
        Bounded{"sphere_center", "<sphere radius=\"1\" center=\"0 0 $\"/>", "-1e7", "1e6", "center="}),
    [](const auto& p) { return std::string(p.param.name); });

// A character whose rest pose, scaled, reaches past the world's extent is refused at its element.
TEST(SceneRanges, ACharacterThatReachesPastTheWorldIsAnError) {
  const std::string far = "<skeleton name=\"far\" version=\"1\"><bone id=\"a\" start=\"0 0 0\" end=\"0 2000 0\"/></skeleton>";
  World w;
  Result<std::shared_ptr<const Rig>> rig = compile_skeleton_xml(far, "far.xml");
  ASSERT_TRUE(rig);
  CharacterDef def;
  def.body.scale = 1000.0;
  Result<int> c = w.add_character(rig.value(), def);
  ASSERT_FALSE(c);
  EXPECT_NE(c.errors().front().message.find("reaches 2000000 m"), std::string::npos) << c.errors().front().message;
  def.body.scale = 500.0;
  EXPECT_TRUE(w.add_character(rig.value(), def));
}

// A plane's normal is any nonzero finite vector, made unit however large or small its components
// (normalised naively, 1e308 overflows and 4.9e-324 underflows to a plane that does nothing).
TEST(SceneRanges, APlaneNormalOfAnyScaleIsMadeUnit) {
  for (const char* normal : {"1e308 1e308 0", "4.9e-324 0 0", "0 3 4"}) {
    Result<std::unique_ptr<Scene>> r = read(scene_with(std::string("<plane normal=\"") + normal + "\" offset=\"0\"/>"));
    ASSERT_TRUE(r) << normal << ":\n" << all(r.errors());
    ASSERT_EQ(r.value()->world.planes().size(), 1u);
    const Vec3 n = r.value()->world.planes()[0].normal;
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12) << normal;
  }
}

// The fastest accepted start is no runaway: a ball at half max_speed falling under the strongest
// accepted gravity (1000 m/s^2) stays under max_speed, unreported, over a second of steps.
TEST(ApiRanges, TheFastestAcceptedStartIsNoRunaway) {
  PhysicsSettings set;
  set.gravity = Vec3(0, -limits::kMaxGravity, 0);
  World w(set);
  BodyDef ball;
  ball.position = Vec3(0, 1e5, 0);
  ball.velocity = Vec3(0, -limits::max_start_speed(set.max_speed), 0);
  ASSERT_TRUE(w.add_body(ball));
  for (int i = 0; i < 240; ++i) {
    const Status s = w.step();
    ASSERT_TRUE(s) << "step " << i << ": " << all(s.errors());
  }
  const double speed = glm::length(w.projectile(0).velocity);
  EXPECT_GT(speed, limits::max_start_speed(set.max_speed) + 900.0);  // gravity did act
  EXPECT_LT(speed, set.max_speed);
}

// The library's entry points refuse what the readers refuse.
TEST(ApiRanges, WorldAndSkeletonRefuseOutOfRangeValues) {
  World w;
  BodyDef ball;
  ball.position = Vec3(0, 1, 0);
  EXPECT_TRUE(w.add_body(ball));
  for (double r : {1e-200, 9.99e-4, 1000.5, std::nan("")}) {
    BodyDef d = ball;
    d.radius = r;
    EXPECT_FALSE(w.add_body(d)) << "radius " << r;
  }
  for (double m : {4.9e-324, 9.99e-4, 1.1e6}) {
    BodyDef d = ball;
    d.mass = m;
    EXPECT_FALSE(w.add_body(d)) << "mass " << m;
  }
  BodyDef far = ball;
  far.position = Vec3(1e308, 0, 0);
  EXPECT_FALSE(w.add_body(far));
  BodyDef fast = ball;
  fast.velocity = Vec3(0, 0, limits::max_start_speed(w.settings().max_speed) * 1.001);
  EXPECT_FALSE(w.add_body(fast));
  fast.velocity = Vec3(0.0);
  fast.angular_velocity = Vec3(w.settings().max_spin * 1.001, 0, 0);
  EXPECT_FALSE(w.add_body(fast));

  Result<std::shared_ptr<const Rig>> arm = load_rig(test::models_dir() + "/arm.xml");
  ASSERT_TRUE(arm);
  CharacterDef def;
  def.body.translation = Vec3(1e308, 0, 0);
  EXPECT_FALSE(w.add_character(arm.value(), def));
  def.body.translation = Vec3(0, 1, 0);
  def.velocity = Vec3(limits::max_start_speed(w.settings().max_speed) * 1.001, 0, 0);
  EXPECT_FALSE(w.add_character(arm.value(), def));
  def.velocity = Vec3(0.0);
  Result<int> c = w.add_character(arm.value(), def);
  ASSERT_TRUE(c);
  EXPECT_TRUE(w.apply_impulse(c.value(), 1, Vec3(0, 0.5, 0), Vec3(0, 0, 1)));
  EXPECT_FALSE(w.apply_impulse(c.value(), 1, Vec3(0, 0.5, 0), Vec3(0, 0, 1.1e6)));
  EXPECT_FALSE(w.apply_impulse(c.value(), 1, Vec3(0, 2e6, 0), Vec3(0, 0, 1)));
  EXPECT_FALSE(w.set_tone(c.value(), 0.5, 1.1e6));
  EXPECT_TRUE(w.set_tone(c.value(), 0.5, 1e6));

  Skeleton sk(arm.value());
  BodyTransform body;
  for (double s : {9.99e-4, 1000.5, 0.0}) {
    body.scale = s;
    EXPECT_FALSE(sk.set_body_transform(body)) << "scale " << s;
  }
  body.scale = 1.0;
  body.translation = Vec3(0, 0, 1.1e9);
  EXPECT_FALSE(sk.set_body_transform(body));
  body.translation = Vec3(0, 0, -1e9);
  EXPECT_TRUE(sk.set_body_transform(body));
  for (const Ellipsoid& e : sk.muscles()) EXPECT_TRUE(std::isfinite(e.center.z));
}

// Each reader rejects what it would not use, at its place: the same mistakes in a skeleton, a
// clip and a scene.
struct Ignored {
  const char* name;
  std::string xml;
  int line;
  const char* message;
};
void PrintTo(const Ignored& c, std::ostream* os) { *os << c.name; }

class IgnoredTest : public ::testing::TestWithParam<Ignored> {};

Diagnostics errors_of_any(const std::string& xml) {
  if (xml.find("<scene") != std::string::npos) {
    Result<std::unique_ptr<Scene>> s = read(xml);
    return s ? Diagnostics{} : s.errors();
  }
  Result<CheckedXml> r = check_xml(xml, "t.xml", nullptr);
  return r ? Diagnostics{} : r.errors();
}

TEST_P(IgnoredTest, IsAnErrorAtItsPlace) {
  const Ignored& c = GetParam();
  const Diagnostics d = errors_of_any(c.xml);
  ASSERT_FALSE(d.empty()) << c.name << " was accepted";
  EXPECT_EQ(d.size(), 1u) << all(d);
  EXPECT_EQ(d.front().loc.line, c.line) << format(d.front());
  EXPECT_GT(d.front().loc.column, 0);
  EXPECT_TRUE(::testing::Matches(::testing::ContainsRegex(c.message))(d.front().message)) << format(d.front());
}

const std::string kSkel = "<skeleton name=\"s\" version=\"1\">\n<bone id=\"a\" start=\"0 0 0\" end=\"0 1 0\"/>\n</skeleton>";
const std::string kClip = "<animation name=\"c\">\n<track muscle=\"m\"><key time=\"0\" value=\"0\"/></track>\n</animation>";
const std::string kScene = "<scene name=\"s\">\n<gravity value=\"0 -9.81 0\"/>\n</scene>";

INSTANTIATE_TEST_SUITE_P(
    Readers, IgnoredTest,
    ::testing::Values(
        Ignored{"skeleton_second_root", kSkel + "\n<skeleton name=\"t\" version=\"1\"/>", 4, "a second root element <skeleton>"},
        Ignored{"clip_second_root", kClip + "\n<animation name=\"d\"/>", 4, "a second root element <animation>"},
        Ignored{"scene_second_root", kScene + "\n<scene name=\"t\"/>", 4, "a second root element <scene>"},
        Ignored{"skeleton_text_after_root", kSkel + "\ntrailing words", 4, "unexpected text outside the root element"},
        Ignored{"clip_text_after_root", kClip + "\ntrailing words", 4, "unexpected text outside the root element"},
        Ignored{"scene_text_after_root", kScene + "\ntrailing words", 4, "unexpected text outside the root element"},
        Ignored{"skeleton_child_of_a_leaf", "<skeleton name=\"s\" version=\"1\">\n<bone id=\"a\" start=\"0 0 0\" end=\"0 1 0\">\n<muscle id=\"m\"/></bone>\n</skeleton>", 3, "unknown element <muscle> in <bone>; it takes no child elements"},
        Ignored{"clip_child_of_a_leaf", "<animation name=\"c\">\n<track muscle=\"m\"><key time=\"0\" value=\"0\">\n<track muscle=\"n\"/></key></track>\n</animation>", 3, "unknown element <track> in <key>; it takes no child elements"},
        Ignored{"scene_character_in_a_box", "<scene name=\"s\">\n<box center=\"0 0 0\" half=\"1 1 1\">\n<character id=\"a\" model=\"arm.xml\"/></box>\n</scene>", 3, "unknown element <character> in <box>; it takes no child elements"},
        Ignored{"scene_child_of_gravity", "<scene name=\"s\">\n<gravity value=\"0 -1 0\">\n<ground/></gravity>\n</scene>", 3, "in <gravity>; it takes no child elements"},
        Ignored{"scene_child_of_ground", "<scene name=\"s\">\n<ground>\n<plane normal=\"0 1 0\"/></ground>\n</scene>", 3, "in <ground>"},
        Ignored{"scene_child_of_plane", "<scene name=\"s\">\n<plane normal=\"0 1 0\">\n<box/></plane>\n</scene>", 3, "in <plane>"},
        Ignored{"scene_child_of_sphere", "<scene name=\"s\">\n<sphere center=\"0 0 0\" radius=\"1\">\n<x/></sphere>\n</scene>", 3, "in <sphere>"},
        Ignored{"scene_child_of_projectile", "<scene name=\"s\">\n<projectile radius=\"0.1\" mass=\"1\" position=\"0 1 0\">\n<hit/></projectile>\n</scene>", 3, "in <projectile>"},
        Ignored{"scene_child_of_an_event", "<scene name=\"s\">\n<character id=\"a\" model=\"arm.xml\"/>\n<tone character=\"a\" value=\"0\">\n<mode/></tone>\n</scene>", 4, "in <tone>"},
        Ignored{"scene_child_of_a_character_contract", "<scene name=\"s\">\n<character id=\"a\" model=\"arm.xml\"><contract muscle=\"biceps\">\n<bone id=\"forearm\"/></contract></character>\n</scene>", 3, "in <contract>"},
        Ignored{"scene_child_of_a_character_bone", "<scene name=\"s\">\n<character id=\"a\" model=\"arm.xml\"><bone id=\"forearm\">\n<contract muscle=\"biceps\"/></bone></character>\n</scene>", 3, "in <bone>"},
        Ignored{"scene_second_gravity", kScene.substr(0, kScene.rfind('\n')) + "\n<gravity value=\"0 -1 0\"/>\n</scene>", 3, "a second <gravity> \\(the first is on line 2\\)"},
        Ignored{"scene_second_ground", "<scene name=\"s\">\n<ground height=\"1\"/>\n<ground height=\"2\"/>\n</scene>", 3, "a second <ground> \\(the first is on line 2\\)"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace sinew
