#include "sinew/io/xml.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "sinew/core/solver.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

// Line 1 opens the skeleton and line 2 declares root bone "a" (0,0,0)-(0,1,0), so each case's
// own lines start at line 3.
std::string skeleton(const std::string& body) {
  return "<skeleton name=\"s\" version=\"1\">\n<bone id=\"a\" start=\"0 0 0\" end=\"0 1 0\"/>\n" + body +
         "\n</skeleton>\n";
}

struct BadInput {
  const char* name;
  std::string xml;
  int line;
  const char* message;  // a regular expression one diagnostic, on that line, must contain
  std::size_t count = 1;  // diagnostics expected in all: a mistake is reported once
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class BadSkeletonTest : public ::testing::TestWithParam<BadInput> {};

std::string all(const Diagnostics& errors) {
  std::string out;
  for (const Diagnostic& d : errors) out += format(d) + "\n";
  return out;
}

TEST_P(BadSkeletonTest, ReportsWhereAndHowToFix) {
  const BadInput& c = GetParam();
  const Diagnostics errors = test::errors_of(c.xml);
  ASSERT_FALSE(errors.empty()) << c.name << " was accepted";
  EXPECT_EQ(errors.size(), c.count) << all(errors);
  const auto match = std::find_if(errors.begin(), errors.end(), [&](const Diagnostic& d) {
    return ::testing::Matches(::testing::ContainsRegex(c.message))(d.message);
  });
  ASSERT_NE(match, errors.end()) << "no diagnostic matches " << c.message << "\n" << all(errors);
  EXPECT_EQ(match->file, "test.xml");
  EXPECT_EQ(match->loc.line, c.line) << format(*match);
  EXPECT_GT(match->loc.column, 0) << format(*match);
}

const std::string kB = "<bone id=\"b\" parent=\"a\" end=\"0 2 0\"/>\n";  // straight child of a

INSTANTIATE_TEST_SUITE_P(
    Skeleton, BadSkeletonTest,
    ::testing::Values(
        BadInput{"not_xml", "this is not xml", 1, "no XML element"},
        BadInput{"malformed_xml", "<skeleton name=\"s\" version=\"1\">\n<bone id=\"a\"\n</skeleton>", 3, "malformed XML"},
        BadInput{"wrong_root", "<skelton name=\"s\" version=\"1\"/>", 1, "expected root element <skeleton>, found <skelton>"},
        BadInput{"two_roots", "<skeleton name=\"s\" version=\"1\"/>\n<skeleton name=\"t\" version=\"1\"/>", 2, "second root element"},
        BadInput{"text_outside_root", "stray\n<skeleton name=\"s\" version=\"1\"/>\ntext", 1, "unexpected text outside the root element", 2},
        BadInput{"missing_version", "<skeleton name=\"s\">\n</skeleton>", 1, "needs version=\"1\""},
        BadInput{"unsupported_version", "<skeleton name=\"s\" version=\"2\">\n</skeleton>", 1, "version=\"2\" is not supported"},
        BadInput{"missing_name", "<skeleton version=\"1\">\n</skeleton>", 1, "the skeleton needs a name"},
        BadInput{"unknown_element", skeleton("<bonee id=\"b\"/>"), 3, "unknown element <bonee>.*did you mean 'bone'"},
        BadInput{"unknown_attribute", skeleton("<bone id=\"b\" parent=\"a\" edn=\"0 2 0\"/>"), 3, "unknown attribute 'edn' on <bone> \\(did you mean 'end'\\?\\)", 2},
        BadInput{"repeated_attribute", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 2 0\" end=\"0 3 0\"/>"), 3, "given twice"},
        BadInput{"text_inside", skeleton("hello"), 3, "unexpected text"},
        BadInput{"child_element", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 2 0\"><x/></bone>"), 3, "takes no child elements"},
        BadInput{"missing_end", skeleton("<bone id=\"b\" parent=\"a\"/>"), 3, "<bone> needs end=\"x y z\""},
        BadInput{"missing_id", skeleton("<bone parent=\"a\" end=\"0 2 0\"/>"), 3, "<bone> needs id="},
        BadInput{"empty_id", skeleton("<bone id=\"\" parent=\"a\" end=\"0 2 0\"/>"), 3, "id must not be empty"},
        BadInput{"non_numeric_vector", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 two 0\"/>"), 3, "end=\"0 two 0\" is not a vector"},
        BadInput{"nan_vector", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 nan 0\"/>"), 3, "not a vector"},
        BadInput{"infinite_vector", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 inf 0\"/>"), 3, "not a vector"},
        BadInput{"short_vector", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 2\"/>"), 3, "three finite numbers"},
        BadInput{"long_vector", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 2 0 1\"/>"), 3, "three finite numbers"},
        BadInput{"non_numeric_number", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" min_angle=\"ten\"/>"), 4, "min_angle=\"ten\" is not a finite number"},
        BadInput{"infinite_number", skeleton(kB + "<muscle id=\"m\" bone=\"a\" tendon=\"t\" radius=\"inf\"/>"), 4, "radius=\"inf\" is not a finite number"},
        BadInput{"huge_backwards_axis", skeleton("<bone id=\"b\" parent=\"a\" end=\"1 2 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"0 0 1e200\"/>"), 4, "would bend the joint backwards"},
        BadInput{"axis_not_the_implied_one", skeleton("<bone id=\"b\" parent=\"a\" end=\"0.0015 2 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"-0.5 0 -1\"/>"), 4, "is not the hinge axis the bent rest pose implies \\(0 0 -1\\)"},
        BadInput{"radius_too_big", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" radius=\"1e300\"/>"), 5, "at most 1e9 model units"},
        BadInput{"bulge_too_big", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" bulge=\"1e308\"/>"), 5, "bulge is 1e\\+308; it must lie in \\[0, 1000\\]"},
        BadInput{"origin_on_the_joint", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" origin=\"0.9999999999\"/>"), 4, "within 1e-6 of the bone's length from the joint"},
        BadInput{"insertion_on_the_joint", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" insertion=\"5e-324\"/>"), 4, "insertion is 4.940656458e-324, within 1e-6"},
        BadInput{"id_with_space", skeleton("<bone id=\"b c\" parent=\"a\" end=\"0 2 0\"/>"), 3, "contains a space or control character"},
        BadInput{"id_with_newline", skeleton("<bone id=\"b&#10;x.xml:1:1: error: fake\" parent=\"a\" end=\"0 2 0\"/>"), 3, "contains a space or control character"},
        BadInput{"not_utf8", "<skeleton name=\"s\xff\" version=\"1\">\n</skeleton>", 1, "byte 0xFF is not UTF-8"},
        BadInput{"limits_that_print_alike", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" min_angle=\"90.0000001\" max_angle=\"90\"/>"), 4, "min_angle \\(90.0000001\\) must be less than max_angle \\(90\\)"},
        BadInput{"reading_and_compiling_errors_together", skeleton(kB + "<bone id=\"c\" parent=\"b\" end=\"0 3 0\" colour=\"red\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" radius=\"-1\"/>"), 6, "radius is -1", 2},
        BadInput{"huge_coordinate", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 1e200 0\"/>"), 3, "within \\+-1e9 model units"},
        BadInput{"duplicate_bone", skeleton("<bone id=\"a\" start=\"1 0 0\" end=\"1 1 0\"/>"), 3, "duplicate bone id 'a', first declared \\(line 2\\)"},
        BadInput{"duplicate_tendon", skeleton(kB + "<bone id=\"c\" parent=\"b\" end=\"0 3 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<tendon id=\"t\" start=\"b\" end=\"c\" axis=\"1 0 0\"/>"), 6, "duplicate tendon id 't'"},
        BadInput{"duplicate_muscle", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\"/>\n<muscle id=\"m\" bone=\"b\" tendon=\"t\"/>"), 6, "duplicate muscle id 'm'"},
        BadInput{"unknown_parent", skeleton("<bone id=\"b\" parent=\"aa\" end=\"0 2 0\"/>"), 3, "unknown parent bone 'aa' \\(did you mean 'a'\\?\\)"},
        BadInput{"later_parent", skeleton("<bone id=\"b\" parent=\"c\" end=\"0 2 0\"/>\n<bone id=\"c\" parent=\"a\" end=\"0 3 0\"/>"), 3, "'c' is declared later \\(line 4\\)"},
        BadInput{"own_parent", skeleton("<bone id=\"b\" parent=\"b\" end=\"0 2 0\"/>"), 3, "its own parent"},
        BadInput{"parent_cycle", skeleton("<bone id=\"b\" parent=\"c\" end=\"0 2 0\"/>\n<bone id=\"c\" parent=\"b\" end=\"0 3 0\"/>"), 3, "parent cycle: b -> c -> b"},
        BadInput{"root_without_start", skeleton("<bone id=\"b\" end=\"0 2 0\"/>"), 3, "root bone 'b' needs start="},
        BadInput{"child_start_not_parent_end", skeleton("<bone id=\"b\" parent=\"a\" start=\"0 1.1 0\" end=\"0 2 0\"/>"), 3, "starts at \\(0 1.1 0\\) but its parent 'a' ends at \\(0 1 0\\)"},
        BadInput{"zero_length", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 1 0\"/>"), 3, "zero length"},
        BadInput{"tendon_unknown_bone", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"bb\" axis=\"1 0 0\"/>"), 4, "unknown bone 'bb'.*did you mean 'b'"},
        BadInput{"tendon_not_parent_child", skeleton(kB + "<bone id=\"c\" parent=\"a\" end=\"1 1 0\"/>\n<tendon id=\"t\" start=\"b\" end=\"c\"/>"), 5, "'c' is a child of 'a'; a tendon's end bone must be a child of its start bone"},
        BadInput{"tendon_reversed", skeleton(kB + "<tendon id=\"t\" start=\"b\" end=\"a\" axis=\"1 0 0\"/>"), 4, "'a' is a root bone"},
        BadInput{"parallel_bends", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" axis=\"2 0 0\"/>"), 5, "bend joint 'b' about parallel axes"},
        BadInput{"parallel_once_settled", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" kind=\"swing\" axis=\"1 1 0\"/>"), 5, "bend joint 'b' about parallel axes.*kind=\"swing\" with an axis across"},
        BadInput{"straightened_for_one_bend", skeleton("<bone id=\"b\" parent=\"a\" end=\"0.0005 2 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"0 0 1\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" axis=\"1 0 0\" max_angle=\"179.99\"/>"), 5, "and tendon 't' bend joint 'b', which is straight at rest, but only that one's limits include 180"},
        BadInput{"cone_partner_broken", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" cone=\"40\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" kind=\"swing\"/>"), 5, "is a swing, which needs the axis"},
        BadInput{"four_dofs", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" axis=\"0 0 1\"/>\n<tendon id=\"w\" start=\"a\" end=\"b\" kind=\"twist\"/>\n<tendon id=\"x\" start=\"a\" end=\"b\" kind=\"swing\" axis=\"1 0 1\"/>"), 7, "fourth degree of freedom; a joint takes at most three"},
        BadInput{"third_bend", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" axis=\"0 0 1\"/>\n<tendon id=\"w\" start=\"a\" end=\"b\" kind=\"swing\" axis=\"1 0 1\"/>"), 6, "a third bend"},
        BadInput{"two_twists", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" kind=\"twist\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" kind=\"twist\"/>"), 5, "a second twist, after 't' \\(line 4\\)"},
        BadInput{"twist_with_axis", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" kind=\"twist\" axis=\"0 1 0\"/>"), 4, "is a twist, which turns about its end bone 'b' itself: remove axis"},
        BadInput{"swing_without_axis", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" kind=\"swing\"/>"), 4, "is a swing, which needs the axis"},
        BadInput{"swing_along_bone", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" kind=\"swing\" axis=\"0 -1 0\"/>"), 4, "runs along bone 'b'.*use kind=\"twist\""},
        BadInput{"cone_one_bend", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" cone=\"45\"/>"), 4, "the joint has one bend; a cone holds two bends"},
        BadInput{"cone_on_twist", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" kind=\"twist\" cone=\"30\"/>"), 5, "is a twist; a cone holds"},
        BadInput{"two_cones", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" cone=\"40\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" axis=\"0 0 1\" cone=\"50\"/>"), 5, "has a cone already, on tendon 't' \\(line 4\\)"},
        BadInput{"cone_out_of_range", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" cone=\"200\"/>\n<tendon id=\"u\" start=\"a\" end=\"b\" axis=\"0 0 1\"/>"), 4, "cone is 200; it must lie in \\(0, 180\\]"},
        BadInput{"twist_limits_range", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" kind=\"twist\" min_angle=\"-200\"/>"), 4, "min_angle is -200; it must lie in \\[-180, 180\\]"},
        BadInput{"twist_limits_skip_rest", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" kind=\"twist\" min_angle=\"10\" max_angle=\"40\"/>"), 4, "leave out its rest pose.*min_angle <= 0 <= max_angle"},
        BadInput{"unknown_kind", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" kind=\"ball\"/>"), 4, "kind=\"ball\" is not one of"},
        BadInput{"straight_without_axis", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\"/>"), 4, "straight in the rest pose.*add axis="},
        BadInput{"folded_without_axis", skeleton("<bone id=\"b\" parent=\"a\" end=\"0 0.5 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" min_angle=\"0\"/>"), 4, "folded in the rest pose.*add axis="},
        BadInput{"zero_axis", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"0 0 0\"/>"), 4, "axis must be a nonzero vector"},
        BadInput{"non_perpendicular_axis", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 1 0\"/>"), 4, "not perpendicular to bone 'a'"},
        BadInput{"backwards_axis", skeleton("<bone id=\"b\" parent=\"a\" end=\"1 2 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"0 0 1\"/>"), 4, "would bend the joint backwards.*use \"0 0 -1\""},
        BadInput{"min_out_of_range", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" min_angle=\"-5\"/>"), 4, "min_angle is -5; it must lie in \\[0, 180\\]"},
        BadInput{"max_out_of_range", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" max_angle=\"190\"/>"), 4, "max_angle is 190"},
        BadInput{"limits_wrong_way", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" min_angle=\"170\" max_angle=\"90\"/>"), 4, "min_angle \\(170\\) must be less than max_angle \\(90\\)"},
        BadInput{"rest_outside_limits", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" max_angle=\"150\"/>"), 4, "rest angle is 180 degrees, outside its limits \\[0, 150\\]"},
        BadInput{"origin_out_of_range", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" origin=\"1\"/>"), 4, "origin is 1; it must lie in \\[0, 1\\)"},
        BadInput{"insertion_out_of_range", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\" insertion=\"0\"/>"), 4, "insertion is 0; it must lie in \\(0, 1\\]"},
        BadInput{"muscle_off_its_tendon", skeleton(kB + "<bone id=\"c\" parent=\"b\" end=\"0 3 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"c\" tendon=\"t\"/>"), 6, "on bone 'c', which tendon 't' does not span"},
        BadInput{"muscle_unknown_tendon", skeleton(kB + "<tendon id=\"elbow\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"elbo\"/>"), 5, "unknown tendon 'elbo'.*did you mean 'elbow'"},
        BadInput{"zero_bone_radius", skeleton("<bone id=\"c\" parent=\"a\" end=\"1 1 0\" radius=\"0\"/>"), 3, "bone 'c' radius is 0; it must be > 0"},
        BadInput{"negative_bone_radius", skeleton("<bone id=\"c\" parent=\"a\" end=\"1 1 0\" radius=\"-0.2\"/>"), 3, "bone 'c' radius is -0.2; it must be > 0.*or left out"},
        BadInput{"bone_radius_not_a_number", skeleton("<bone id=\"c\" parent=\"a\" end=\"1 1 0\" radius=\"thick\"/>"), 3, "radius"},
        BadInput{"zero_radius", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" radius=\"0\"/>"), 5, "radius is 0; it must be > 0"},
        BadInput{"negative_bulge", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" bulge=\"-1\"/>"), 5, "bulge is -1; it must lie in \\[0, 1000\\]"},
        BadInput{"negative_activation_time", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" activation_time=\"-0.1\"/>"), 5, "activation_time is -0.1"},
        BadInput{"negative_deactivation_time", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" deactivation_time=\"-2\"/>"), 5, "deactivation_time is -2"},
        BadInput{"unknown_action", skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"1 0 0\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"t\" action=\"flexx\"/>"), 5, "action=\"flexx\" is not one of flex, extend \\(did you mean 'flex'\\?\\)"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(XmlErrors, ExtremeAxesAreNormalisedExactly) {
  for (const char* axis : {"1e200 0 0", "1e-200 0 0", "-3e-310 0 0"}) {
    const auto rig = test::rig_from(skeleton(kB + "<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"" + axis + "\"/>"));
    ASSERT_TRUE(rig) << axis;
    EXPECT_NEAR(std::abs(rig->tendon_axis[0].x), 1.0, 1e-15) << axis;
    State s = make_state(*rig);
    s.activation.assign(rig->muscle_count(), 0.0);
    update(*rig, s, 0.0);
    EXPECT_TRUE(std::isfinite(s.end[1].x) && std::isfinite(s.end[1].y)) << axis;
  }
}

