#include "sinew/export.hpp"

namespace sinew {

void Recording::add(const Skeleton& sk) {
  SINEW_ASSERT(&sk.rig() == rig.get());
  if (time.empty()) body = sk.body_transform();
  // One body transform serves every frame (the writers put it on the roots' rest transforms).
  const BodyTransform& now = sk.body_transform();
  SINEW_ASSERT(now.translation == body.translation && now.rotation == body.rotation && now.scale == body.scale);
  time.push_back(sk.time());
  const State& s = sk.state();
  rotation.insert(rotation.end(), s.rotation.begin(), s.rotation.end());
  activation.insert(activation.end(), s.activation.begin(), s.activation.end());
  command.insert(command.end(), s.command.begin(), s.command.end());
}

}  // namespace sinew
