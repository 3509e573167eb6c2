// The viewer's logic without a window: overrides, selection, recording, reload and scripts.
#include "session.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sinew/io/file.hpp"
#include "sinew/io/xml.hpp"
#include "test_util.hpp"

namespace sinew::viewer {
namespace {

namespace fs = std::filesystem;

// An arm whose muscles take time to contract and relax, so a recording must replay the
// activation history, not only the commands.
const char* kSlowArm = R"(<skeleton name="arm" version="1">
  <bone id="upper" start="0 0 0" end="0 -0.3 0"/>
  <bone id="fore" parent="upper" end="0 -0.5659 0.0469"/>
  <bone id="hand" parent="fore" end="0 -0.65 0.08"/>
  <tendon id="elbow" start="upper" end="fore" min_angle="35"/>
  <tendon id="wrist" start="fore" end="hand" min_angle="100"/>
  <muscle id="biceps" bone="upper" tendon="elbow" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="triceps" bone="upper" tendon="elbow" action="extend" radius="0.045"/>
  <muscle id="flexor" bone="fore" tendon="wrist" activation_time="0.05"/>
</skeleton>
)";

const char* kCurl = R"(<animation name="curl" loop="false">
  <track muscle="biceps"><key time="0" value="0"/><key time="1" value="1"/></track>
</animation>
)";

using test::TempDir;

// Writes a file so that its stamp surely differs from the last write's (size or time).
void rewrite(const std::string& path, const std::string& text) {
  const auto before = fs::last_write_time(path);
  std::ofstream(path) << text;
  fs::last_write_time(path, before + std::chrono::seconds(1));
}

std::unique_ptr<Session> open_or_fail(const std::string& model, const std::string& clip = "") {
  Result<std::unique_ptr<Session>> s = Session::open(model, clip);
  if (!s) {
    ADD_FAILURE() << format(s.errors().front());
    return nullptr;
  }
  return std::move(s.value());
}

TEST(ViewerSession, SlidersOverrideTheClipUntilReleased) {
  TempDir dir("sinew_viewer_override");
  auto s = open_or_fail(dir.write("arm.xml", kSlowArm), dir.write("curl.xml", kCurl));
  ASSERT_TRUE(s);
  const int biceps = s->rig().muscle_index.find("biceps");
  s->step(0.5);
  EXPECT_DOUBLE_EQ(s->skeleton().state().command[biceps], 0.5);  // the clip's value at 0.5 s
  s->set_command(biceps, 0.1);
  s->step(0.25);
  EXPECT_DOUBLE_EQ(s->skeleton().state().command[biceps], 0.1);
  s->release(biceps);
  s->step(0.125);
  EXPECT_DOUBLE_EQ(s->skeleton().state().command[biceps], 0.875);
  // Paused, play time stands but a slider still moves the muscle.
  s->playing = false;
  s->set_command(biceps, 0.3);
  s->step(0.5);
  EXPECT_DOUBLE_EQ(s->time(), 0.875);
  EXPECT_DOUBLE_EQ(s->skeleton().state().command[biceps], 0.3);
  s->relax_all();
  s->step(0.1);
  EXPECT_DOUBLE_EQ(s->skeleton().state().command[biceps], 0.875);  // back to the clip
}

TEST(ViewerSession, PlayHeadStopsOrWrapsAtTheEnd) {
  TempDir dir("sinew_viewer_loop");
  auto s = open_or_fail(dir.write("arm.xml", kSlowArm), dir.write("curl.xml", kCurl));
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->loop);  // the clip's own setting
  s->speed = 2.0;
  s->step(0.4);
  EXPECT_DOUBLE_EQ(s->time(), 0.8);
  s->step(0.4);  // would pass the 1 s end
  EXPECT_DOUBLE_EQ(s->time(), 1.0);
  EXPECT_FALSE(s->playing);
  s->loop = true;
  s->playing = true;
  s->seek(0.9);
  s->step(0.1);  // 0.9 + 0.2 wraps to 0.1
  EXPECT_NEAR(s->time(), 0.1, 1e-12);
  s->seek(7);
  EXPECT_DOUBLE_EQ(s->time(), 1.0);  // clamped to the clip
}

