#include "sinew/core/batch.hpp"

#include "batch_tables.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

// The lane vectors below never cross a public interface (all internal, all inlined), so the
// ABI note GCC gives for passing 32-byte vectors without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace sinew {

namespace {

constexpr int W = kBatchLanes;

// The four law-of-cosines factors at length c: (a+b-c), (a+b+c), (c-a+b), (c+a-b), each >= 0
// (clamped as angle_by_sides clamps their products).
std::array<double, 4> factors(double a, double b, double c) {
  return {std::max(0.0, a + b - c), a + b + c, std::max(0.0, c - a + b), std::max(0.0, c + a - b)};
}

void push(std::vector<float>& v, std::initializer_list<double> xs) {
  for (double x : xs) v.push_back(static_cast<float>(x));
}

// v as the one-character kernel reads it: x y z 0, 2v as z x y 0, 2v as y z x 0.
void push_rotated(std::vector<float>& out, const Vec3& v) {
  push(out, {v.x, v.y, v.z, 0.0, 2 * v.z, 2 * v.x, 2 * v.y, 0.0, 2 * v.y, 2 * v.z, 2 * v.x, 0.0});
}

// One block's body transforms, lane by lane; identity past the last character.
struct BlockBody {
  float t[3][W];  // translation
  float r[4][W];  // rotation w x y z
  float s[W];     // scale
};

// Only the first `lanes` lanes, the ones the kernel computes.
BlockBody load_body(std::span<const BodyTransform> body, int first, int characters, int lanes) {
  BlockBody out;
  for (int l = 0; l < lanes; ++l) {
    const int k = first + l;
    const BodyTransform b = body.empty() || k >= characters ? BodyTransform{} : body[k];
    out.t[0][l] = static_cast<float>(b.translation.x);
    out.t[1][l] = static_cast<float>(b.translation.y);
    out.t[2][l] = static_cast<float>(b.translation.z);
    out.r[0][l] = static_cast<float>(b.rotation.w);
    out.r[1][l] = static_cast<float>(b.rotation.x);
    out.r[2][l] = static_cast<float>(b.rotation.y);
    out.r[3][l] = static_cast<float>(b.rotation.z);
    out.s[l] = static_cast<float>(b.scale);
  }
  return out;
}

}  // namespace

// The kernel for the baseline target (SSE2 on x86-64, or what -march gives).
#if defined(__AVX512F__)
#define SINEW_BATCH_VL 16
#elif defined(__AVX__)
#define SINEW_BATCH_VL 8
#else
#define SINEW_BATCH_VL 4
#endif
namespace {
namespace base {
#include "batch_kernel.inc"
}  // namespace base
}  // namespace
#undef SINEW_BATCH_VL

#if defined(__AVX2__)
// Built for AVX2 or more by -march (SINEW_NATIVE): no run-time dispatch, so the level kernel
// comes from an 8-lane copy of the baseline.
#define SINEW_BATCH_VL 8
#define SINEW_BATCH_PERMUTE 1
#if defined(__AVX512VL__)
#define SINEW_BATCH_MASK512 1
#endif
namespace {
namespace base8 {
#include "batch_kernel.inc"
}  // namespace base8
}  // namespace
#undef SINEW_BATCH_MASK512
#undef SINEW_BATCH_PERMUTE
#undef SINEW_BATCH_VL
#define SINEW_BATCH_BASE_LEVELS base8::update_levels, base8::update_one_records, base8::update_one_levels
#else
#define SINEW_BATCH_BASE_LEVELS nullptr, base::update_one_records, nullptr
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
// The same kernel for AVX2 + FMA and for AVX-512, picked at run time: more lanes an
// instruction and fused multiply-adds on the CPUs that have them, with no -march at build time.
#define SINEW_BATCH_AVX2 1
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#define SINEW_BATCH_VL 8
#define SINEW_BATCH_PERMUTE 1
namespace {
namespace avx2 {
#include "batch_kernel.inc"
}  // namespace avx2
}  // namespace
#undef SINEW_BATCH_PERMUTE
#undef SINEW_BATCH_VL
#pragma GCC pop_options

#define SINEW_BATCH_AVX512 1
#pragma GCC push_options
#pragma GCC target("avx512f,avx2,fma")
#define SINEW_BATCH_VL 16
namespace {
namespace avx512 {
#include "batch_kernel.inc"
}  // namespace avx512
}  // namespace
#undef SINEW_BATCH_VL
#pragma GCC pop_options

