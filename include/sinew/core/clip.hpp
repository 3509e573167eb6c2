// Animation clips: contraction commands over time for a skeleton's muscles.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sinew/core/description.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/rig.hpp"

namespace sinew {

// A compiled clip, bound to one rig's muscle indices.
struct Clip {
  std::string name;
  double duration = 0.0;  // seconds
  bool loop = false;

  std::vector<int> track_muscle;                  // (tracks) muscle index in the rig
  std::vector<Interpolation> track_interpolation; // (tracks)
  std::vector<int> track_key_start;               // (tracks) range into key_time / key_value
  std::vector<int> track_key_count;               // (tracks) >= 1
  std::vector<double> key_time;                   // (keys) seconds, increasing within a track
  std::vector<double> key_value;                  // (keys) contraction command in [0, 1]

  int track_count() const { return static_cast<int>(track_muscle.size()); }
};

// Checks what can be checked without a skeleton: keys, values, duration.
Diagnostics check_clip(const ClipDesc& desc);

// Checks the clip and binds its tracks to rig's muscles (every track's muscle must exist).
Result<std::shared_ptr<const Clip>> compile_clip(const ClipDesc& desc, const Rig& rig);

// The clip's local time for a play time t >= 0: wrapped for a looping clip, else t itself.
double clip_time(const Clip& clip, double t);

// The command of one track at clip time t (held before the first and after the last key).
double sample_track(const Clip& clip, int track, double t);

// Writes each tracked muscle's command at play time t into commands (size muscle_count);
// muscles without a track are left untouched.
void sample_clip(const Clip& clip, double t, std::span<double> commands);

}  // namespace sinew
