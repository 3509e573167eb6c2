#include "sinew/io/export.hpp"

namespace sinew {

void Recording::add(const Skeleton& sk) {
  SINEW_ASSERT(&sk.rig() == rig.get());
  add(sk.state(), sk.body_transform(), sk.time());
}

void Recording::add(const State& s, const BodyTransform& now, double t) {
  SINEW_ASSERT(s.rotation.size() == static_cast<std::size_t>(rig->bone_count()));
  if (time.empty()) body = now;
  // One body transform serves every frame (the writers put it on the roots' rest transforms).
  SINEW_ASSERT(now.translation == body.translation && now.rotation == body.rotation && now.scale == body.scale);
  time.push_back(t);
  rotation.insert(rotation.end(), s.rotation.begin(), s.rotation.end());
  start.insert(start.end(), s.start.begin(), s.start.end());
  activation.insert(activation.end(), s.activation.begin(), s.activation.end());
  command.insert(command.end(), s.command.begin(), s.command.end());
}

}  // namespace sinew