// 8 lanes with AVX-512VL: the half-block kernel with 32 vector registers and broadcast operands.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx2,fma")
#define SINEW_BATCH_VL 8
#define SINEW_BATCH_PERMUTE 1
#define SINEW_BATCH_MASK512 1
namespace {
namespace avx512vl {
#include "batch_kernel.inc"
}  // namespace avx512vl
}  // namespace
#undef SINEW_BATCH_MASK512
#undef SINEW_BATCH_PERMUTE
#undef SINEW_BATCH_VL
#pragma GCC pop_options
#endif

namespace {

using Kernel = void (*)(const BatchTables&, const BatchStep&, std::size_t, int, const BatchInput&,
                        const BatchPose&, const BlockBody&);
using OneKernel = void (*)(const BatchTables&, const BatchStep&, const OneInput&, const OnePose&);

// A kernel and its lanes an instruction, and the same instruction set's one-character kernel.
struct Isa {
  Kernel kernel;
  int vl;
  const char* name;
  Kernel one;
  Kernel levels = nullptr;  // for rigs with level_fits, where this instruction set has it
  OneKernel one_records = nullptr;
  OneKernel one_levels = nullptr;  // as levels
};

// Kernels for full blocks and for blocks of at most W / 2 characters: a 16-lane pass costs about
// what an 8-lane one does, so a small crowd (one character) takes the narrower one.
struct Dispatch {
  Isa full, half;
};

Dispatch baseline_dispatch() {
#if defined(__AVX512F__)
  const Isa b{base::update_block, base::VL, "baseline (avx512 by -march)", base::update_one,
                SINEW_BATCH_BASE_LEVELS};
#elif defined(__AVX2__)
  const Isa b{base::update_block, base::VL, "baseline (avx2 by -march)", base::update_one,
                SINEW_BATCH_BASE_LEVELS};
#else
  const Isa b{base::update_block, base::VL, "baseline", base::update_one, SINEW_BATCH_BASE_LEVELS};
#endif
  return {b, b};
}

Dispatch avx2_dispatch() {
#ifdef SINEW_BATCH_AVX2
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    const Isa a{avx2::update_block, avx2::VL, "avx2+fma", avx2::update_one, avx2::update_levels,
                 avx2::update_one_records, avx2::update_one_levels};
    return {a, a};
  }
#endif
  return baseline_dispatch();
}

Dispatch best_dispatch() {
  Dispatch d = avx2_dispatch();
#ifdef SINEW_BATCH_AVX512
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2") &&
      __builtin_cpu_supports("fma")) {
    d.full = {avx512::update_block, avx512::VL, "avx512f", avx512::update_one};
    if (__builtin_cpu_supports("avx512vl")) d.half = {avx512vl::update_block, avx512vl::VL, "avx512vl", avx512vl::update_one,
                avx512vl::update_levels, avx512vl::update_one_records, avx512vl::update_one_levels};
  }
#endif
  return d;
}

const Dispatch& dispatch_for(BatchIsa isa) {
  static const Dispatch best = best_dispatch(), avx2 = avx2_dispatch(),
                        baseline = baseline_dispatch();
  return isa == BatchIsa::baseline ? baseline : isa == BatchIsa::avx2 ? avx2 : best;
}

