// The paper's Skeleton: the one forward-facing class. It owns one character's state over a
// shared rig, takes muscle commands by ID, plays a clip and updates in the paper's order.
// Loading one from XML is the IO edge's job: load_skeleton() and parse_skeleton() in xml.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/core/clip.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/solver.hpp"

namespace sinew {

class Skeleton {
 public:
  explicit Skeleton(std::shared_ptr<const Rig> rig);

  const Rig& rig() const { return *rig_; }
  const std::shared_ptr<const Rig>& shared_rig() const { return rig_; }

  // Sets a muscle's contraction command c in [0, 1]; it holds over any clip until released.
  Status contract(std::string_view muscle, double c = 1.0);
  Status contract(int muscle, double c = 1.0);
  // Gives the muscle back to the clip (or relaxes it when no clip plays).
  Status release(std::string_view muscle);
  void release(int muscle);
  void release_all();
  // Sets a muscle's activation as it stands now (in [0, 1]); from there it follows its command
  // at the next update, as if it had got there by itself. For handing a pose over exactly, as
  // a ragdoll taking over a skeleton whose muscles are still catching up.
  Status set_activation(int muscle, double a);
  // Whether contract() holds the muscle (over any clip), and the command it holds.
  bool overridden(int muscle) const { return overridden_[muscle] != 0; }
  double override_value(int muscle) const { return override_value_[muscle]; }

  // Plays a clip compiled for this skeleton's rig from play time start (seconds).
  Status play(std::shared_ptr<const Clip> clip, double start = 0.0);
  void stop();
  const Clip* clip() const { return clip_.get(); }
  double time() const { return time_; }  // seconds of play time

  // Places the whole body in the world: translation coordinates within +-limits::kMaxTranslation,
  // a unit rotation, scale in limits::kScale (sinew/core/limits.hpp); others are refused.
  Status set_body_transform(const BodyTransform& body);
  const BodyTransform& body_transform() const { return body_; }

  // Advances play time by dt seconds (>= 0), samples the clip, and runs the paper's update.
  void update(double dt);
  // The same, advancing play time to t (>= time()) exactly: frame times taken from a clock or a
  // frame counter (i / fps) land on t with no rounding accumulated over many updates.
  void advance_to(double t);
  // Runs the update for dt seconds (>= 0) of muscle time with play time held: a paused clip
  // whose muscles still follow their commands.
  void hold(double dt);

  const State& state() const { return state_; }
  std::span<const BoneSegment> bones() const { return bones_; }    // world space
  // Changes whenever the state's bone pose or bones() change (an update that turned a joint, a
  // new body transform): a reader of the pose may skip its work while it stays the same. Versions
  // are unique across skeletons (a copy keeps its original's, with its pose), so a skeleton
  // assigned over another does not pass for it.
  std::uint64_t pose_version() const { return pose_version_; }
  std::span<const Ellipsoid> muscles() const { return muscles_; }  // world space
  // Whether update() refreshes muscles() (by default it does). A physics world's driver, whose
  // bodies are what is drawn, turns it off (an eighth of an articulated world's step went to
  // ellipsoids that nothing read).
  void set_muscle_outputs(bool on) { muscle_outputs_ = on; }
  double joint_angle(int tendon) const { return sinew::joint_angle(*rig_, state_, tendon); }
  double tendon_length(int tendon) const { return sinew::tendon_length(*rig_, state_, tendon); }

 private:
  Status unknown_muscle(std::string_view muscle) const;
  void step(double dt, double new_time);
  void refresh_outputs();

  std::shared_ptr<const Rig> rig_;
  State state_;
  std::vector<double> override_value_;  // (muscles) command set by contract()
  std::vector<char> overridden_;        // (muscles) 1 while contract() holds the muscle
  std::shared_ptr<const Clip> clip_;
  double time_ = 0.0;
  BodyTransform body_;
  std::vector<BoneSegment> bones_;      // (bones) world space, refreshed by update()
  // (tendons) the flexions that the bones were last posed from (NaN before the first update):
  // an update that leaves every flexion as it was leaves the bones as they are.
  std::vector<double> posed_flexion_;
  std::uint64_t pose_version_ = 0;
  std::vector<Ellipsoid> muscles_;      // (muscles) world space, refreshed by update()
  bool muscle_outputs_ = true;
};

}  // namespace sinew