// Record slider motion, save it as XML, load it back and play it on a fresh skeleton: the same
// motion, frame by frame.
TEST(ViewerSession, RecordingPlaysBackTheSameMotion) {
  TempDir dir("sinew_viewer_record");
  const std::string model = dir.write("arm.xml", kSlowArm);
  auto s = open_or_fail(model);
  ASSERT_TRUE(s);
  const int biceps = s->rig().muscle_index.find("biceps"), flexor = s->rig().muscle_index.find("flexor");
  s->start_recording();
  std::vector<double> dts;
  std::vector<std::vector<Vec3>> ends;
  for (int i = 0; i < 150; ++i) {
    if (i == 5) s->set_command(biceps, 1.0);                  // a key held down
    if (i > 20 && i < 60) s->set_command(flexor, (i - 20) / 40.0);  // a slider dragged
    if (i == 85) s->set_command(flexor, 0.9);                 // a jump at an empty frame (i % 17 == 0)
    if (i == 70) s->release(biceps);                          // the key let go
    if (i == 100) s->relax_all();
    const double dt = i % 3 == 0 ? 1.0 / 50 : i % 17 == 0 ? 0.0 : 1.0 / 70;  // uneven frames, some empty
    s->step(dt);
    dts.push_back(dt);
    ends.emplace_back(s->skeleton().state().end);
  }
  const std::string out = (dir.path / "take.xml").string();
  ASSERT_TRUE(s->save_recording(out));
  EXPECT_FALSE(s->recorder.active());
  // It validates, as `sinew validate` would check it.
  Result<std::string> text = read_text_file(out);
  ASSERT_TRUE(text);
  Result<CheckedXml> checked = check_xml(text.value(), out, &s->rig());
  ASSERT_TRUE(checked) << format(checked.errors().front());
  ASSERT_TRUE(checked.value().bound);
  EXPECT_EQ(checked.value().bound->track_count(), 2);  // the triceps was never commanded
  // And it plays back the same motion.
  Result<std::shared_ptr<const Rig>> rig = load_rig(model);
  ASSERT_TRUE(rig);
  Skeleton replay(rig.value());
  ASSERT_TRUE(replay.play(checked.value().bound));
  for (std::size_t i = 0; i < dts.size(); ++i) {
    replay.update(dts[i]);
    for (int b = 0; b < replay.rig().bone_count(); ++b) {
      ASSERT_LT(glm::length(replay.state().end[b] - ends[i][b]), 1e-9) << "frame " << i << " bone " << b;
    }
  }
  // Fewer keys than frames: a held command or a steady ramp needs only its ends.
  std::size_t keys = 0;
  for (const auto& t : checked.value().clip->tracks) keys += t.keys.size();
  EXPECT_LT(keys, 60u);
}

// A looping clip's play head stays on the clip, so the timeline and stopping agree with it.
TEST(ViewerSession, LoopingClipsKeepThePlayHeadOnTheClip) {
  TempDir dir("sinew_viewer_looping");
  std::string looping = kCurl;
  looping.replace(looping.find("loop=\"false\""), 12, "loop=\"true\"");
  auto s = open_or_fail(dir.write("arm.xml", kSlowArm), dir.write("curl.xml", looping));
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->loop);
  for (int i = 0; i < 5; ++i) s->step(0.3);  // 1.5 s of a 1 s clip
  EXPECT_NEAR(s->time(), 0.5, 1e-12);
  s->loop = false;
  s->step(0.3);
  EXPECT_NEAR(s->time(), 0.8, 1e-12);  // plays on to the end, not stopping at once
  EXPECT_TRUE(s->playing);
  s->step(0.3);
  EXPECT_DOUBLE_EQ(s->time(), 1.0);
  EXPECT_FALSE(s->playing);
}

TEST(ViewerSession, AFailedSaveKeepsTheRecording) {
  TempDir dir("sinew_viewer_failed_save");
  auto s = open_or_fail(dir.write("arm.xml", kSlowArm));
  ASSERT_TRUE(s);
  s->start_recording();
  s->set_command(0, 1.0);
  s->step(0.1);
  EXPECT_FALSE(s->save_recording((dir.path / "no" / "such" / "take.xml").string()));
  EXPECT_TRUE(s->recorder.active());
  ASSERT_TRUE(s->save_recording((dir.path / "take.xml").string()));
  EXPECT_FALSE(s->recorder.active());
  EXPECT_FALSE(s->save_recording((dir.path / "again.xml").string()));  // nothing left to save
}

