// The crowd path: many characters of one compiled rig updated together. Every per-character
// field is caller-owned float storage laid out as structure-of-arrays blocks of kBatchLanes
// characters, [block][item][component][lane], so the update runs one rig joint over a block of
// characters at a time, vectorised. Results match the single-skeleton path (solver.hpp) to float
// precision: the batch works in float, the single path in double.
#pragma once

#include <cstddef>
#include <new>
#include <span>
#include <vector>

#include "sinew/math.hpp"
#include "sinew/rig.hpp"
#include "sinew/solver.hpp"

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

// The rig's constants in the form the batch loop reads: floats, one array a field.
struct BatchRig {
  int bones = 0, tendons = 0, muscles = 0;

  std::vector<int> bone_parent;        // (bones) -1 for a root
  std::vector<int> bone_tendon;        // (bones) tendon turning this bone, or -1 (rigid)
  std::vector<float> bone_offset;      // (bones x 3) rest end - rest start, model units
  std::vector<float> bone_root_start;  // (bones x 3) rest start, model units (used by roots)
  std::vector<float> bone_rest_frame;  // (bones x 4) w x y z, +x to the rest direction
  std::vector<float> bone_half_length; // (bones) model units

  // Joint angle w from the target length c through the half-angle identities: cos^2(w/2) =
  // (a+b-c)(a+b+c)/4ab and sin^2(w/2) = (c-a+b)(c+a-b)/4ab. Each factor is linear in c and
  // c is linear in the activation k, so each is interpolated between its rest and limit value,
  // both >= 0: no cancellation near straight or folded joints, no trig.
  std::vector<float> tendon_factor_rest;  // (tendons x 4) the four factors at the rest length
  std::vector<float> tendon_factor_flex;  // (tendons x 4) min length (net >= 0, k = 1) - rest
  std::vector<float> tendon_factor_ext;   // (tendons x 4) max length (net < 0, k = 1) - rest
  // The flexion quaternion is sqrt(hi) * P + sqrt(lo) * Q: with r the rest angle, P = (cos r/2,
  // axis sin r/2) / 2 sqrt(ab) and Q = (sin r/2, -axis cos r/2) / 2 sqrt(ab).
  std::vector<float> tendon_p;            // (tendons x 4) w x y z
  std::vector<float> tendon_q;            // (tendons x 4) w x y z
  std::vector<int> tendon_muscle_start;   // (tendons) range into tendon_muscles
  std::vector<int> tendon_muscle_count;   // (tendons)
  std::vector<int> tendon_muscles;        // (muscles) grouped by tendon

  std::vector<float> muscle_sign;              // (muscles) +1 flexes, -1 extends
  std::vector<int> muscle_bone;                // (muscles)
  std::vector<float> muscle_radius;            // (muscles) model units
  std::vector<float> muscle_bulge;             // (muscles) radius gain per unit activation
  std::vector<float> muscle_side;              // (muscles x 3) unit side in the bone's rest frame
  std::vector<double> muscle_activation_time;  // (muscles) seconds, 0 = instant
  std::vector<double> muscle_deactivation_time;  // (muscles) seconds, 0 = instant
  std::vector<int> bone_muscle_start;          // (bones) range into bone_muscles
  std::vector<int> bone_muscle_count;          // (bones)
  std::vector<int> bone_muscles;               // (muscles) muscle indices grouped by bone
};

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
// batch_size(characters, items, components); the muscle spans may all be empty to skip them.
struct BatchPose {
  std::span<float> bone_start;       // (bones x 3) world units
  std::span<float> bone_end;         // (bones x 3) world units
  std::span<float> bone_rotation;    // (bones x 4) w x y z, world rotation from the rest pose
  std::span<float> muscle_center;    // (muscles x 3) world units
  std::span<float> muscle_rotation;  // (muscles x 4) w x y z, local +x along the bone
  std::span<float> muscle_radii;     // (muscles x 3) world units: (half bone length, r, r)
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
// bone_segments and muscle_ellipsoids for each character. Allocates nothing. threads > 1 splits
// the blocks over that many OpenMP threads (0 = OpenMP's default); the result is bit-identical
// whatever the thread count, since each block is computed the same way by whichever thread.
void batch_update(const BatchRig& rig, const BatchStep& step, int characters,
                  const BatchInput& in, const BatchPose& out, int threads = 1,
                  BatchIsa isa = BatchIsa::best);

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
  BatchFloats muscle_center, muscle_rotation, muscle_radii;

  BatchPose pose();
  BatchInput input(std::span<const BodyTransform> body = {});
};

BatchBuffers make_batch_buffers(const BatchRig& rig, int characters);

// Reads one value of a field back for one character (for tests and engine glue, not hot loops).
Vec3 batch_vec3(std::span<const float> field, int character, int item, int items);
Quat batch_quat(std::span<const float> field, int character, int item, int items);
// Writes one muscle's command or activation of one character.
inline void batch_set(std::span<float> field, int character, int muscle, int muscles, float v) {
  field[batch_index(character, muscle, 0, muscles, 1)] = v;
}

}  // namespace sinew
