// What the viewer does, without a window: the skeleton and its clip, the play head, muscle
// overrides from sliders and keys, selection, recording into a clip, hot reload of the files,
// and scripted input. apps/viewer/viewer.cpp puts a GLFW window and a Dear ImGui panel on it;
// tests drive it directly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/core/clip.hpp"
#include "sinew/core/description.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/draw.hpp"
#include "sinew/physics/world.hpp"
#include "sinew/core/skeleton.hpp"
#include "joint_view.hpp"

namespace sinew::viewer {

// Enough of a file's identity to tell that it changed on disk.
struct FileStamp {
  bool exists = false;
  std::filesystem::file_time_type time{};
  std::uintmax_t size = 0;
  bool operator==(const FileStamp&) const = default;
};
FileStamp stamp(const std::string& path);

// Captures the commands a skeleton runs with, frame by frame, into a clip that replays them.
class Recorder {
 public:
  bool active() const { return active_; }
  double duration() const { return time_; }
  // Starts a recording with the commands the state holds now, at time 0.
  void start(const State& state);
  // Adds the commands of the update that just ran for dt seconds of muscle time.
  void add(double dt, const State& state);
  // The clip so far: a linear track for every muscle that was ever commanded, keys only where
  // the command's slope changes, so it plays back the same commands at the same times.
  ClipDesc take(const Rig& rig, const std::string& name) const;
  void stop();

 private:
  bool active_ = false;
  double time_ = 0.0;
  int muscles_ = 0;
  std::vector<double> times_;     // (frames) seconds from the start
  std::vector<double> commands_;  // (frames x muscles)
};

// One line of a viewer script, read into its action and typed arguments (as scene events are):
// at frame N (counting from 0), do the action. parse_script() checks every value; steps made in
// code are checked again by Session::apply().
struct ScriptStep {
  enum class Action {
    contract, release, relax, select, click, play, pause, seek, speed, loop, record, save,
    screenshot, quit, physics, tone, throw_ball,
  };
  long long frame = 0;
  Action action = Action::play;
  std::string muscle;       // contract, release, select: the muscle's ID
  std::string file;         // save, screenshot: where to write
  double value = 0.0;       // contract: command in [0, 1] (default 1); seek: play time, s;
                            // speed: play s per s, in [0.05, 8]; tone: in [0, 1]
  double x = 0.0, y = 0.0;  // click, throw: window pixel, from the top left
  bool on = false;          // loop, physics
  SourceLoc loc;            // of the action word
};

// The word a script writes for action ("throw" for throw_ball).
const char* script_action_name(ScriptStep::Action action);

inline constexpr const char* kScriptHelp =
    "Viewer script: one step a line, FRAME ACTION [ARGS], frames counted from 0, '#' comments.\n"
    "  contract MUSCLE [C]  hold a muscle at command C (default 1) over any clip\n"
    "  release MUSCLE       give it back to the clip    relax   release every muscle\n"
    "  select MUSCLE        select it                   click X Y   pick what is under pixel X Y\n"
    "  play | pause         the clip                    seek T      move the play head to T s\n"
    "  speed S              play speed, in [0.05, 8]    loop on|off\n"
    "  record               start recording             save FILE.xml   stop and save the recording\n"
    "  physics on|off       ragdoll physics             tone T      1 alive .. 0 limp, fades in 0.5 s\n"
    "  throw X Y            a ball from the eye through pixel X Y\n"
    "  screenshot FILE.png  save the window's picture   quit        close the viewer\n"
    "Every step is checked before the window opens: a mistake is an error at its line and column.";

// Reads a script into typed steps, ordered by frame (ties in file order); every mistake (a bad
// frame, an unknown action, a missing or extra argument, a value that is not a number or out
// of its range) is reported at its line and column, with how to write it.
Result<std::vector<ScriptStep>> parse_script(std::string_view text, const std::string& source);

class Session {
 public:
  // Loads the model and, when clip is not empty, the clip, and starts playing it.
  static Result<std::unique_ptr<Session>> open(const std::string& model, const std::string& clip);

  const Skeleton& skeleton() const { return skeleton_; }
  const Rig& rig() const { return skeleton_.rig(); }
  const Clip* clip() const { return clip_.get(); }
  const std::string& model_path() const { return model_path_; }
  const std::string& clip_path() const { return clip_path_; }
  const DrawList& draw_list() const { return list_; }