TEST(ViewerSession, AReloadThatChangesTheMusclesStopsTheTakeForSaving) {
  TempDir dir("sinew_viewer_reload_take");
  const std::string model = dir.write("arm.xml", kSlowArm);
  auto s = open_or_fail(model);
  ASSERT_TRUE(s);
  s->start_recording();
  s->set_command(s->rig().muscle_index.find("flexor"), 0.7);
  s->step(0.2);
  std::string renamed = kSlowArm;
  renamed.replace(renamed.find("id=\"flexor\""), 11, "id=\"wrist_flexor\"");
  rewrite(model, renamed);
  EXPECT_TRUE(s->poll_files());
  EXPECT_FALSE(s->recorder.active());
  EXPECT_FALSE(s->notice().empty());
  const std::string out = (dir.path / "take.xml").string();
  ASSERT_TRUE(s->save_recording(out));
  Result<std::string> text = read_text_file(out);
  ASSERT_TRUE(text);
  EXPECT_NE(text.value().find("muscle=\"flexor\""), std::string::npos);  // named as it was recorded
}

TEST(ViewerSession, ClickingPicksTheMuscleUnderTheCursor) {
  auto s = open_or_fail(test::models_dir() + "/arm.xml");
  ASSERT_TRUE(s);
  const DrawList& list = s->draw_list();
  const OrbitCamera cam = frame(list.bounds, 1.0, 0, 0);  // from the front (+z)
  // The middle of the upper arm, projected: straight ahead of a camera that looks at it.
  const int biceps = s->rig().muscle_index.find("biceps");
  const Vec3 centre = list.muscles[biceps].shape.center;
  OrbitCamera at = cam;
  at.target = centre;
  EXPECT_EQ(pick_muscle(list, at.ray(0, 0, 1.0)), biceps);  // the flexor is in front
  at.yaw = 180;  // from behind
  EXPECT_EQ(pick_muscle(list, at.ray(0, 0, 1.0)), s->rig().muscle_index.find("triceps"));
  EXPECT_EQ(pick_muscle(list, cam.ray(0.95, 0.95, 1.0)), -1);  // a corner: nothing
}

TEST(ViewerSession, HotReloadKeepsTheLastGoodRigAndReportsErrors) {
  TempDir dir("sinew_viewer_reload");
  const std::string model = dir.write("arm.xml", kSlowArm);
  auto s = open_or_fail(model, dir.write("curl.xml", kCurl));
  ASSERT_TRUE(s);
  const int triceps = s->rig().muscle_index.find("triceps");
  s->set_command(triceps, 0.4);
  s->selected = triceps;
  s->step(0.5);
  EXPECT_FALSE(s->poll_files());  // nothing changed

  // A fatter biceps: reloaded, with the held triceps, the selection and the play head kept.
  std::string edited = kSlowArm;
  edited.replace(edited.find("deactivation_time=\"0.15\""), 24, "deactivation_time=\"0.15\" radius=\"0.09\"");
  rewrite(model, edited);
  EXPECT_TRUE(s->poll_files());
  EXPECT_TRUE(s->errors().empty());
  EXPECT_DOUBLE_EQ(s->rig().muscle_radius[s->rig().muscle_index.find("biceps")], 0.09);
  EXPECT_TRUE(s->skeleton().overridden(s->rig().muscle_index.find("triceps")));
  EXPECT_EQ(s->selected, s->rig().muscle_index.find("triceps"));
  EXPECT_DOUBLE_EQ(s->time(), 0.5);

  // A broken file: errors with their line, and the last good rig runs on.
  std::string broken = edited;
  broken.replace(broken.find("min_angle=\"100\""), 15, "min_angle=\"abc\"");
  rewrite(model, broken);
  EXPECT_FALSE(s->poll_files());
  ASSERT_FALSE(s->errors().empty());
  EXPECT_EQ(s->errors().front().loc.line, 6);
  EXPECT_NE(format(s->errors().front()).find("arm.xml:6:"), std::string::npos) << format(s->errors().front());
  s->step(0.1);
  EXPECT_DOUBLE_EQ(s->rig().muscle_radius[s->rig().muscle_index.find("biceps")], 0.09);

  // Half-written XML (an editor mid-save) is just another broken file.
  rewrite(model, std::string(kSlowArm).substr(0, 200));
  EXPECT_FALSE(s->poll_files());
  EXPECT_FALSE(s->errors().empty());

  // A clip that names a muscle the model lacks is reported too; fixing both recovers.
  rewrite(dir.path.string() + "/curl.xml", std::string(kCurl).replace(std::string(kCurl).find("biceps"), 6, "bicep"));
  rewrite(model, kSlowArm);
  EXPECT_FALSE(s->poll_files());
  EXPECT_NE(format(s->errors().front()).find("did you mean 'biceps'"), std::string::npos) << format(s->errors().front());
  rewrite(dir.path.string() + "/curl.xml", kCurl);
  EXPECT_TRUE(s->poll_files());
  EXPECT_TRUE(s->errors().empty());
  EXPECT_DOUBLE_EQ(s->rig().muscle_radius[s->rig().muscle_index.find("biceps")], 0.05);
}

