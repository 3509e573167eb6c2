// The XML writers: what they write reads back into the same description and compiles into the
// same rig and clip, for every bundled file and for awkward values.
#include "sinew/io/xml_write.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "sinew/io/file.hpp"
#include "sinew/io/xml.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

std::string read_file(const std::string& path) {
  Result<std::string> text = read_text_file(path);
  EXPECT_TRUE(text) << path;
  return text ? text.value() : std::string();
}

// The description read_skeleton_xml() fills in, or its reading errors.
Result<SkeletonDesc> read_desc(const std::string& text, const std::string& source) {
  Diagnostics errors;
  std::optional<SkeletonDesc> desc = read_skeleton_xml(text, source, errors);
  if (!errors.empty()) return errors;
  return std::move(*desc);
}

// Exact equality of values (not source positions).
void expect_same(const SkeletonDesc& a, const SkeletonDesc& b) {
  EXPECT_EQ(a.name.value, b.name.value);
  ASSERT_EQ(a.bones.size(), b.bones.size());
  for (std::size_t i = 0; i < a.bones.size(); ++i) {
    EXPECT_EQ(a.bones[i].id.value, b.bones[i].id.value);
    EXPECT_EQ(a.bones[i].parent.value, b.bones[i].parent.value);
    EXPECT_EQ(a.bones[i].start.value, b.bones[i].start.value) << a.bones[i].id.value;
    EXPECT_EQ(a.bones[i].end.value, b.bones[i].end.value) << a.bones[i].id.value;
    EXPECT_EQ(a.bones[i].radius.value, b.bones[i].radius.value) << a.bones[i].id.value;
  }
  ASSERT_EQ(a.tendons.size(), b.tendons.size());
  for (std::size_t i = 0; i < a.tendons.size(); ++i) {
    const TendonDesc &x = a.tendons[i], &y = b.tendons[i];
    EXPECT_EQ(x.id.value, y.id.value);
    EXPECT_EQ(x.start.value, y.start.value);
    EXPECT_EQ(x.end.value, y.end.value);
    EXPECT_EQ(x.axis.value, y.axis.value) << x.id.value;
    EXPECT_EQ(x.min_angle.value, y.min_angle.value);
    EXPECT_EQ(x.max_angle.value, y.max_angle.value);
    EXPECT_EQ(x.origin.value, y.origin.value);
    EXPECT_EQ(x.insertion.value, y.insertion.value);
  }
  ASSERT_EQ(a.muscles.size(), b.muscles.size());
  for (std::size_t i = 0; i < a.muscles.size(); ++i) {
    const MuscleDesc &x = a.muscles[i], &y = b.muscles[i];
    EXPECT_EQ(x.id.value, y.id.value);
    EXPECT_EQ(x.bone.value, y.bone.value);
    EXPECT_EQ(x.tendon.value, y.tendon.value);
    EXPECT_EQ(x.action.value, y.action.value);
    EXPECT_EQ(x.radius.value, y.radius.value);
    EXPECT_EQ(x.bulge.value, y.bulge.value);
    EXPECT_EQ(x.activation_time.value, y.activation_time.value);
    EXPECT_EQ(x.deactivation_time.value, y.deactivation_time.value);
  }
}

void expect_same(const ClipDesc& a, const ClipDesc& b) {
  EXPECT_EQ(a.name.value, b.name.value);
  EXPECT_EQ(a.duration.value, b.duration.value);
  EXPECT_EQ(a.loop.value, b.loop.value);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].muscle.value, b.tracks[i].muscle.value);
    EXPECT_EQ(a.tracks[i].interpolation.value, b.tracks[i].interpolation.value);
    ASSERT_EQ(a.tracks[i].keys.size(), b.tracks[i].keys.size());
    for (std::size_t k = 0; k < a.tracks[i].keys.size(); ++k) {
      EXPECT_EQ(a.tracks[i].keys[k].time.value, b.tracks[i].keys[k].time.value);
      EXPECT_EQ(a.tracks[i].keys[k].value.value, b.tracks[i].keys[k].value.value);
    }
  }
}