// Level l of the level kernel's tables: its bones a lane each, their parents' lanes, their
// floats and their tendons' taps, a slot a turn of the joint; lane[b] becomes bone b's lane.
void level_lanes(const Rig& rig, const std::vector<int>& level, int l, int taps,
                 std::vector<int>& lane, BatchTables& r) {
  constexpr int L = BatchTables::kLevelLanes, N = BatchTables::kDofFloats;
  const int slots = r.level_slots;
  r.level_width.push_back(static_cast<int>(level.size()));
  const std::size_t tap0 = r.level_tap_sign.size(), float0 = r.level_float.size();
  const std::size_t dof0 = r.level_dof_float.size();
  r.level_tap_sign.resize(tap0 + static_cast<std::size_t>(slots) * taps * L, 0.0f);
  r.level_float.resize(float0 + static_cast<std::size_t>(BatchTables::kLevelFloats) * L, 0.0f);
  r.level_dof_float.resize(dof0 + static_cast<std::size_t>(slots) * N * L, 0.0f);
  bool same = l > 0;
  int dofs = 0;
  std::vector<int> mix(slots, 0), axis(slots, 3);  // BatchTables::level_mix and level_axis
  for (int j = 0; j < static_cast<int>(level.size()); ++j) {
    same = same && lane[r.bone_parent[level[j]]] == j;
  }
  r.level_parent_same_lane.push_back(same ? 1 : 0);
  for (int j = 0; j < L; ++j) {
    const int b = j < static_cast<int>(level.size()) ? level[j] : -1;
    r.level_bone.push_back(b);
    r.level_offset3.push_back(b < 0 ? 1 : b * 3 * kBatchLanes);
    r.level_offset4.push_back(b < 0 ? 1 : b * 4 * kBatchLanes);
    r.level_parent_lane.push_back(b >= 0 && r.bone_parent[b] >= 0 ? lane[r.bone_parent[b]] : 0);
    float* f = &r.level_float[float0 + j];
    const auto put = [&](int i, double v) { f[i * L] = static_cast<float>(v); };
    put(6, 1.0);  // rest frame w, so lanes past the width stay finite
    for (int d = 0; d < slots; ++d) {  // rest factors that stay finite in an empty slot
      for (int i = 8; i < 12; ++i) r.level_dof_float[dof0 + (d * N + i) * L + j] = 1.0f;
    }
    if (b < 0) continue;
    lane[b] = j;
    for (int c = 0; c < 3; ++c) {
      put(c, r.bone_offset[3 * b + c]);
      put(3 + c, r.bone_root_start[3 * b + c]);
      put(10 + c, 2.0 * r.bone_offset[3 * b + c]);  // exact: a power of two
    }
    for (int c = 0; c < 4; ++c) put(6 + c, r.bone_rest_frame[4 * b + c]);
    put(13, r.bone_cone[b]);
    const bool cone = r.bone_cone[b] > 0.0f;
    dofs = std::max(dofs, r.bone_dof_count[b]);
    for (int d = 0; d < r.bone_dof_count[b]; ++d) {
      const int t = r.bone_dofs[r.bone_dof_start[b] + d];
      float* g = &r.level_dof_float[dof0 + static_cast<std::size_t>(d) * N * L + j];
      const auto set = [&](int i, float v) { g[i * L] = v; };
      mix[d] |= (r.tendon_linear[t] ? 2 : 1) | (cone && d < 2 ? (r.tendon_linear[t] ? 4 : 12) : 0);
      axis[d] = axis[d] == 3 || axis[d] == r.tendon_axis_kind[t] ? r.tendon_axis_kind[t] : -1;
      for (int c = 0; c < 4; ++c) {
        set(c, r.tendon_p[4 * t + c]);
        set(4 + c, r.tendon_q[4 * t + c]);
        set(8 + c, r.tendon_factor_rest[4 * t + c]);
        set(12 + c, r.tendon_factor_flex[4 * t + c]);
        set(16 + c, r.tendon_factor_ext[4 * t + c]);
      }
      for (int c = 0; c < 3; ++c) set(20 + c, r.tendon_turn[4 * t + c]), set(23 + c, r.tendon_axis[4 * t + c]);
      set(26, r.tendon_linear[t] ? 1.0f : 0.0f);
      for (int k = 0; k < rig.tendon_muscle_count[t]; ++k) {
        const int m = rig.tendon_muscles[rig.tendon_muscle_start[t] + k];
        const std::size_t slot = tap0 + static_cast<std::size_t>(d * taps + k) * L + j;
        r.muscle_tap_slot[m] = static_cast<int>(slot);
        r.level_tap_sign[slot] = r.muscle_sign[m];
      }
    }
  }
  r.level_dofs.push_back(dofs);
  r.level_mix.insert(r.level_mix.end(), mix.begin(), mix.end());
  for (int& k : axis) k = k == 3 ? 0 : k;  // a slot of no turns: identity, about any axis
  r.level_axis.insert(r.level_axis.end(), axis.begin(), axis.end());
}