// Physics in the viewer: the same character becomes a ragdoll without a pop, goes limp and
// falls, is hit by a thrown ball, and a dragged limb follows the spring.
TEST(ViewerPhysics, SwitchingOnKeepsThePose) {
  auto s = open_or_fail(test::models_dir() + "/human.xml");
  ASSERT_TRUE(s);
  s->step(1.0 / 60);
  const std::vector<Vec3> before = s->skeleton().state().end;
  ASSERT_TRUE(s->set_physics(true));
  ASSERT_TRUE(s->physics());
  const std::span<const BoneSegment> bones = s->world()->bones(0);
  for (std::size_t b = 0; b < before.size(); ++b) EXPECT_LT(glm::length(bones[b].end - before[b]), 1e-9) << b;
  // Alive, it stands for a second; limp, it crumples to the ground.
  for (int i = 0; i < 60; ++i) s->step(1.0 / 60);
  const int head = s->rig().bone_index.find("head");
  ASSERT_GE(head, 0);
  const double standing = s->world()->bones(0)[head].end.y;
  EXPECT_GT(standing, 1.4);
  ASSERT_TRUE(s->set_tone(0.0, 0.2));
  for (int i = 0; i < 180; ++i) s->step(1.0 / 60);
  EXPECT_LT(s->world()->bones(0)[head].end.y, 0.6 * standing);
  // Off again: animated from where it lies, not back at the start.
  const Vec3 root = s->world()->bones(0)[0].start;
  ASSERT_TRUE(s->set_physics(false));
  EXPECT_FALSE(s->physics());
  const Vec3 placed = s->skeleton().body_transform().point(s->skeleton().state().start[0]);
  EXPECT_LT(glm::length(placed - root), 1e-6);
}

// A muscle still catching up on its command when physics comes on: the ragdoll starts from the
// pose shown, not from where the muscle would settle.
TEST(ViewerPhysics, SwitchingOnMidContractionKeepsThePose) {
  auto s = open_or_fail(test::models_dir() + "/human.xml");
  ASSERT_TRUE(s);
  const int biceps = s->rig().muscle_index.find("biceps_l");
  ASSERT_GE(biceps, 0);
  ASSERT_GT(s->rig().muscle_activation_time[biceps], 0.0);
  s->set_command(biceps, 1.0);
  s->step(1.0 / 60);  // a sixtieth of a second into a 0.06 s rise
  const double a = s->skeleton().state().activation[biceps];
  ASSERT_GT(a, 0.05);
  ASSERT_LT(a, 0.9);
  const std::vector<Vec3> before = s->skeleton().state().end;
  ASSERT_TRUE(s->set_physics(true));
  const std::span<const BoneSegment> bones = s->world()->bones(0);
  for (std::size_t b = 0; b < before.size(); ++b) EXPECT_LT(glm::length(bones[b].end - before[b]), 1e-9) << b;
}

TEST(ViewerPhysics, AThrownBallFliesAndAGrabbedLimbFollows) {
  auto s = open_or_fail(test::models_dir() + "/human.xml");
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->throw_ball({Vec3(0, 1, 5), Vec3(0, 0, -1)}));  // not in physics mode
  ASSERT_TRUE(s->set_physics(true));
  ASSERT_TRUE(s->throw_ball({Vec3(0, 1.2, 4), Vec3(0, 0, -1)}, 12.0, 3.0));
  ASSERT_EQ(s->world()->projectile_count(), 1);
  s->step(0.1);
  EXPECT_LT(s->world()->projectile(0).position.z, 3.0);  // it flew toward the body
  // Grab the left forearm from the front and pull it up and forward.
  const int fore = s->rig().bone_index.find("forearm_l");
  ASSERT_GE(fore, 0);
  const Vec3 mid = 0.5 * (s->world()->bones(0)[fore].start + s->world()->bones(0)[fore].end);
  ASSERT_EQ(s->grab({mid + Vec3(0, 0, 3), Vec3(0, 0, -1)}), fore);
  const Vec3 target = s->grab_point() + Vec3(0, 0.3, 0.3);
  s->drag_to(target);
  const double start = glm::length(target - s->grab_point());
  for (int i = 0; i < 30; ++i) s->step(1.0 / 60);
  EXPECT_LT(glm::length(target - s->grab_point()), 0.5 * start);
  s->let_go();
  EXPECT_EQ(s->grabbed(), -1);
  EXPECT_EQ(s->grab({Vec3(5, 5, 5), Vec3(1, 0, 0)}), -1);  // pointing away: nothing
}

