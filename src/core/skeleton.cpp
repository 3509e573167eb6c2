#include "sinew/core/skeleton.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "sinew/core/limits.hpp"

namespace sinew {

namespace {
// Pose versions come from one counter for every skeleton, so that a version names one pose
// wherever it is found: a skeleton assigned over another never carries the same version with a
// different pose.
std::atomic<std::uint64_t> next_pose_version{1};
std::uint64_t new_pose_version() { return next_pose_version.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

Skeleton::Skeleton(std::shared_ptr<const Rig> rig) : rig_(std::move(rig)) {
  SINEW_ASSERT(rig_ != nullptr);
  state_ = make_state(*rig_);
  override_value_.assign(rig_->muscle_count(), 0.0);
  overridden_.assign(rig_->muscle_count(), 0);
  bones_.resize(rig_->bone_count());
  posed_flexion_.assign(rig_->tendon_count(), std::numeric_limits<double>::quiet_NaN());
  muscles_.resize(rig_->muscle_count());
  refresh_outputs();
  pose_version_ = new_pose_version();
}

Status Skeleton::unknown_muscle(std::string_view muscle) const {
  const std::string id(muscle);
  return Diagnostic{"", {}, "skeleton '" + rig_->name + "' has no muscle '" + id + "'" +
                                did_you_mean(id, rig_->muscle_id)};
}

Status Skeleton::contract(std::string_view muscle, double c) {
  const int m = rig_->muscle_index.find(muscle);
  if (m < 0) return unknown_muscle(muscle);
  return contract(m, c);
}

Status Skeleton::contract(int muscle, double c) {
  SINEW_ASSERT(muscle >= 0 && muscle < rig_->muscle_count());
  if (!(c >= 0.0 && c <= 1.0)) {
    return Diagnostic{"", {}, "contraction of muscle '" + rig_->muscle_id[muscle] + "' is " +
                                  std::to_string(c) + "; it must lie in [0, 1]"};
  }
  override_value_[muscle] = c;
  overridden_[muscle] = 1;
  state_.command[muscle] = c;  // visible at once; the activation follows at the next update
  return {};
}

Status Skeleton::release(std::string_view muscle) {
  const int m = rig_->muscle_index.find(muscle);
  if (m < 0) return unknown_muscle(muscle);
  release(m);
  return {};
}

void Skeleton::release(int muscle) {
  SINEW_ASSERT(muscle >= 0 && muscle < rig_->muscle_count());
  overridden_[muscle] = 0;
}

void Skeleton::release_all() { std::fill(overridden_.begin(), overridden_.end(), 0); }

Status Skeleton::set_activation(int muscle, double a) {
  SINEW_ASSERT(muscle >= 0 && muscle < rig_->muscle_count());
  if (!(a >= 0.0 && a <= 1.0)) {
    return Diagnostic{"", {}, "activation of muscle '" + rig_->muscle_id[muscle] + "' is " +
                                  std::to_string(a) + "; it must lie in [0, 1]"};
  }
  state_.activation[muscle] = a;
  return {};
}

Status Skeleton::play(std::shared_ptr<const Clip> clip, double start) {
  SINEW_ASSERT(clip != nullptr);
  for (int m : clip->track_muscle) {
    if (m < 0 || m >= rig_->muscle_count()) {
      return Diagnostic{"", {}, "clip '" + clip->name + "' was compiled for another skeleton than '" +
                                    rig_->name + "'; compile it against this skeleton's rig"};
    }
  }
  if (!limits::kTime.contains(start)) {
    return Diagnostic{"", {}, "clip start time is " + format_number(start) + "; it must lie in " +
                                  limits::kTime.text()};
  }
  clip_ = std::move(clip);
  time_ = start;
  return {};
}

void Skeleton::stop() { clip_.reset(); }

Status Skeleton::set_body_transform(const BodyTransform& body) {
  const Vec3& t = body.translation;
  const Quat& q = body.rotation;
  const double qn = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const limits::Range reach{-limits::kMaxTranslation, limits::kMaxTranslation};
  if (!(reach.contains(t.x) && reach.contains(t.y) && reach.contains(t.z))) {
    return Diagnostic{"", {}, "body translation (" + format_number(t.x) + " " + format_number(t.y) + " " +
                                  format_number(t.z) + ") must be three numbers in " + reach.text()};
  }
  if (!(std::abs(qn - 1.0) < 1e-6)) {
    return Diagnostic{"", {}, "body rotation must be a unit quaternion (its length is " +
                                  std::to_string(qn) + ")"};
  }
  if (!limits::kScale.contains(body.scale)) {
    return Diagnostic{"", {}, "body scale is " + format_number(body.scale) + "; it must lie in " +
                                  limits::kScale.text()};
  }
  body_ = body;
  refresh_outputs();
  pose_version_ = new_pose_version();
  return {};
}

void Skeleton::update(double dt) {
  SINEW_ASSERT(dt >= 0.0 && std::isfinite(dt));
  step(dt, time_ + dt);
}

void Skeleton::advance_to(double t) {
  SINEW_ASSERT(t >= time_ && std::isfinite(t));
  step(t - time_, t);
}

void Skeleton::hold(double dt) {
  SINEW_ASSERT(dt >= 0.0 && std::isfinite(dt));
  step(dt, time_);
}

void Skeleton::step(double dt, double new_time) {
  time_ = new_time;
  std::fill(state_.command.begin(), state_.command.end(), 0.0);
  if (clip_) sample_clip(*clip_, time_, state_.command);
  for (int m = 0; m < rig_->muscle_count(); ++m) {
    if (overridden_[m]) state_.command[m] = override_value_[m];
  }
  // The paper's order (sinew::update): tendons, then bones, then muscles. The bones are a
  // function of the flexions alone, so they are posed again only when one has changed (to the
  // bit: most updates of a body at rest, or limp, change none).
  step_activations(*rig_, state_, dt);
  solve_tendons(*rig_, state_);
  const std::size_t bytes = state_.flexion.size() * sizeof(double);
  if (bytes > 0 && std::memcmp(state_.flexion.data(), posed_flexion_.data(), bytes) == 0) {
    if (muscle_outputs_) muscle_ellipsoids(*rig_, state_, body_, muscles_);
    return;
  }
  update_bones(*rig_, state_);
  posed_flexion_ = state_.flexion;
  refresh_outputs();
  pose_version_ = new_pose_version();
}

void Skeleton::refresh_outputs() {
  bone_segments(*rig_, state_, body_, bones_);
  if (muscle_outputs_) muscle_ellipsoids(*rig_, state_, body_, muscles_);
}

}  // namespace sinew