// Level l's muscles, a group a vector. A muscle whose side is exactly the negative (or the same)
// of another's on its bone, as a flexor's and its extensor's are, rides in the same lane as that
// one in the group's second half, so the pair shares one rotation.
void level_groups(const std::vector<int>& level, int l, const std::vector<int>& lane,
                  BatchTables& r) {
  constexpr int L = BatchTables::kLevelLanes;
  r.level_group_start.push_back(static_cast<int>(r.level_group_width.size()));
  const auto side_of = [&](int m) {  // as the kernels turn it (one_side)
    const float* v = &r.one_side[12 * m];
    return std::array<float, 3>{v[0], v[1], v[2]};
  };
  std::vector<std::array<int, 2>> pairs, singles;  // (first, second or -1)
  std::vector<float> pair_sign;
  for (int b : level) {
    std::vector<int> left(r.bone_muscles.begin() + r.bone_muscle_start[b],
                          r.bone_muscles.begin() + r.bone_muscle_start[b] + r.bone_muscle_count[b]);
    while (!left.empty()) {
      const int m = left.front();
      left.erase(left.begin());
      const std::array<float, 3> sm = side_of(m);
      int partner = -1;
      float sign = 1.0f;
      for (std::size_t i = 0; i < left.size() && partner < 0; ++i) {
        const std::array<float, 3> so = side_of(left[i]);
        if (so == sm) partner = left[i], sign = 1.0f;
        if (so == std::array<float, 3>{-sm[0], -sm[1], -sm[2]}) partner = left[i], sign = -1.0f;
        if (partner >= 0) left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
      }
      if (partner >= 0) {
        pairs.push_back({m, partner});
        pair_sign.push_back(sign);
      } else {
        singles.push_back({m, -1});
      }
    }
  }
  std::vector<std::array<int, 2>> lanes_in_order = pairs;  // pairs first: their lanes a prefix
  lanes_in_order.insert(lanes_in_order.end(), singles.begin(), singles.end());
  for (std::size_t g = 0; g < lanes_in_order.size(); g += L) {
    const int width = static_cast<int>(std::min<std::size_t>(L, lanes_in_order.size() - g));
    const int group = static_cast<int>(r.level_group_width.size());
    r.level_group_width.push_back(width);
    r.group_pairs.push_back(static_cast<int>(std::min<std::size_t>(L, pairs.size() > g ? pairs.size() - g : 0)));
    r.group_level.push_back(l);
    bool in_lane = true;
    for (int j = 0; j < width; ++j) in_lane = in_lane && lane[r.muscle_bone[lanes_in_order[g + j][0]]] == j;
    r.group_same_lane.push_back(in_lane ? 1 : 0);
    const std::size_t float1 = r.group_float.size();
    r.group_float.resize(float1 + static_cast<std::size_t>(BatchTables::kGroupFloats) * L, 0.0f);
    for (int j = 0; j < L; ++j) {
      const std::array<int, 2> mm = j < width ? lanes_in_order[g + j] : std::array<int, 2>{-1, -1};
      for (int h = 0; h < 2; ++h) {
        const int m = mm[h];
        r.group_muscle[h].push_back(m < 0 ? 0 : m);
        r.group_offset1[h].push_back(m < 0 ? 1 : m * kBatchLanes);
        r.group_offset3[h].push_back(m < 0 ? 1 : m * 3 * kBatchLanes);
        r.group_offset4[h].push_back(m < 0 ? 1 : m * 4 * kBatchLanes);
        if (m >= 0) r.muscle_group_slot[m] = (2 * group + h) * L + j;
      }
      r.group_lane.push_back(mm[0] < 0 ? 0 : lane[r.muscle_bone[mm[0]]]);
      if (mm[0] < 0) continue;
      const std::array<float, 3> side = side_of(mm[0]);
      float* f = &r.group_float[float1 + j];
      f[0] = side[0], f[L] = side[1], f[2 * L] = side[2];
      f[8 * L] = 2 * side[0], f[9 * L] = 2 * side[1], f[10 * L] = 2 * side[2];
      f[3 * L] = r.muscle_radius[mm[0]], f[4 * L] = r.muscle_radius_bulge[mm[0]];
      if (mm[1] < 0) continue;
      f[5 * L] = r.muscle_radius[mm[1]], f[6 * L] = r.muscle_radius_bulge[mm[1]];
      f[7 * L] = 0.5f * pair_sign[g + j];
    }
  }
}