TEST(ViewerScript, ParsesStepsInFrameOrder) {
  Result<std::vector<ScriptStep>> steps = parse_script(
      "# warm up\n"
      "10 contract biceps 0.5\n"
      "2 select biceps   # first\n"
      "\n"
      "30 screenshot out.png\n"
      "30 quit\n", "s.txt");
  ASSERT_TRUE(steps) << format(steps.errors().front());
  ASSERT_EQ(steps.value().size(), 4u);
  EXPECT_EQ(steps.value()[0].action, ScriptStep::Action::select);
  EXPECT_EQ(steps.value()[0].muscle, "biceps");
  EXPECT_EQ(steps.value()[1].frame, 10);
  EXPECT_EQ(steps.value()[1].action, ScriptStep::Action::contract);
  EXPECT_EQ(steps.value()[1].muscle, "biceps");
  EXPECT_EQ(steps.value()[1].value, 0.5);
  EXPECT_EQ(steps.value()[1].loc.line, 2);
  EXPECT_EQ(steps.value()[1].loc.column, 4);
  EXPECT_EQ(steps.value()[2].file, "out.png");
  EXPECT_EQ(steps.value()[3].action, ScriptStep::Action::quit);  // same frame: file order
}

// Every action with its arguments read into their types.
TEST(ViewerScript, ArgumentsAreTyped) {
  Result<std::vector<ScriptStep>> steps = parse_script(
      "0 contract biceps\n1 seek 1.25\n2 speed 0.5\n3 tone 0\n4 loop off\n5 physics on\n"
      "6 click 480 270.5\n7 throw -3 1e2\n8 save take.xml\n9 relax\n", "s.txt");
  ASSERT_TRUE(steps) << format(steps.errors().front());
  const std::vector<ScriptStep>& s = steps.value();
  ASSERT_EQ(s.size(), 10u);
  EXPECT_EQ(s[0].value, 1.0);  // contract's default command
  EXPECT_EQ(s[1].action, ScriptStep::Action::seek);
  EXPECT_EQ(s[1].value, 1.25);
  EXPECT_EQ(s[2].value, 0.5);
  EXPECT_EQ(s[3].value, 0.0);
  EXPECT_FALSE(s[4].on);
  EXPECT_TRUE(s[5].on);
  EXPECT_EQ(s[6].action, ScriptStep::Action::click);
  EXPECT_EQ(s[6].x, 480.0);
  EXPECT_EQ(s[6].y, 270.5);
  EXPECT_EQ(s[7].action, ScriptStep::Action::throw_ball);
  EXPECT_STREQ(script_action_name(s[7].action), "throw");
  EXPECT_EQ(s[7].x, -3.0);
  EXPECT_EQ(s[7].y, 100.0);
  EXPECT_EQ(s[8].file, "take.xml");
  EXPECT_EQ(s[9].action, ScriptStep::Action::relax);
}

TEST(ViewerScript, EveryMistakeIsReportedWithItsPlace) {
  Result<std::vector<ScriptStep>> steps = parse_script(
      "x contract biceps\n"
      "5 contrct biceps\n"
      "6 seek soon\n"
      "7 release\n"
      "8 loop maybe\n"
      "-1 play\n"
      "9\n", "s.txt");
  ASSERT_FALSE(steps);
  const Diagnostics& e = steps.errors();
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(format(e[0]), "s.txt:1:1: error: 'x' is not a frame number; a step is FRAME ACTION [ARGS], as '10 contract biceps 1'");
  EXPECT_NE(format(e[1]).find("s.txt:2:3: error: unknown action 'contrct' (did you mean 'contract'?)"), std::string::npos) << format(e[1]);
  EXPECT_EQ(format(e[2]), "s.txt:3:8: error: 'soon' is not a number; seek takes a play time in seconds, as '10 seek 1.5'");
  EXPECT_EQ(format(e[3]), "s.txt:4:3: error: 'release' takes 1 argument, not 0; write it as '10 release biceps'");
  EXPECT_EQ(format(e[4]), "s.txt:5:8: error: loop takes on or off, not 'maybe'");
  EXPECT_EQ(e[5].loc.line, 6);
  EXPECT_EQ(e[6].loc.line, 7);
}