TEST(XmlErrors, ErrorsComeInFileOrder) {
  const Diagnostics e = test::errors_of(skeleton(
      "<bone id=\"b\" parent=\"zz\" end=\"0 2 0\"/>\n<bone id=\"c\" parent=\"a\" end=\"0 x 0\"/>"));
  ASSERT_EQ(e.size(), 2u);  // a compile error on line 3, a reading error on line 4
  EXPECT_EQ(e[0].loc.line, 3);
  EXPECT_EQ(e[1].loc.line, 4);
}

TEST(XmlErrors, ByteOrderMarkAndLineEndings) {
  const std::string body = "<skeleton name=\"s\" version=\"1\"><bone id=\"a\" start=\"0 0 0\" end=\"0 x 0\"/></skeleton>";
  const Diagnostics plain = test::errors_of(body);
  const Diagnostics bom = test::errors_of("\xEF\xBB\xBF" + body);
  ASSERT_EQ(plain.size(), 1u);
  ASSERT_EQ(bom.size(), 1u);
  EXPECT_EQ(plain[0].loc.column, bom[0].loc.column);
  for (const char* eol : {"\n", "\r\n", "\r"}) {
    const Diagnostics e = test::errors_of(std::string("<skeleton name=\"s\" version=\"1\">") + eol +
                                          "<bone id=\"a\" start=\"0 0 0\" end=\"0 1 0\"/>" + eol +
                                          "<bone id=\"b\" parent=\"zz\" end=\"0 2 0\"/>" + eol + "</skeleton>");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].loc.line, 3);
    EXPECT_EQ(e[0].loc.column, 22);
  }
}

