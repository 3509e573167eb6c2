// The crowd path: many characters of one compiled rig updated together. Every per-character
// field is caller-owned float storage laid out as structure-of-arrays blocks of kBatchLanes
// characters, [block][item][component][lane], so the update runs one rig joint over a block of
// characters at a time, vectorised. Results match the single-skeleton path (solver.hpp) to float
// precision, for every kind of joint (bends, swings, twists, cones: docs/format.md, "Joints"): the
// batch works in float, the single path in double. Rigs of hinges alone (every joint one bend)
// take the kernels' hinge steps, bit for bit as before ball joints came.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <span>
#include <vector>

#include "sinew/core/math.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/solver.hpp"

namespace sinew {

// Characters per block: one vector register of floats on AVX-512 (a 64-byte cache line a
// component), two on AVX2, four on SSE2.
inline constexpr int kBatchLanes = 16;

// Blocks needed for n characters; the last one may be partly filled.
constexpr int batch_blocks(int characters) { return (characters + kBatchLanes - 1) / kBatchLanes; }

// Floats in one field with `items` items (bones or muscles) of `components` floats each.
constexpr std::size_t batch_size(int characters, int items, int components) {
  return static_cast<std::size_t>(batch_blocks(characters)) * items * components * kBatchLanes;
}

// Where component c of item i of a character lives in such a field.
constexpr std::size_t batch_index(int character, int item, int component, int items,
                                  int components) {
  const std::size_t block = static_cast<std::size_t>(character / kBatchLanes);
  return ((block * items + item) * components + component) * kBatchLanes +
         character % kBatchLanes;
}

struct BatchTables;  // (src/core/batch_tables.hpp)

// A rig compiled for the crowd path: its counts, which size the fields, and the kernels' own
// tables of it, immutable, so that copies of a BatchRig share them.
struct BatchRig {
  int bones = 0, tendons = 0, muscles = 0;
  std::shared_ptr<const BatchTables> tables;
};

// The rig laid out for the batch update, once per rig.
BatchRig make_batch_rig(const Rig& rig);

// The activation dynamics of one time step, worked out once for a fixed dt (exp is per muscle
// and step, not per character).
struct BatchStep {
  double dt = 0.0;          // seconds
  std::vector<float> rise;  // (muscles) exp(-dt / activation_time), 0 when instant
  std::vector<float> fall;  // (muscles) exp(-dt / deactivation_time), 0 when instant
};

BatchStep make_batch_step(const BatchRig& rig, double dt);

// Where the update writes the world-space pose, all in the block layout above. Sizes are
// batch_size(characters, items, components). bone_end and bone_rotation are always written; the
// other fields may be left empty to skip them, and what they hold is redundant by design:
//   bone_start       a bone's start is its parent's end; a root's is body.translation +
//                    body.scale * rotate(body.rotation, the rig's rest start)
//   muscle_center, muscle_radius
//                    the ellipsoids; empty (both) skips them
//   muscle_rotation  every muscle on a bone shares rotation[bone] * rest_frame[bone]
// An ellipsoid's semi-axes are (half its bone's length * body.scale, r, r) with r its radius.
// The compact pose (end, rotation, centre, radius) is the whole pose in 41 % fewer bytes (the
// human: 1,340 against 2,280), so 1.7 times as many characters stay in cache.
struct BatchPose {
  std::span<float> bone_start;       // (bones x 3) world units; optional
  std::span<float> bone_end;         // (bones x 3) world units
  std::span<float> bone_rotation;    // (bones x 4) w x y z, world rotation from the rest pose
  std::span<float> muscle_center;    // (muscles x 3) world units; optional, with muscle_radius
  std::span<float> muscle_rotation;  // (muscles x 4) w x y z, local +x along the bone; optional
  std::span<float> muscle_radius;    // (muscles x 1) world units, bulged by activation
};

// What the characters are told to do.
struct BatchInput {
  // (muscles x 1) commands c in [0, 1]; empty means the activations are given instead and are
  // used as they are (no dynamics).
  std::span<const float> command;
  // (muscles x 1) in/out: each character's activation state, advanced by the step. Starts at
  // zero for characters at rest.
  std::span<float> activation;
  // (characters) whole-body transforms, one a character; empty means identity for all.
  std::span<const BodyTransform> body;
};

// Which instruction set the update uses: the best this CPU has (on x86-64, chosen at run time:
// AVX-512 for full blocks, AVX2+FMA for blocks of at most 8 characters, when present), AVX2+FMA
// at most, or the build's baseline. All give the same results to float precision, not to the
// bit (fused multiply-adds round once); for a given ISA and crowd size they are deterministic.
enum class BatchIsa { best, baseline, avx2 };

// What `isa` resolves to on this CPU, e.g. "avx512f" or "baseline".
const char* batch_isa_name(BatchIsa isa = BatchIsa::best);

// Updates n characters: activations, tendons, bones, muscles, as sinew::update followed by
// bone_segments and muscle_ellipsoids for each character. Allocates nothing (it uses up to about
// 60 KB of stack). A block holding one character (a crowd of one, or the last of 16k + 1) takes
// the level kernel (batch_update_one) when the pose leaves out muscle rotations and the CPU has
// AVX2, a pass of the 8-lane kernel when it asks for them, and without AVX2 a kernel that runs
// along the bones with 4-float vectors. threads > 1 splits the blocks over that many OpenMP
// threads (0 = OpenMP's default); the result is bit-identical whatever the thread count, since
// which kernel runs a block, and how, depends only on the block, the rig and the pose's fields.
void batch_update(const BatchRig& rig, const BatchStep& step, int characters,
                  const BatchInput& in, const BatchPose& out, int threads = 1,
                  BatchIsa isa = BatchIsa::best);

// One character with its own arrays, each item's components together: bone_end[3 b + c],
// bone_rotation[4 b + c] (w x y z), muscle_center[3 m + c], muscle_radius[m], and so on. The
// fields and their rules are BatchPose's (bone_start and muscle_rotation optional, the muscle
// fields all empty to skip them); this is the layout of one character's pose in an engine, and
// the one for a hero character or a viewer, where a block of 16 would leave 15 lanes unused.
struct OnePose {
  std::span<float> bone_start;       // (bones x 3) optional
  std::span<float> bone_end;         // (bones x 3)
  std::span<float> bone_rotation;    // (bones x 4)
  std::span<float> muscle_center;    // (muscles x 3) optional, with muscle_radius
  std::span<float> muscle_rotation;  // (muscles x 4) optional
  std::span<float> muscle_radius;    // (muscles)
};

struct OneInput {
  std::span<const float> command;  // (muscles) commands, or empty: the activations are given
  std::span<float> activation;     // (muscles) in/out, as BatchInput's
  BodyTransform body;
};

// One character of the rig: what batch_update does for a crowd of one, into OnePose's records.
// On CPUs with AVX2, for rigs with at most 8 bones at any depth (every bundled model), it runs a
// depth of the hierarchy a vector (the level kernel); otherwise bone by bone. Allocates nothing
// (up to about 60 KB of stack); matches the single-skeleton path as batch_update does.
void batch_update_one(const BatchRig& rig, const BatchStep& step, const OneInput& in,
                      const OnePose& out, BatchIsa isa = BatchIsa::best);

// Allocates on 64-byte boundaries, so no vector load or store of a block's lanes straddles two
// cache lines (each costs about two otherwise).
template <class T>
struct BatchAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  BatchAllocator() = default;
  template <class U>
  BatchAllocator(const BatchAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  template <class U>
  bool operator==(const BatchAllocator<U>&) const { return true; }
};

// Floats of one batch field.
using BatchFloats = std::vector<float, BatchAllocator<float>>;

// Storage for n characters, allocated once by the caller; pose() views it for batch_update.
struct BatchBuffers {
  int characters = 0;
  BatchFloats command, activation;
  BatchFloats bone_start, bone_end, bone_rotation;
  BatchFloats muscle_center, muscle_radius, muscle_rotation;

  // Every field; compact_pose() leaves out bone_start and muscle_rotation.
  BatchPose pose();
  BatchPose compact_pose();
  BatchInput input(std::span<const BodyTransform> body = {});
};

BatchBuffers make_batch_buffers(const BatchRig& rig, int characters);

// Reads one value of a field back for one character (for tests and engine glue, not hot loops).
Vec3 batch_vec3(std::span<const float> field, int character, int item, int items);
Quat batch_quat(std::span<const float> field, int character, int item, int items);
// What the compact pose leaves out, from what it keeps (for tests and engine glue): a muscle's
// rotation is its bone's times the bone's rest frame; a bone's start is its parent's end, or for
// a root the body's transform of its rest start.
Quat batch_muscle_rotation(const BatchRig& rig, std::span<const float> bone_rotation, int character,
                           int muscle);
Vec3 batch_bone_start(const BatchRig& rig, std::span<const float> bone_end, const BodyTransform& body,
                      int character, int bone);
// Writes one muscle's command or activation of one character.
inline void batch_set(std::span<float> field, int character, int muscle, int muscles, float v) {
  field[batch_index(character, muscle, 0, muscles, 1)] = v;
}

}  // namespace sinew