// A bad number is an error at its own column, never a 0 that runs.
TEST(ViewerScript, BadNumbersAreErrorsAtTheirPlace) {
  Result<std::vector<ScriptStep>> steps = parse_script(
      "1 contract biceps lots\n"
      "2 contract biceps 2\n"
      "3 speed 0\n"
      "4 tone 1.5\n"
      "5 click 10 y\n"
      "6 throw nan 3\n"
      "7 seek 1,5\n", "s.txt");
  ASSERT_FALSE(steps);
  const Diagnostics& e = steps.errors();
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(format(e[0]), "s.txt:1:19: error: 'lots' is not a number; contract takes a command in [0, 1], as '10 contract biceps 0.5'");
  EXPECT_EQ(format(e[1]), "s.txt:2:19: error: contract takes a command in [0, 1], not 2");
  EXPECT_EQ(format(e[2]), "s.txt:3:9: error: speed takes a play speed in [0.05, 8], not 0");
  EXPECT_EQ(format(e[3]), "s.txt:4:8: error: tone takes a tone in [0, 1], not 1.5");
  EXPECT_EQ(format(e[4]), "s.txt:5:12: error: 'y' is not a number; click takes a pixel's X Y from the window's top left, as '10 click 640 360'");
  EXPECT_EQ(format(e[5]), "s.txt:6:9: error: 'nan' is not a number; throw takes a pixel's X Y from the window's top left, as '10 throw 640 360'");
  EXPECT_EQ(format(e[6]), "s.txt:7:8: error: '1,5' is not a number; seek takes a play time in seconds, as '10 seek 1.5'");
}

TEST(ViewerScript, UnknownStepsAndMissingArgumentsSayHowToWriteThem) {
  Result<std::vector<ScriptStep>> steps = parse_script(
      "1 jump\n"
      "2 click 100\n"
      "3 save\n"
      "4 play now\n"
      "5 contract\n", "s.txt");
  ASSERT_FALSE(steps);
  const Diagnostics& e = steps.errors();
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(format(e[0]), "s.txt:1:3: error: unknown action 'jump'; the actions are contract, release, relax, select, "
                          "click, play, pause, seek, speed, loop, record, save, physics, tone, throw, screenshot, quit");
  EXPECT_EQ(format(e[1]), "s.txt:2:3: error: 'click' takes 2 arguments, not 1; write it as '10 click 640 360'");
  EXPECT_EQ(format(e[2]), "s.txt:3:3: error: 'save' takes 1 argument, not 0; write it as '10 save take.xml'");
  EXPECT_EQ(format(e[3]), "s.txt:4:3: error: 'play' takes 0 arguments, not 1; write it as '10 play'");
  EXPECT_EQ(format(e[4]), "s.txt:5:3: error: 'contract' takes 1 or 2 arguments, not 0; write it as '10 contract biceps 0.5'");
}

// A step the session refuses for its own state (a save with nothing recorded) is an error at
// the step's line and column, as the parser's are.
TEST(ViewerScript, ASessionsRefusalIsPlacedAtItsStep) {
  auto s = open_or_fail(test::models_dir() + "/arm.xml");
  ASSERT_TRUE(s);
  Result<std::vector<ScriptStep>> steps = parse_script("0 play\n3   save take.xml\n", "s.txt");
  ASSERT_TRUE(steps);
  ASSERT_TRUE(s->apply(steps.value()[0]));
  const Status st = s->apply(steps.value()[1]);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.errors().front().loc.line, 2);
  EXPECT_EQ(st.errors().front().loc.column, 5);
  EXPECT_NE(st.errors().front().message.find("nothing is being recorded"), std::string::npos);
}

TEST(ViewerScript, SessionStepsCheckTheirMuscles) {
  auto s = open_or_fail(test::models_dir() + "/arm.xml");
  ASSERT_TRUE(s);
  Result<std::vector<ScriptStep>> steps = parse_script("0 contract bicep 1\n2 contract biceps\n", "s.txt");
  ASSERT_TRUE(steps);
  const Status a = s->apply(steps.value()[0]);
  ASSERT_FALSE(a);
  EXPECT_NE(a.errors().front().message.find("did you mean 'biceps'"), std::string::npos);
  // A step made in code skips the parser: its value is checked when it runs.
  ScriptStep too_much;
  too_much.action = ScriptStep::Action::contract;
  too_much.muscle = "biceps";
  too_much.value = 2.0;
  too_much.loc = {1, 3};
  const Status b = s->apply(too_much);
  ASSERT_FALSE(b);
  EXPECT_EQ(b.errors().front().message, "contract takes a command in [0, 1], not 2");
  EXPECT_EQ(b.errors().front().loc.column, 3);
  EXPECT_TRUE(s->apply(steps.value()[1]));
  s->step(1.0 / 60);
  EXPECT_DOUBLE_EQ(s->skeleton().state().command[s->rig().muscle_index.find("biceps")], 1.0);
}