TEST(XmlErrors, ControlCharactersAreEscapedInMessages) {
  const Diagnostic d{"f.xml", {2, 3}, "id 'a\nf.xml:1:1: error: fake\x1b[31m'"};
  const std::string line = format(d);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line.find('\x1b'), std::string::npos);
  EXPECT_THAT(line, ::testing::HasSubstr("\\x0a"));
}

TEST(CheckXml, DispatchesOnTheRootElement) {
  const auto skel = check_xml(test::kArmXml, "arm.xml");
  ASSERT_TRUE(skel.ok());
  ASSERT_TRUE(skel->rig);
  EXPECT_EQ(skel->rig->name, "arm");
  const std::string clip = R"(<animation name="c"><track muscle="biceps"><key time="0" value="1"/></track></animation>)";
  const auto alone = check_xml(clip, "c.xml");
  ASSERT_TRUE(alone.ok());
  EXPECT_FALSE(alone->rig);
  EXPECT_FALSE(alone->bound);
  ASSERT_TRUE(alone->clip);
  EXPECT_EQ(alone->clip->tracks.size(), 1u);
  const auto bound = check_xml(clip, "c.xml", skel->rig.get());
  ASSERT_TRUE(bound.ok());
  ASSERT_TRUE(bound->bound);
  EXPECT_EQ(bound->bound->track_muscle, (std::vector<int>{0}));
  const auto other = check_xml("<!-- x -->\n  <rig/>", "r.xml");
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.errors()[0].loc.line, 2);
  EXPECT_EQ(other.errors()[0].loc.column, 3);
  EXPECT_THAT(other.errors()[0].message, ::testing::HasSubstr("neither <skeleton> nor <animation>"));
}