// The level kernel's tables (batch_tables.hpp, BatchTables::level_*), when every depth fits in
// a vector.
void make_levels(const Rig& rig, const std::vector<int>& depth, BatchTables& r) {
  constexpr int L = BatchTables::kLevelLanes;
  const int levels = r.bones == 0 ? 0 : *std::max_element(depth.begin(), depth.end()) + 1;
  std::vector<std::vector<int>> at(levels);
  for (int b = 0; b < r.bones; ++b) at[depth[b]].push_back(b);
  for (const auto& level : at) {
    if (level.size() > static_cast<std::size_t>(L)) return;  // level_fits stays false
  }
  int taps = 1;
  for (int t = 0; t < r.tendons; ++t) taps = std::max(taps, rig.tendon_muscle_count[t]);
  r.level_slots = std::max(1, *std::max_element(r.bone_dof_count.begin(), r.bone_dof_count.end()));
  if (levels * r.level_slots * taps * L > BatchTables::kLevelMaxSlots ||
      levels > BatchTables::kLevelMaxLevels) {
    return;
  }
  r.level_count = levels;
  r.level_taps = taps;
  r.muscle_tap_slot.assign(r.muscles, 0);
  r.muscle_group_slot.assign(r.muscles, 0);
  std::vector<int> lane(r.bones, 0);
  for (int l = 0; l < levels; ++l) {
    level_lanes(rig, at[l], l, taps, lane, r);
    level_groups(at[l], l, lane, r);
  }
  r.level_group_start.push_back(static_cast<int>(r.level_group_width.size()));
  r.level_fits = 2 * r.group_lane.size() <= static_cast<std::size_t>(BatchTables::kLevelMaxSlots);
}

}  // namespace

const char* batch_isa_name(BatchIsa isa) { return dispatch_for(isa).full.name; }