  // The play head. While paused the muscles still follow their commands.
  bool playing = true;
  double speed = 1.0;  // play seconds per wall-clock second
  bool loop = true;    // wrap at the clip's end (else stop there), whatever the clip says
  double time() const { return skeleton_.time(); }
  void seek(double t);

  // Advances one frame of dt wall-clock seconds: the play head, the update, the recording. A
  // frame of dt <= 0 does nothing.
  void step(double dt);

  // Slider and key control of a muscle: holds it at command c over the clip until released.
  void set_command(int muscle, double c);
  void release(int muscle);
  void relax_all();  // releases every muscle: back to the clip, or relaxed without one
  int selected = -1;  // a muscle index, or -1
  // The selected muscle's joint: its degrees of freedom and cone, in the pose shown (the
  // ragdoll's while physics is on); bone -1 when nothing is selected.
  JointView selected_joint() const;

  Status set_body(const BodyTransform& body);

  // Opens another clip for the current model (and plays it from 0).
  Status open_clip(const std::string& path);

  // Reloads the model and clip when either file changed on disk since the last look; a broken
  // file leaves the last good rig running and its errors in errors(). True when it reloaded.
  bool poll_files();
  const Diagnostics& errors() const { return errors_; }

  Recorder recorder;
  void start_recording() {
    pending_take_.reset();
    recorder.start(skeleton_.state());
  }
  // Writes the recording to path as an animation XML file, atomically, and stops it; on failure
  // it keeps recording, so it can be saved elsewhere. A take cut short by a reload that changed
  // the muscles is saved the same way.
  Status save_recording(const std::string& path, const std::string& name = "recording");
  const std::string& notice() const { return notice_; }  // what the last reload did to a recording

  // Physics (the ragdoll of include/sinew/physics/world.hpp): the same character in a world with
  // gravity and a ground, its muscles pulling toward what the sliders and the clip command (a
  // blended ragdoll). Switching on keeps the pose (no pop); switching off carries on animated
  // from where the body lies. The world runs at its fixed 240 Hz step, in step()'s time.
  Status set_physics(bool on);
  bool physics() const { return world_ != nullptr; }
  const World* world() const { return world_.get(); }
  // Tone: 1 alive, 0 limp; fades over seconds.
  Status set_tone(double value, double seconds = 0.5);
  double tone() const { return world_ ? world_->tone(0) : tone_; }
  // Throws a ball along ray (from the eye), speed m/s: a projectile of the world.
  Status throw_ball(const OrbitCamera::Ray& ray, double ball_speed = 12.0, double mass = 3.0);
  // Drag a limb with a spring (MuJoCo's perturbation): grab the bone under the ray, then move
  // the point it was grabbed at toward target each step until let go. grab() returns the bone.
  int grab(const OrbitCamera::Ray& ray);
  void drag_to(const Vec3& target) { drag_target_ = target; }
  void let_go() { grab_bone_ = -1; }
  int grabbed() const { return grab_bone_; }
  Vec3 grab_point() const;  // world point of the grabbed bone held by the spring

  // Runs a session-level script step (everything but click, throw, screenshot and quit, which
  // need the window): an error at the step when its muscle is unknown or its value out of range.
  Status apply(const ScriptStep& step);

 private:
  Session(Skeleton skeleton, std::shared_ptr<const Clip> clip) : skeleton_(std::move(skeleton)), clip_(std::move(clip)) {}
  void refresh();
  Status reload();

  Skeleton skeleton_;
  std::shared_ptr<const Clip> clip_;
  std::string model_path_, clip_path_;
  FileStamp model_stamp_, clip_stamp_;
  Diagnostics errors_;
  DrawList list_;
  std::optional<ClipDesc> pending_take_;  // a recording stopped by a reload, not yet saved
  std::string notice_;
  std::unique_ptr<World> world_;          // while physics is on: character 0 is this skeleton
  double physics_lag_ = 0.0;              // s of step() time not yet stepped by the world
  double tone_ = 1.0;
  int grab_bone_ = -1;
  Vec3 grab_local_{0.0};                  // grab point in the bone's frame, from its centre
  Vec3 drag_target_{0.0};
  void step_world(double dt);
  void pull_grab(double h);  // the grab's spring, one physics step of h seconds
};

}  // namespace sinew::viewer