TEST(XmlWrite, EveryBundledSkeletonRoundTrips) {
  for (const std::string& path : test::bundled_models()) {
    Result<SkeletonDesc> a = read_desc(read_file(path), path);
    ASSERT_TRUE(a) << path;
    const std::string xml = write_skeleton_xml(a.value());
    Result<SkeletonDesc> b = read_desc(xml, "written.xml");
    ASSERT_TRUE(b) << format(b.errors().front()) << "\n" << xml;
    expect_same(a.value(), b.value());
    EXPECT_EQ(write_skeleton_xml(b.value()), xml);  // a fixed point
    // And it compiles into the same rig.
    const auto ra = test::rig_from(read_file(path)), rb = test::rig_from(xml);
    ASSERT_TRUE(ra && rb);
    EXPECT_EQ(ra->bone_rest_end, rb->bone_rest_end);
    EXPECT_EQ(ra->tendon_axis, rb->tendon_axis);
    EXPECT_EQ(ra->muscle_radius, rb->muscle_radius);
  }
}

TEST(XmlWrite, EveryBundledClipRoundTrips) {
  for (const std::string& path : test::bundled_clips()) {
    Result<ClipDesc> a = parse_clip_xml(read_file(path), path);
    ASSERT_TRUE(a) << path;
    const std::string xml = write_clip_xml(a.value());
    Result<ClipDesc> b = parse_clip_xml(xml, "written.xml");
    ASSERT_TRUE(b) << format(b.errors().front()) << "\n" << xml;
    expect_same(a.value(), b.value());
  }
}

TEST(XmlWrite, AwkwardValuesComeBackExactly) {
  SkeletonDesc s;
  s.name.value = "odd & \"quoted\" <name>";
  BoneDesc root;
  root.id.value = "a";
  root.start.value = Vec3(1.0 / 3, -0.0, 1e-300);
  root.end.value = Vec3(std::nextafter(1.0, 2.0), 123456789.125, -2.5e-7);
  root.radius.value = 0.1 + 0.2;  // a bone's capsule radius, given
  BoneDesc child;
  child.id.value = "b";
  child.parent.value = "a";
  child.end.value = Vec3(0.1 + 0.2, 7, std::numeric_limits<double>::denorm_min());
  s.bones = {root, child};
  TendonDesc t;
  t.id.value = "ab";
  t.start.value = "a";
  t.end.value = "b";
  t.axis.value = Vec3(0, 0, 1);
  t.min_angle.value = 12.345678901234567;
  s.tendons = {t};
  MuscleDesc m;
  m.id.value = "m";
  m.bone.value = "a";
  m.tendon.value = "ab";
  m.action.value = MuscleAction::extend;
  m.radius.value = 0.07000000000000001;
  s.muscles = {m};
  Result<SkeletonDesc> back = read_desc(write_skeleton_xml(s), "odd.xml");
  ASSERT_TRUE(back) << format(back.errors().front());
  expect_same(s, back.value());

  ClipDesc c;
  c.name.value = "r&d";
  c.duration.value = 2.0 / 3;
  c.loop.value = true;
  TrackDesc track;
  track.muscle.value = "m";
  track.interpolation.value = Interpolation::smooth;
  for (int i = 0; i < 5; ++i) {
    KeyDesc k;
    k.time.value = i / 7.0;
    k.value.value = std::sqrt(i / 5.0);
    track.keys.push_back(k);
  }
  c.tracks = {track};
  Result<ClipDesc> cb = parse_clip_xml(write_clip_xml(c), "odd.xml");
  ASSERT_TRUE(cb) << format(cb.errors().front());
  expect_same(c, cb.value());
}

}  // namespace
}  // namespace sinew