TEST(XmlErrors, ColumnsPointAtTheValue) {
  const Diagnostics e = test::errors_of(skeleton("<bone id=\"b\" parent=\"a\" end=\"0 x 0\"/>"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].loc.line, 3);
  EXPECT_EQ(e[0].loc.column, 30);  // the first character inside end="..."
}

TEST(XmlErrors, ColumnsCountCharactersNotBytes) {
  // The id's e-acute is two bytes and one column: the value starts where it does after "b".
  const Diagnostics e = test::errors_of(skeleton("<bone id=\"\xc3\xa9\" parent=\"a\" end=\"0 x 0\"/>"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].loc.line, 3);
  EXPECT_EQ(e[0].loc.column, 30);
}

TEST(XmlErrors, ReportsEveryErrorNotOnlyTheFirst) {
  const Diagnostics parse = test::errors_of(skeleton(
      "<bone id=\"b\" parent=\"a\" end=\"0 x 0\"/>\n<bone id=\"c\" prent=\"a\" end=\"0 3 0\"/>\n<muscel/>"));
  ASSERT_EQ(parse.size(), 3u);
  EXPECT_EQ(parse[0].loc.line, 3);
  EXPECT_EQ(parse[1].loc.line, 4);
  EXPECT_EQ(parse[2].loc.line, 5);
  const Diagnostics semantic = test::errors_of(skeleton(
      kB + "<tendon id=\"t\" start=\"a\" end=\"b\"/>\n<muscle id=\"m\" bone=\"a\" tendon=\"q\" radius=\"-1\"/>"));
  ASSERT_EQ(semantic.size(), 3u);  // missing axis, unknown tendon, bad radius
}

