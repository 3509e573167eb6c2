#include "sinew/core/clip.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace sinew {
namespace {

std::shared_ptr<const Clip> clip_from(const std::string& xml, const Rig& rig) {
  Result<std::shared_ptr<const Clip>> clip = compile_clip_xml(xml, "clip.xml", rig);
  if (!clip) {
    ADD_FAILURE() << format(clip.errors().front());
    return nullptr;
  }
  return clip.value();
}

Diagnostics clip_errors(const std::string& xml, const Rig& rig) {
  Result<std::shared_ptr<const Clip>> clip = compile_clip_xml(xml, "clip.xml", rig);
  return clip ? Diagnostics{} : clip.errors();
}

class ClipTest : public ::testing::Test {
 protected:
  std::shared_ptr<const Rig> rig = test::rig_from(test::kArmXml);
};

TEST_F(ClipTest, LinearByDefaultHeldOutside) {
  const auto clip = clip_from(R"(<animation name="c">
    <track muscle="biceps"><key time="1" value="0.2"/><key time="3" value="1"/></track>
  </animation>)", *rig);
  ASSERT_TRUE(clip);
  EXPECT_DOUBLE_EQ(clip->duration, 3.0);
  EXPECT_DOUBLE_EQ(sample_track(*clip, 0, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(sample_track(*clip, 0, 2.0), 0.6);
  EXPECT_DOUBLE_EQ(sample_track(*clip, 0, 2.5), 0.8);
  EXPECT_DOUBLE_EQ(sample_track(*clip, 0, 9.0), 1.0);
}

TEST_F(ClipTest, StepHoldsAndSmoothIsSmoothstep) {
  const auto clip = clip_from(R"(<animation name="c" duration="4">
    <track muscle="biceps" interpolation="step"><key time="0" value="0"/><key time="2" value="1"/></track>
    <track muscle="triceps" interpolation="smooth"><key time="0" value="0"/><key time="2" value="1"/></track>
  </animation>)", *rig);
  ASSERT_TRUE(clip);
  EXPECT_DOUBLE_EQ(clip->duration, 4.0);
  EXPECT_DOUBLE_EQ(sample_track(*clip, 0, 1.999), 0.0);
  EXPECT_DOUBLE_EQ(sample_track(*clip, 0, 2.0), 1.0);
  for (double t : {0.25, 0.5, 1.0, 1.5}) {
    const double u = t / 2;
    EXPECT_NEAR(sample_track(*clip, 1, t), u * u * (3 - 2 * u), 1e-15);
  }
  EXPECT_DOUBLE_EQ(sample_track(*clip, 1, 1.0), 0.5);
}

TEST_F(ClipTest, LoopWrapsModuloDuration) {
  const auto clip = clip_from(R"(<animation name="c" loop="true">
    <track muscle="biceps"><key time="0" value="0"/><key time="2" value="1"/></track>
  </animation>)", *rig);
  ASSERT_TRUE(clip);
  std::vector<double> cmd(2, -1.0);
  sample_clip(*clip, 5.0, cmd);  // 5 mod 2 = 1
  EXPECT_DOUBLE_EQ(cmd[0], 0.5);
  EXPECT_DOUBLE_EQ(cmd[1], -1.0);  // untracked muscles are left alone
  EXPECT_DOUBLE_EQ(clip_time(*clip, 4.0), 0.0);
}

TEST_F(ClipTest, NonLoopingClipHoldsItsLastValue) {
  const auto clip = clip_from(R"(<animation name="c" loop="false">
    <track muscle="biceps"><key time="0" value="0"/><key time="2" value="1"/></track>
  </animation>)", *rig);
  ASSERT_TRUE(clip);
  std::vector<double> cmd(2, 0.0);
  sample_clip(*clip, 5.0, cmd);
  EXPECT_DOUBLE_EQ(cmd[0], 1.0);
}

struct BadClip {
  const char* name;
  const char* xml;
  int line;
  const char* message;  // a regular expression
};

void PrintTo(const BadClip& c, std::ostream* os) { *os << c.name; }

class BadClipTest : public ::testing::TestWithParam<BadClip> {};

TEST_P(BadClipTest, ReportsWhereAndHowToFix) {
  const auto rig = test::rig_from(test::kArmXml);
  const BadClip& c = GetParam();
  const Diagnostics errors = clip_errors(c.xml, *rig);
  ASSERT_FALSE(errors.empty()) << c.name;
  EXPECT_EQ(errors.front().loc.line, c.line) << format(errors.front());
  EXPECT_GT(errors.front().loc.column, 0) << format(errors.front());
  EXPECT_THAT(errors.front().message, ::testing::ContainsRegex(c.message)) << format(errors.front());
}

INSTANTIATE_TEST_SUITE_P(
    Clip, BadClipTest,
    ::testing::Values(
        BadClip{"keys_out_of_order", R"(<animation name="c">
<track muscle="biceps"><key time="1" value="0"/>
<key time="0.5" value="1"/></track></animation>)", 3, "not after the previous key.*increasing time"},
        BadClip{"equal_key_times", R"(<animation name="c">
<track muscle="biceps"><key time="1" value="0"/><key time="1" value="1"/></track></animation>)", 2, "increasing time"},
        BadClip{"value_above_one", R"(<animation name="c">
<track muscle="biceps">
  <key time="0" value="1.5"/></track></animation>)", 3, "1.5.*must lie in \\[0, 1\\]"},
        BadClip{"value_negative", R"(<animation name="c">
<track muscle="biceps"><key time="0" value="-0.1"/></track></animation>)", 2, "-0.1.*\\[0, 1\\]"},
        BadClip{"unknown_muscle", R"(<animation name="c">
<track muscle="bicep"><key time="0" value="0"/></track></animation>)", 2, "no muscle 'bicep'.*did you mean 'biceps'"},
        BadClip{"no_keys", R"(<animation name="c">
<track muscle="biceps"/></animation>)", 2, "no keys"},
        BadClip{"negative_time", R"(<animation name="c">
<track muscle="biceps"><key time="-1" value="0"/></track></animation>)", 2, "key time is -1; it must lie in \\[0, 1000000\\] s"},
        BadClip{"duration_before_last_key", R"(<animation name="c" duration="1">
<track muscle="biceps"><key time="0" value="0"/><key time="2" value="1"/></track></animation>)", 1, "before the last key"},
        BadClip{"bad_loop", R"(<animation name="c" loop="yes">
</animation>)", 1, "loop=\"yes\" is not one of true, false"},
        BadClip{"bad_interpolation", R"(<animation name="c">
<track muscle="biceps" interpolation="smoth"><key time="0" value="0"/></track></animation>)", 2, "did you mean 'smooth'"},
        BadClip{"two_tracks_one_muscle", R"(<animation name="c">
<track muscle="biceps"><key time="0" value="0"/></track>
<track muscle="biceps"><key time="0" value="0"/></track></animation>)", 3, "already has a track"},
        BadClip{"unknown_element", R"(<animation name="c">
<trak muscle="biceps"/></animation>)", 2, "unknown element <trak>.*did you mean 'track'"},
        BadClip{"missing_value", R"(<animation name="c">
<track muscle="biceps"><key time="0"/></track></animation>)", 2, "<key> needs value="},
        BadClip{"nan_time", R"(<animation name="c">
<track muscle="biceps"><key time="nan" value="0"/></track></animation>)", 2, "not a finite number"},
        BadClip{"wrong_root", R"(<skeleton name="c" version="1"/>)", 1, "expected root element <animation>"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace sinew