BatchRig make_batch_rig(const Rig& rig) {
  BatchTables r;
  r.bones = rig.bone_count();
  r.tendons = rig.tendon_count();
  r.muscles = rig.muscle_count();
  r.bone_parent = rig.bone_parent;
  r.bone_tendon = rig.bone_tendon;
  r.bone_dof_start = rig.bone_dof_start;
  r.bone_dof_count = rig.bone_dof_count;
  r.bone_dofs = rig.bone_dofs;
  r.bone_cone.assign(r.bones, 0.0f);
  for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
    r.bone_cone[rig.cone_bone[c]] = static_cast<float>(0.5 * rig.cone_angle[c]);
  }
  for (int b = 0; b < r.bones; ++b) {
    const int t = rig.bone_tendon[b];
    const bool hinge = t >= 0 && rig.bone_dof_count[b] == 1 && rig.tendon_kind[t] == DofKind::bend;
    r.bone_hinge.push_back(hinge ? 1 : 0);
    r.hinges_only = r.hinges_only && (t < 0 || hinge);
  }
  for (int b = 0; b < r.bones; ++b) {
    const Vec3 o = rig.bone_rest_end[b] - rig.bone_rest_start[b];
    const Vec3& s = rig.bone_rest_start[b];
    const Quat& f = rig.bone_rest_frame[b];
    push(r.bone_offset, {o.x, o.y, o.z});
    push(r.bone_root_start, {s.x, s.y, s.z});
    push(r.bone_rest_frame, {f.w, f.x, f.y, f.z});
    push_rotated(r.one_offset, o);
  }
  for (int t = 0; t < r.tendons; ++t) {
    const double a = rig.tendon_a[t], b = rig.tendon_b[t];
    const bool linear = rig.tendon_kind[t] != DofKind::bend;
    const Vec3& ax = rig.tendon_axis[t];
    r.tendon_linear.push_back(linear ? 1 : 0);
    push(r.tendon_axis, {ax.x, ax.y, ax.z, 0.0});
    // A swing's or twist's "lengths" are its flexions at full flex and full extension (rig.hpp).
    if (linear) {
      push(r.tendon_turn, {0.5 * rig.tendon_min_length[t], 0.5 * rig.tendon_max_length[t], 0.0, 0.0});
    } else {
      push(r.tendon_turn, {0.0, 0.0, 0.5 * rig.tendon_rest_angle[t], 0.0});
    }
    // The limits as steps from the rest factors, so the kernel interpolates with one multiply-add
    // (a swing or twist has none: its factors are the finite ones of a rest that does not move).
    const std::array<double, 4> fr = linear ? std::array<double, 4>{1, 1, 1, 1}
                                            : factors(a, b, rig.tendon_rest_length[t]);
    push(r.tendon_factor_rest, {fr[0], fr[1], fr[2], fr[3]});
    for (auto [c, v] : {std::pair{rig.tendon_min_length[t], &r.tendon_factor_flex},
                        std::pair{rig.tendon_max_length[t], &r.tendon_factor_ext}}) {
      const std::array<double, 4> f = linear ? fr : factors(a, b, c);
      push(*v, {f[0] - fr[0], f[1] - fr[1], f[2] - fr[2], f[3] - fr[3]});
    }
    const double h = 0.5 * rig.tendon_rest_angle[t];
    const double inv = 1.0 / (2.0 * std::sqrt(a * b));
    const double cr = std::cos(h) * inv, sr = std::sin(h) * inv;
    push(r.tendon_p, {cr, ax.x * sr, ax.y * sr, ax.z * sr});
    push(r.tendon_q, {sr, -ax.x * cr, -ax.y * cr, -ax.z * cr});
    int kind = -1;  // which coordinate axis, if exactly one: the other components zero as floats
    for (int k = 0; k < 3; ++k) {
      bool only = true;
      for (int j = 0; j < 3; ++j) {
        const bool zero = linear ? r.tendon_axis[4 * t + j] == 0.0f
                                 : r.tendon_p[4 * t + 1 + j] == 0.0f && r.tendon_q[4 * t + 1 + j] == 0.0f;
        if (j != k && !zero) only = false;
      }
      if (only && kind < 0) kind = k;
    }
    r.tendon_axis_kind.push_back(kind);
  }
  r.tendon_muscle_start = rig.tendon_muscle_start;
  r.tendon_muscle_count = rig.tendon_muscle_count;
  r.tendon_muscles = rig.tendon_muscles;
  for (int m = 0; m < r.muscles; ++m) {
    push(r.muscle_sign, {rig.muscle_sign[m]});
    push(r.muscle_radius, {rig.muscle_radius[m]});
    push(r.muscle_radius_bulge, {rig.muscle_radius[m] * rig.muscle_bulge[m]});
    push_rotated(r.one_side, rig.bone_rest_frame[rig.muscle_bone[m]] * rig.muscle_side[m]);
  }
  r.muscle_bone = rig.muscle_bone;
  // Muscles grouped by bone, so the bone loop writes each bone's muscles while it has the bone.
  for (int b = 0; b < r.bones; ++b) {
    r.bone_muscle_start.push_back(static_cast<int>(r.bone_muscles.size()));
    for (int m = 0; m < r.muscles; ++m) {
      if (rig.muscle_bone[m] == b) r.bone_muscles.push_back(m);
    }
    r.bone_muscle_count.push_back(static_cast<int>(r.bone_muscles.size()) - r.bone_muscle_start.back());
  }
  // Each muscle's side against the last one on its bone that the kernel turns itself, compared
  // as the floats it turns (one_side).
  for (int b = 0; b < r.bones; ++b) {
    const float* turned = nullptr;
    for (int i = r.bone_muscle_start[b]; i < r.bone_muscle_start[b] + r.bone_muscle_count[b]; ++i) {
      const float* side = &r.one_side[12 * r.bone_muscles[i]];
      float reuse = 0.0f;
      if (turned != nullptr && side[0] == turned[0] && side[1] == turned[1] && side[2] == turned[2]) {
        reuse = 1.0f;
      } else if (turned != nullptr && side[0] == -turned[0] && side[1] == -turned[1] &&
                 side[2] == -turned[2]) {
        reuse = -1.0f;
      } else {
        turned = side;
      }
      r.bone_muscle_side_reuse.push_back(reuse);
    }
  }
  // Breadth first: every bone at depth d before any at depth d + 1.
  std::vector<int> depth(r.bones, 0);
  for (int b = 0; b < r.bones; ++b) {
    SINEW_ASSERT(r.bone_parent[b] < b);  // a compiled rig's parents come first (rig.hpp)
    if (r.bone_parent[b] >= 0) depth[b] = depth[r.bone_parent[b]] + 1;
    r.one_order.push_back(b);
  }
  std::stable_sort(r.one_order.begin(), r.one_order.end(),
                   [&](int a, int b) { return depth[a] < depth[b]; });
  make_levels(rig, depth, r);
  r.muscle_activation_time = rig.muscle_activation_time;
  r.muscle_deactivation_time = rig.muscle_deactivation_time;
  BatchRig out{r.bones, r.tendons, r.muscles, nullptr};
  out.tables = std::make_shared<const BatchTables>(std::move(r));
  return out;
}