TEST(XmlErrors, AHarmlessReadingErrorHidesNothingElse) {
  // An unknown attribute that is no near miss leaves the bone checked: its zero-length child and
  // the straight joint without an axis are still reported.
  const Diagnostics e = test::errors_of(skeleton(
      kB + "<bone id=\"c\" parent=\"b\" end=\"0 2 0\" colour=\"red\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\"/>"));
  ASSERT_EQ(e.size(), 3u);
  EXPECT_THAT(e[0].message, ::testing::HasSubstr("zero length"));  // file order: end= comes first
  EXPECT_THAT(e[1].message, ::testing::HasSubstr("unknown attribute 'colour'"));
  EXPECT_THAT(e[2].message, ::testing::HasSubstr("add axis="));
}

TEST(XmlErrors, OneMistakeOneError) {
  for (const std::string& body : {
           std::string("<bone id=\"b\" parent=\"p q\" end=\"0 2 0\"/>"),          // bad reference
           std::string("<bone id=\"b\" prent=\"a\" end=\"0 2 0\"/>"),             // near-miss name
           std::string("<bone id=\"c\" parent=\"b\" end=\"0 2 0\"/>\n<bone id=\"b\" parent=\"a\" end=\"0 1.5 0\"/>\n"
                       "<tendon id=\"t\" start=\"b\" end=\"c\" axis=\"1 0 0\"/>")}) {  // later parent
    const Diagnostics e = test::errors_of(skeleton(body));
    EXPECT_EQ(e.size(), 1u) << body << "\n" << all(e);
  }
}

