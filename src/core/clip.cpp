#include "sinew/core/clip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "sinew/core/limits.hpp"

namespace sinew {
namespace {

std::string num(double x) { return format_number(x); }

}  // namespace

Diagnostics check_clip(const ClipDesc& d) {
  Diagnostics errors;
  auto error = [&](SourceLoc loc, std::string msg) { errors.push_back({d.source, loc, std::move(msg)}); };
  if (d.name.value.empty()) error(d.name.loc, "the animation needs a name: add name=\"...\"");
  double last = 0.0;
  std::unordered_map<std::string, SourceLoc> seen;
  for (const TrackDesc& tr : d.tracks) {
    if (tr.broken) {
      // Its reading error is reported already; its keys are still checked below.
    } else if (tr.muscle.value.empty()) {
      error(tr.muscle.loc, "a track needs a muscle id: add muscle=\"...\"");
    } else if (auto [it, fresh] = seen.emplace(tr.muscle.value, tr.muscle.loc); !fresh) {
      error(tr.muscle.loc, "muscle '" + tr.muscle.value + "' already has a track (line " +
                               std::to_string(it->second.line) + "); merge the two tracks");
    }
    if (tr.keys.empty()) {
      error(tr.loc, "track for muscle '" + tr.muscle.value + "' has no keys; add <key time=\"0\" value=\"0\"/>");
      continue;
    }
    const KeyDesc* previous = nullptr;  // the last key read without errors
    for (const KeyDesc& key : tr.keys) {
      if (key.broken) continue;
      const double t = key.time.value, v = key.value.value;
      if (!limits::kTime.contains(t)) {
        error(key.time.loc, "key time is " + num(t) + "; it must lie in " + limits::kTime.text());
      } else if (previous != nullptr && !(t > previous->time.value)) {
        error(key.time.loc, "key time " + num(t) + " is not after the previous key's " +
                                num(previous->time.value) + "; keys must be in increasing time");
      }
      if (!std::isfinite(v) || v < 0 || v > 1) {
        error(key.value.loc, "key value is " + num(v) + "; a contraction must lie in [0, 1]");
      }
      if (limits::kTime.contains(t)) last = std::max(last, t);
      previous = &key;
    }
  }
  if (d.duration.value) {
    const double dur = *d.duration.value;
    if (!limits::kTime.contains(dur)) {
      error(d.duration.loc, "duration is " + num(dur) + "; it must lie in " + limits::kTime.text());
    } else if (dur < last) {
      error(d.duration.loc, "duration " + num(dur) + " ends before the last key at " + num(last) +
                                "; lengthen it or remove the later keys");
    }
  }
  return errors;
}

Result<std::shared_ptr<const Clip>> compile_clip(const ClipDesc& d, const Rig& rig) {
  Diagnostics errors = check_clip(d);
  Clip clip;
  clip.name = d.name.value;
  clip.loop = d.loop.value;
  double last = 0.0;
  Suggester suggester;  // each "did you mean" scans every muscle ID
  for (const TrackDesc& tr : d.tracks) {
    const int m = rig.muscle_index.find(tr.muscle.value);
    if (m < 0 && !tr.broken && !tr.muscle.value.empty()) {
      errors.push_back({d.source, tr.muscle.loc,
                        "skeleton '" + rig.name + "' has no muscle '" + tr.muscle.value + "'" +
                            suggester.did_you_mean(tr.muscle.value, rig.muscle_id)});
    }
    if (!errors.empty()) continue;
    clip.track_muscle.push_back(m);
    clip.track_interpolation.push_back(tr.interpolation.value);
    clip.track_key_start.push_back(static_cast<int>(clip.key_time.size()));
    clip.track_key_count.push_back(static_cast<int>(tr.keys.size()));
    for (const KeyDesc& k : tr.keys) {
      clip.key_time.push_back(k.time.value);
      clip.key_value.push_back(k.value.value);
      last = std::max(last, k.time.value);
    }
  }
  if (!errors.empty()) return errors;
  clip.duration = d.duration.value ? *d.duration.value : last;
  return std::shared_ptr<const Clip>(std::make_shared<Clip>(std::move(clip)));
}

double clip_time(const Clip& clip, double t) {
  if (!clip.loop || !(clip.duration > 0.0)) return t;
  const double w = std::fmod(t, clip.duration);
  return w < 0.0 ? w + clip.duration : w;
}

double sample_track(const Clip& clip, int track, double t) {
  const int first = clip.track_key_start[track];
  const int count = clip.track_key_count[track];
  const double* time = clip.key_time.data() + first;
  const double* value = clip.key_value.data() + first;
  if (t <= time[0]) return value[0];
  if (t >= time[count - 1]) return value[count - 1];
  // The first key after t; keys are few, and binary search keeps long tracks cheap.
  const int hi = static_cast<int>(std::upper_bound(time, time + count, t) - time);
  const int lo = hi - 1;
  const double u = (t - time[lo]) / (time[hi] - time[lo]);
  switch (clip.track_interpolation[track]) {
    case Interpolation::step: return value[lo];
    case Interpolation::smooth: return value[lo] + (value[hi] - value[lo]) * (u * u * (3.0 - 2.0 * u));
    case Interpolation::linear: break;
  }
  return value[lo] + (value[hi] - value[lo]) * u;
}

void sample_clip(const Clip& clip, double t, std::span<double> commands) {
  const double local = clip_time(clip, t);
  for (int k = 0; k < clip.track_count(); ++k) commands[clip.track_muscle[k]] = sample_track(clip, k, local);
}

}  // namespace sinew