BatchStep make_batch_step(const BatchRig& rig, double dt) {
  SINEW_ASSERT(dt >= 0.0 && std::isfinite(dt) && rig.tables);
  BatchStep s;
  s.dt = dt;
  const auto decay = [dt](double tau) { return static_cast<float>(tau > 0.0 ? std::exp(-dt / tau) : 0.0); };
  const BatchTables& t = *rig.tables;
  for (int m = 0; m < t.muscles; ++m) {
    s.rise.push_back(decay(t.muscle_activation_time[m]));
    s.fall.push_back(decay(t.muscle_deactivation_time[m]));
  }
  return s;
}

void batch_update(const BatchRig& rig, const BatchStep& step, int characters,
                  const BatchInput& in, const BatchPose& out, int threads, BatchIsa isa) {
  SINEW_ASSERT(characters >= 0 && threads >= 0 && rig.tables);
  SINEW_ASSERT(step.rise.size() == static_cast<std::size_t>(rig.muscles));
  SINEW_ASSERT(step.fall.size() == static_cast<std::size_t>(rig.muscles));
  SINEW_ASSERT(in.command.empty() || in.command.size() == batch_size(characters, rig.muscles, 1));
  SINEW_ASSERT(in.activation.size() == batch_size(characters, rig.muscles, 1));
  SINEW_ASSERT(in.body.empty() || in.body.size() == static_cast<std::size_t>(characters));
  SINEW_ASSERT(out.bone_start.empty() || out.bone_start.size() == batch_size(characters, rig.bones, 3));
  SINEW_ASSERT(out.bone_end.size() == batch_size(characters, rig.bones, 3));
  SINEW_ASSERT(out.bone_rotation.size() == batch_size(characters, rig.bones, 4));
  const bool muscles = !out.muscle_center.empty();
  SINEW_ASSERT(muscles || (out.muscle_radius.empty() && out.muscle_rotation.empty()));
  SINEW_ASSERT(!muscles || (out.muscle_center.size() == batch_size(characters, rig.muscles, 3) &&
                            out.muscle_radius.size() == batch_size(characters, rig.muscles, 1)));
  SINEW_ASSERT(out.muscle_rotation.empty() ||
               out.muscle_rotation.size() == batch_size(characters, rig.muscles, 4));
  const BatchTables& tables = *rig.tables;
  const int blocks = batch_blocks(characters);
  const Dispatch& d = dispatch_for(isa);
  // A block reads its commands and activations, and writes its pose, in many separate streams;
  // asking for the next block's inputs while this one computes keeps reads off the critical path
  // from memory (prefetching the outputs as well measured slower: it competes with the stores).
  const auto prefetch = [&](std::span<const float> field, int k, int floats_per_block) {
    if (field.empty() || k >= blocks) return;
    const float* p = field.data() + static_cast<std::size_t>(k) * floats_per_block;
    for (int i = 0; i < floats_per_block; i += 64 / sizeof(float)) __builtin_prefetch(p + i, 0, 2);
  };
  const int M = rig.muscles;
  const auto run = [&](int k) {
    prefetch(in.command, k + 1, M * W);
    prefetch(in.activation, k + 1, M * W);
    // The lanes to compute: the live characters rounded up to whole vectors.
    const int live = std::min(W, characters - k * W);
    const Isa& isa_k = live <= W / 2 ? d.half : d.full;
    const int lanes = (live + isa_k.vl - 1) / isa_k.vl * isa_k.vl;
    // A block of one character: the level kernel where it runs and the pose leaves out the
    // muscles' rotations; a lane pass where the pose asks for them (their scattered stores cost
    // the level kernel more); the bone-by-bone kernel where there is no level kernel (faster
    // there than a lane pass). Measured by bench_batch's K1 cases.
    const bool one = live == 1;
    const bool levels = tables.level_fits && isa_k.levels != nullptr;
    const Kernel kernel = !one                                         ? isa_k.kernel
                          : levels && out.muscle_rotation.empty()      ? isa_k.levels
                          : levels                                     ? isa_k.kernel
                                                                       : isa_k.one;
    // (A lane pass reads the body of every lane it computes: identity past the last character.)
    kernel(tables, step, static_cast<std::size_t>(k), lanes, in, out,
           load_body(in.body, k * W, characters, kernel == isa_k.kernel ? lanes : 1));
  };
#ifdef _OPENMP
  const int team = threads == 0 ? omp_get_max_threads() : threads;
  if (team > 1 && blocks > 1) {
#pragma omp parallel for schedule(static) num_threads(team)
    for (int k = 0; k < blocks; ++k) run(k);
    return;
  }
#endif
  for (int k = 0; k < blocks; ++k) run(k);
}