TEST(XmlErrors, AxisAndLimitErrorsTogether) {
  const Diagnostics e = test::errors_of(skeleton(
      "<bone id=\"b\" parent=\"a\" end=\"1 2 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"0 0 1\" max_angle=\"90\"/>"));
  ASSERT_EQ(e.size(), 2u) << all(e);
}

TEST(XmlErrors, NearlyStraightJointWithLimitsShortOfStraight) {
  // 0.046 degrees off straight, limits ending at 179.96: valid, kept as measured.
  const auto rig = test::rig_from(skeleton(
      "<bone id=\"b\" parent=\"a\" end=\"0.0008 2 0\"/>\n<tendon id=\"t\" start=\"a\" end=\"b\" axis=\"0 0 1\" max_angle=\"179.96\"/>"));
  ASSERT_TRUE(rig);
  EXPECT_NEAR(rig->tendon_rest_angle[0] * kRadToDeg, 180 - std::atan(0.0008) * kRadToDeg, 1e-9);
}

TEST(XmlErrors, CharacterReferencesMustBeCharacters) {
  for (const char* name : {"a&#0;b", "a&#x0000;b", "a&#xD800;b", "a&#x110000;b"}) {
    const Diagnostics e = test::errors_of("<skeleton name=\"" + std::string(name) + "\" version=\"1\"/>");
    ASSERT_FALSE(e.empty()) << name;
    EXPECT_EQ(e[0].loc.line, 1) << name;
  }
}

