// The runaway guard's report as data: which body the last step's first runaway was.
#include "world_impl.hpp"

namespace sinew {

World::Runaway World::last_runaway() const {
  const Impl& w = *impl_;
  Runaway r;
  const int i = w.runaway_body_;
  if (i < 0) return r;
  if (w.owner_[i] >= 0) {
    r.character = w.owner_[i];
    r.bone = w.bone_[i];
  } else {
    r.projectile = w.bone_[i];
  }
  return r;
}

}  // namespace sinew