// A good script runs through apply() as before: a clip paused, sought, sped up, a muscle held
// and given back, a recording saved.
TEST(ViewerScript, AGoodScriptRunsItsSteps) {
  TempDir dir("sinew_viewer_script_run");
  auto s = open_or_fail(dir.write("arm.xml", kSlowArm), dir.write("curl.xml", kCurl));
  ASSERT_TRUE(s);
  const std::string take = (dir.path / "take.xml").string();
  Result<std::vector<ScriptStep>> steps = parse_script(
      "0 record\n0 pause\n0 seek 0.25\n1 contract triceps 0.4\n1 select triceps\n2 speed 2\n2 play\n"
      "3 loop on\n4 release triceps\n5 tone 0.5\n6 save " + take + "\n", "s.txt");
  ASSERT_TRUE(steps) << format(steps.errors().front());
  const int triceps = s->rig().muscle_index.find("triceps");
  std::size_t next = 0;
  for (long long frame = 0; frame < 8; ++frame) {
    for (; next < steps.value().size() && steps.value()[next].frame <= frame; ++next) {
      ASSERT_TRUE(s->apply(steps.value()[next])) << next;
    }
    if (frame == 0) {
      EXPECT_FALSE(s->playing);
      EXPECT_DOUBLE_EQ(s->time(), 0.25);
      EXPECT_TRUE(s->recorder.active());
    }
    if (frame == 1) {
      EXPECT_EQ(s->selected, triceps);
      EXPECT_TRUE(s->skeleton().overridden(triceps));
    }
    if (frame == 3) {
      EXPECT_TRUE(s->playing);
      EXPECT_DOUBLE_EQ(s->speed, 2.0);
      EXPECT_TRUE(s->loop);
    }
    if (frame == 4) {
      EXPECT_FALSE(s->skeleton().overridden(triceps));
    }
    if (frame == 5) {
      EXPECT_DOUBLE_EQ(s->tone(), 0.5);
    }
    s->step(0.1);
  }
  EXPECT_FALSE(s->recorder.active());
  Result<std::string> text = read_text_file(take);
  ASSERT_TRUE(text);
  EXPECT_NE(text.value().find("muscle=\"triceps\""), std::string::npos);
  // The window's steps are not the session's to run.
  Result<std::vector<ScriptStep>> window = parse_script("0 click 1 2\n", "s.txt");
  ASSERT_TRUE(window);
  const Status st = s->apply(window.value()[0]);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.errors().front().message, "'click' needs the window");
}

// A shoulder with a bend, a swing and a twist held in a cone, as the panel shows it.
const char* kBallShoulder = R"(<skeleton name="shoulder" version="1">
  <bone id="clavicle" start="0 1.4 0" end="0.2 1.4 0"/>
  <bone id="upper" parent="clavicle" end="0.2 1.1 0"/>
  <tendon id="abduction" start="clavicle" end="upper" min_angle="20" max_angle="180" cone="60"/>
  <tendon id="flexion" start="clavicle" end="upper" kind="swing" axis="1 0 0" min_angle="-60" max_angle="170"/>
  <tendon id="rotation" start="clavicle" end="upper" kind="twist" min_angle="-80" max_angle="80"/>
  <muscle id="latissimus" bone="upper" tendon="abduction"/>
  <muscle id="pectoralis" bone="upper" tendon="flexion"/>
  <muscle id="subscapularis" bone="upper" tendon="rotation"/>
</skeleton>
)";