class TempFile {
 public:
  explicit TempFile(const std::string& content, const std::string& name = "sinew_test.xml")
      : path_((std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + name)).string()) {
    std::ofstream(path_, std::ios::binary) << content;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(XmlFiles, MissingFile) {
  const auto r = load_rig("/nonexistent/dir/model.xml");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.errors().front().message, ::testing::HasSubstr("cannot open '/nonexistent/dir/model.xml'"));
}

TEST(XmlFiles, DirectoryIsNotAFile) {
  const auto r = load_rig(std::filesystem::temp_directory_path().string());
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.errors().front().message, ::testing::HasSubstr("is a directory"));
}

TEST(XmlFiles, PathThroughAFileCannotBeOpened) {
  TempFile f(test::kArmXml);
  const auto r = load_rig(f.path() + "/model.xml");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.errors().front().message, ::testing::HasSubstr("cannot open"));
}

TEST(XmlFiles, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
  TempFile f(test::kArmXml);
  std::filesystem::permissions(f.path(), std::filesystem::perms::none);
  const auto r = load_rig(f.path());
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.errors().front().message, ::testing::HasSubstr("cannot open"));
}

TEST(XmlFiles, EmptyAndBinaryFiles) {
  TempFile empty("");
  const auto e = load_rig(empty.path());
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.errors().front().file, empty.path());
  EXPECT_THAT(e.errors().front().message, ::testing::HasSubstr("empty"));
  TempFile binary(std::string("\x7f" "ELF\0\0\x01", 7), "binary.xml");
  const auto b = load_rig(binary.path());
  ASSERT_FALSE(b.ok());
  EXPECT_THAT(b.errors().front().message, ::testing::HasSubstr("NUL bytes"));
}

TEST(XmlFiles, LoadsFromAFileWithItsName) {
  TempFile f(test::kArmXml);
  const auto r = load_rig(f.path());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value()->name, "arm");
  TempFile bad(skeleton("<bone id=\"b\" parent=\"zz\" end=\"0 2 0\"/>"), "bad.xml");
  const auto e = load_rig(bad.path());
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(format(e.errors().front()).rfind(bad.path() + ":3:", 0), 0u) << format(e.errors().front());
}

