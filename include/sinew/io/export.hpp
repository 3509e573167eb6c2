// Exports to the formats other tools read: glTF 2.0 (.gltf, .glb) and BVH (docs/export.md).
// An edge over the public API: a Recording samples a Skeleton frame by frame, and the writers
// turn it into bytes; writing files is the caller's job.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/skeleton.hpp"

namespace sinew {

// One character's motion sampled at a fixed rate, with the rig and body transform it plays on.
struct Recording {
  std::shared_ptr<const Rig> rig;
  BodyTransform body;             // the skeleton's, taken by the first add()
  double fps = 60.0;              // frames per second, > 0
  std::string clip;               // name of the clip played, "" when none
  std::vector<double> time;       // (frames) play time, seconds
  std::vector<Quat> rotation;     // (frames x bones) model-space rotation from the rest pose
  std::vector<Vec3> start;        // (frames x bones) model-space start point, model units
  std::vector<double> activation; // (frames x muscles) in [0, 1]
  std::vector<double> command;    // (frames x muscles) contraction command in [0, 1]

  explicit Recording(std::shared_ptr<const Rig> r, double frames_per_second = 60.0)
      : rig(std::move(r)), fps(frames_per_second) {}

  // Appends the skeleton's current state as the next frame. Every frame must come from a skeleton
  // on this rig with the first frame's body transform (a bug otherwise: asserted).
  void add(const Skeleton& sk);
  // Appends a state on this rig at play time t (s), as a physics world reports a character: its
  // bones may move and turn freely (a ragdoll's root flies, its joints give a little) and the
  // writers then key each root's position and any joint that moved off its rest offset.
  void add(const State& s, const BodyTransform& body, double t);
  int frame_count() const { return static_cast<int>(time.size()); }
};

enum class GltfContainer {
  gltf,  // JSON text with the buffer embedded as a base64 data URI
  glb,   // binary glTF: the JSON chunk and the buffer in one file
};

// The recording as glTF 2.0: a node per bone (rest transforms, body transform on the roots), a
// child node per muscle with a shared unit-sphere mesh, and one animation sampled at fps.
Result<std::string> export_gltf(const Recording& rec, GltfContainer container);

// The recording as BVH: a joint at each bone's start, End Sites at leaf bones' ends, ZXY Euler
// angles in degrees, positions in world units; the root keys its position, and so does a joint
// that physics let give (its channels then hold its whole local position). A BVH file has one
// root: a rig with several root bones is an error.
Result<std::string> export_bvh(const Recording& rec);

}  // namespace sinew