TEST(ViewerSession, SelectedJointShowsEachDegreeOfFreedomAndItsCone) {
  TempDir dir("sinew_viewer_joint");
  auto s = open_or_fail(dir.write("shoulder.xml", kBallShoulder));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->selected_joint().bone, -1);  // nothing selected
  const BodyTransform body{Vec3(1, 0, -2), axis_angle(Vec3(0, 1, 0), 0.6), 2.0};
  ASSERT_TRUE(s->set_body(body).ok());
  const Rig& rig = s->rig();
  s->selected = rig.muscle_index.find("pectoralis");
  s->set_command(rig.muscle_index.find("latissimus"), 1.0);  // the bend alone: 70 deg, past the cone
  s->set_command(rig.muscle_index.find("pectoralis"), 0.3);  // the swing: 51 deg asked
  s->set_command(rig.muscle_index.find("subscapularis"), 0.5);  // the twist: 40 deg
  s->step(1.0 / 60);
  const JointView j = s->selected_joint();
  const State& st = s->skeleton().state();
  ASSERT_EQ(j.bone, rig.bone_index.find("upper"));
  EXPECT_EQ(j.parent, rig.bone_index.find("clavicle"));
  ASSERT_EQ(j.dofs.size(), 3u);
  const DofKind kinds[] = {DofKind::bend, DofKind::swing, DofKind::twist};
  const char* ids[] = {"abduction", "flexion", "rotation"};
  for (int k = 0; k < 3; ++k) {
    const DofView& d = j.dofs[k];
    EXPECT_EQ(d.kind, kinds[k]);
    EXPECT_EQ(rig.tendon_id[d.tendon], ids[k]);
    EXPECT_NEAR(d.angle, joint_angle(rig, st, d.tendon) * kRadToDeg, 1e-12);
    EXPECT_NEAR(d.min, rig.tendon_min_angle[d.tendon] * kRadToDeg, 1e-12);
    EXPECT_NEAR(d.max, rig.tendon_max_angle[d.tendon] * kRadToDeg, 1e-12);
    EXPECT_NEAR(glm::length(d.axis), 1.0, 1e-12);
  }
  EXPECT_NEAR(j.dofs[0].min, 20.0, 1e-12);
  EXPECT_NEAR(j.dofs[2].max, 80.0, 1e-12);
  // The bend's axis is carried by the body only (the clavicle does not turn): (0 0 -1) turned.
  EXPECT_LT(glm::length(j.dofs[0].axis - body.rotation * Vec3(0, 0, -1)), 1e-12);
  // The twist's axis is the arm's own direction now, in the world.
  const Vec3 arm = glm::normalize(s->skeleton().bones()[j.bone].end - s->skeleton().bones()[j.bone].start);
  EXPECT_LT(glm::length(j.dofs[2].axis - arm), 1e-12);
  // The cone held the two swings on its edge.
  ASSERT_TRUE(j.cone.has_value());
  EXPECT_NEAR(*j.cone, 60.0, 1e-12);
  EXPECT_NEAR(j.swing, 60.0, 1e-9);
  EXPECT_LT(glm::length(j.apex - s->skeleton().bones()[j.bone].start), 1e-12);
  // Each outline point is where forward kinematics puts the bone's end with the two swings at
  // that point of the cone's edge.
  ASSERT_EQ(j.cone_outline.size(), static_cast<std::size_t>(kConeOutlinePoints));
  const double cone = 60.0 * kDegToRad;
  for (int k = 0; k < kConeOutlinePoints; k += 5) {
    State edge = st;
    const double phi = 2 * kPi * k / kConeOutlinePoints;
    edge.flexion[j.dofs[0].tendon] = cone * std::cos(phi);
    edge.flexion[j.dofs[1].tendon] = cone * std::sin(phi);
    edge.flexion[j.dofs[2].tendon] = 0.0;
    update_bones(rig, edge);
    EXPECT_LT(glm::length(j.cone_outline[k] - body.point(edge.end[j.bone])), 1e-12) << k;
    EXPECT_NEAR(glm::length(j.cone_outline[k] - j.apex), 2.0 * 0.3, 1e-12);
  }
  // Drawn as the loop's 48 edges and 8 spokes from the joint.
  std::vector<DrawSegment> lines;
  cone_guides(j, lines);
  EXPECT_EQ(lines.size(), static_cast<std::size_t>(kConeOutlinePoints + 8));
  // A hinge has one degree of freedom and no cone, so nothing to draw.
  auto arm_session = open_or_fail(dir.write("arm.xml", kSlowArm));
  ASSERT_TRUE(arm_session);
  arm_session->selected = 0;
  const JointView hinge = arm_session->selected_joint();
  ASSERT_EQ(hinge.dofs.size(), 1u);
  EXPECT_FALSE(hinge.cone.has_value());
  cone_guides(hinge, lines);
  EXPECT_TRUE(lines.empty());
}

}  // namespace
}  // namespace sinew::viewer