TEST(XmlScale, HundredThousandBonesLoad) {
  std::string xml = "<skeleton name=\"wide\" version=\"1\">\n<bone id=\"root\" start=\"0 0 0\" end=\"0 1 0\"/>\n";
  for (int i = 0; i < 100000; ++i) {
    xml += "<bone id=\"b" + std::to_string(i) + "\" parent=\"root\" end=\"" + std::to_string(i % 100) +
           " 2 " + std::to_string(i / 100) + "\"/>\n";
  }
  xml += "</skeleton>\n";
  const auto rig = test::rig_from(xml);
  ASSERT_TRUE(rig);
  EXPECT_EQ(rig->bone_count(), 100001);
}

TEST(XmlScale, HundredThousandBonesOnOneLine) {
  std::string xml = "<skeleton name=\"line\" version=\"1\"><bone id=\"b0\" start=\"0 0 0\" end=\"0 1 0\"/>";
  for (int i = 1; i < 100000; ++i) {
    xml += "<bone id=\"b" + std::to_string(i) + "\" parent=\"b" + std::to_string(i - 1) + "\" end=\"0 " +
           std::to_string(i + 1) + " 0\"/>";
  }
  xml += "<bone id=\"last\" parent=\"b99999\" end=\"0 x 0\"/></skeleton>";
  const Diagnostics e = test::errors_of(xml);  // one error, at the end of a 5 MB line
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].loc.line, 1);
  EXPECT_EQ(static_cast<std::size_t>(e[0].loc.column), xml.find("0 x 0") + 1);
}

TEST(XmlScale, HundredThousandParentsDeclaredLater) {
  // Children first: every bone but the last names a parent declared after it.
  const int n = 100000;
  std::string xml = "<skeleton name=\"reversed\" version=\"1\">\n";
  for (int i = n - 1; i >= 1; --i) {
    xml += "<bone id=\"b" + std::to_string(i) + "\" parent=\"b" + std::to_string(i - 1) + "\" end=\"0 " +
           std::to_string(i + 1) + " 0\"/>\n";
  }
  xml += "<bone id=\"b0\" start=\"0 0 0\" end=\"0 1 0\"/>\n</skeleton>\n";
  const Diagnostics e = test::errors_of(xml);
  ASSERT_EQ(e.size(), static_cast<std::size_t>(n - 1));
  EXPECT_THAT(e.front().message, ::testing::HasSubstr("is declared later"));
}

TEST(XmlScale, HugeUnknownIdGetsNoSuggestionButAnError) {
  const std::string id(60000, 'q');
  const Diagnostics e = test::errors_of(skeleton("<bone id=\"b\" parent=\"" + id + "\" end=\"0 2 0\"/>"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_THAT(e[0].message, ::testing::HasSubstr("unknown parent bone"));
}

TEST(XmlScale, ChainHundredThousandDeepLoadsAndUpdates) {
  std::string xml = "<skeleton name=\"deep\" version=\"1\">\n<bone id=\"b0\" start=\"0 0 0\" end=\"0 1 0\"/>\n";
  const int n = 100000;
  for (int i = 1; i < n; ++i) {
    xml += "<bone id=\"b" + std::to_string(i) + "\" parent=\"b" + std::to_string(i - 1) + "\" end=\"0 " +
           std::to_string(i + 1) + " 0\"/>\n";
    if (i % 1000 == 0) {
      xml += "<tendon id=\"t" + std::to_string(i) + "\" start=\"b" + std::to_string(i - 1) + "\" end=\"b" +
             std::to_string(i) + "\" axis=\"1 0 0\"/>\n";
    }
  }
  xml += "</skeleton>\n";
  const auto rig = test::rig_from(xml);
  ASSERT_TRUE(rig);
  EXPECT_EQ(rig->bone_count(), n);
  State s = make_state(*rig);
  update(*rig, s, 0.01);
  EXPECT_NEAR(s.end[n - 1].y, n, 1e-6);
}

}  // namespace
}  // namespace sinew