void batch_update_one(const BatchRig& rig, const BatchStep& step, const OneInput& in,
                      const OnePose& out, BatchIsa isa) {
  const auto size = [](std::span<float> f, int items, int components) {
    return f.size() == static_cast<std::size_t>(items) * components;
  };
  SINEW_ASSERT(rig.tables);
  SINEW_ASSERT(step.rise.size() == static_cast<std::size_t>(rig.muscles));
  SINEW_ASSERT(step.fall.size() == static_cast<std::size_t>(rig.muscles));
  SINEW_ASSERT(in.command.empty() || in.command.size() == static_cast<std::size_t>(rig.muscles));
  SINEW_ASSERT(size(in.activation, rig.muscles, 1));
  SINEW_ASSERT(out.bone_start.empty() || size(out.bone_start, rig.bones, 3));
  SINEW_ASSERT(size(out.bone_end, rig.bones, 3) && size(out.bone_rotation, rig.bones, 4));
  const bool muscles = !out.muscle_center.empty();
  SINEW_ASSERT(muscles || (out.muscle_radius.empty() && out.muscle_rotation.empty()));
  SINEW_ASSERT(!muscles || (size(out.muscle_center, rig.muscles, 3) && size(out.muscle_radius, rig.muscles, 1)));
  SINEW_ASSERT(out.muscle_rotation.empty() || size(out.muscle_rotation, rig.muscles, 4));
  const Isa& k = dispatch_for(isa).half;
  const BatchTables& tables = *rig.tables;
  const bool levels = tables.level_fits && k.one_levels != nullptr;
  (levels ? k.one_levels : k.one_records)(tables, step, in, out);
}

BatchPose BatchBuffers::pose() {
  return {bone_start, bone_end, bone_rotation, muscle_center, muscle_rotation, muscle_radius};
}

BatchPose BatchBuffers::compact_pose() {
  return {{}, bone_end, bone_rotation, muscle_center, {}, muscle_radius};
}

BatchInput BatchBuffers::input(std::span<const BodyTransform> body) {
  return {command, activation, body};
}

BatchBuffers make_batch_buffers(const BatchRig& rig, int characters) {
  BatchBuffers s;
  s.characters = characters;
  s.command.assign(batch_size(characters, rig.muscles, 1), 0.0f);
  s.activation.assign(batch_size(characters, rig.muscles, 1), 0.0f);
  s.bone_start.assign(batch_size(characters, rig.bones, 3), 0.0f);
  s.bone_end.assign(batch_size(characters, rig.bones, 3), 0.0f);
  s.bone_rotation.assign(batch_size(characters, rig.bones, 4), 0.0f);
  s.muscle_center.assign(batch_size(characters, rig.muscles, 3), 0.0f);
  s.muscle_radius.assign(batch_size(characters, rig.muscles, 1), 0.0f);
  s.muscle_rotation.assign(batch_size(characters, rig.muscles, 4), 0.0f);
  return s;
}

Vec3 batch_vec3(std::span<const float> field, int character, int item, int items) {
  const auto at = [&](int c) { return field[batch_index(character, item, c, items, 3)]; };
  return Vec3(at(0), at(1), at(2));
}

Quat batch_quat(std::span<const float> field, int character, int item, int items) {
  const auto at = [&](int c) { return field[batch_index(character, item, c, items, 4)]; };
  return Quat(at(0), at(1), at(2), at(3));
}

Quat batch_muscle_rotation(const BatchRig& rig, std::span<const float> bone_rotation, int character,
                           int muscle) {
  const int b = rig.tables->muscle_bone[muscle];
  const float* f = &rig.tables->bone_rest_frame[4 * b];
  return batch_quat(bone_rotation, character, b, rig.bones) * Quat(f[0], f[1], f[2], f[3]);
}

Vec3 batch_bone_start(const BatchRig& rig, std::span<const float> bone_end, const BodyTransform& body,
                      int character, int bone) {
  const int p = rig.tables->bone_parent[bone];
  if (p >= 0) return batch_vec3(bone_end, character, p, rig.bones);
  const float* s = &rig.tables->bone_root_start[3 * bone];
  return body.translation + body.scale * (body.rotation * Vec3(s[0], s[1], s[2]));
}

}  // namespace sinew
