// The batch kernels, included by batch.cpp once per instruction set it is built for (the
// target's baseline, and AVX2+FMA, AVX-512VL at 8 lanes and AVX-512 at 16 chosen at run time
// where the CPU has them). Inside each copy SINEW_BATCH_VL says how many floats its vectors hold,
// and SINEW_BATCH_PERMUTE that it has AVX2's lane permutes (for the level kernel). Three kernels,
// a file each: the lane kernel here (a block of characters, one bone at a time), the
// one-character kernel along the bones (batch_kernel_one.inc) and the level kernel, a depth of
// the hierarchy a vector (batch_kernel_levels.inc); the tables they read are batch_tables.hpp's.

// A lane vector: one float of VL characters, the kernel's register width (SINEW_BATCH_VL, set by
// the includer: 4 for SSE2, 8 for AVX, 16 for AVX-512). GCC's vector extension gives straight
// vector code with no runtime alias checks or loop epilogues that the auto-vectoriser would add
// to every small loop; a block of W characters is W / VL of them.
constexpr int VL = SINEW_BATCH_VL;
static_assert(W % VL == 0);
using V = float __attribute__((vector_size(VL * sizeof(float))));

inline V load(const float* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, V v) { std::memcpy(p, &v, sizeof v); }
// x - 0 is x for every x (x + 0 is not, for x = -0), so this folds to a broadcast.
inline V splat(float x) { return x - V{}; }
inline V vsqrt(V x) {
#if SINEW_BATCH_VL == 16 && !defined(__clang__)
  return __builtin_ia32_sqrtps512_mask(x, x, static_cast<unsigned short>(-1), 4);  // GCC's form
#elif SINEW_BATCH_VL == 8
  return __builtin_ia32_sqrtps256(x);
#elif defined(__SSE__) && SINEW_BATCH_VL == 4
  return __builtin_ia32_sqrtps(x);
#else
  V r;
  for (int i = 0; i < VL; ++i) r[i] = std::sqrt(x[i]);
  return r;
#endif
}

inline V vmin(V a, V b) { return a < b ? a : b; }

inline V vmax(V a, V b) { return a > b ? a : b; }

// sqrt(x) for x >= kSqrtFloor (callers clamp there, not at 0). With AVX-512 at 16 lanes: the
// 14-bit reciprocal square root and one Newton step, about 2^-27 relative error, in four
// multiplies on the FMA ports, where vsqrtps would hold the divider 12 cycles a vector (two a
// tendon, a fifth of the kernel's time). Elsewhere vsqrt: the divider is not the bottleneck.
constexpr float kSqrtFloor = 1e-30f;  // its sqrt is 1e-15: nothing at any model's size
inline V vsqrt_floor(V x) {
#if SINEW_BATCH_VL == 16 && !defined(__clang__)
  const V y = __builtin_ia32_rsqrt14ps512_mask(x, V{}, static_cast<unsigned short>(-1));
  const V r = x * y;                   // sqrt(x) to 14 bits
  return r * (1.5f - 0.5f * (r * y));  // Newton: r (3 - x y^2) / 2
#else
  return vsqrt(x);
#endif
}

struct V3 {
  V x, y, z;
};
struct V4 {
  V w, x, y, z;
};

inline V3 load3(const float* p) { return {load(p), load(p + W), load(p + 2 * W)}; }
inline V4 load4(const float* p) { return {load(p), load(p + W), load(p + 2 * W), load(p + 3 * W)}; }
inline void store3(float* p, const V3& v) {
  store(p, v.x);
  store(p + W, v.y);
  store(p + 2 * W, v.z);
}
inline void store4(float* p, const V4& v) {
  store(p, v.w);
  store(p + W, v.x);
  store(p + 2 * W, v.y);
  store(p + 3 * W, v.z);
}

// a * b, the Hamilton product (apply b, then a); b the same for every lane.
inline V4 mul(const V4& a, const float* b) {
  return {a.w * b[0] - a.x * b[1] - a.y * b[2] - a.z * b[3],
          a.w * b[1] + a.x * b[0] + a.y * b[3] - a.z * b[2],
          a.w * b[2] - a.x * b[3] + a.y * b[0] + a.z * b[1],
          a.w * b[3] + a.x * b[2] - a.y * b[1] + a.z * b[0]};
}
inline V4 mul(const V4& a, const V4& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// v rotated by the unit quaternion q: v + w t + u x t with t = 2 u x v.
inline V3 rotate(const V4& q, const float* v) {
  const V tx = 2.0f * (q.y * v[2] - q.z * v[1]);
  const V ty = 2.0f * (q.z * v[0] - q.x * v[2]);
  const V tz = 2.0f * (q.x * v[1] - q.y * v[0]);
  return {v[0] + q.w * tx + (q.y * tz - q.z * ty), v[1] + q.w * ty + (q.z * tx - q.x * tz),
          v[2] + q.w * tz + (q.x * ty - q.y * tx)};
}

// The same for v given as a 12-float record (BatchTables::one_offset, one_side: v, then 2v as
// z x y and y z x): t from 2v with no doubling, and each component as three multiply-adds.
inline V3 rotate_record(const V4& q, const float* c) {
  const float vx = c[0], vy = c[1], vz = c[2], wx = c[5], wy = c[6], wz = c[4];  // w = 2v
  const V tx = q.y * wz - q.z * wy, ty = q.z * wx - q.x * wz, tz = q.x * wy - q.y * wx;
  return {vx + q.w * tx + q.y * tz - q.z * ty, vy + q.w * ty + q.z * tx - q.x * tz,
          vz + q.w * tz + q.x * ty - q.y * tx};
}

// The activations of the first N * VL characters of a block, cmd and act at its muscle 0: the
// exact first-order response, its exp worked out per muscle in make_batch_step.
template <int N>
[[gnu::always_inline]] inline void advance_lanes(const BatchStep& step, int M, const float* cmd,
                                                 float* act) {
  const float* __restrict const rise_m = step.rise.data();
  const float* __restrict const fall_m = step.fall.data();
  for (int m = 0; m < M; ++m) {
    const V rise = splat(rise_m[m]), fall = splat(fall_m[m]);
#pragma GCC unroll 4
    for (int h = 0; h < N * VL; h += VL) {
      const V c = load(cmd + m * W + h), a = load(act + m * W + h);
      store(act + m * W + h, c + (a - c) * (c > a ? rise : fall));
    }
  }
}

// q, a lane each, turned by a tendon's flexion at the net activation net: from the tendon's
// four factors at rest (fr) and their steps to the flexed and extended limits (ff, fe), its P
// and Q, and its axis kind (BatchTables::tendon_*).
[[gnu::always_inline]] inline V4 flexed(const V4& q, V net, const float* fr, const float* ff,
                                        const float* fe, const float* P, const float* Q, int kind) {
  // The interpolation toward the limit the net points to: one of kf, ke is zero.
  const V kf = vmin(vmax(net, V{}), splat(1.0f)), ke = vmin(vmax(-net, V{}), splat(1.0f));
  const auto factor = [&](int i) { return fr[i] + kf * ff[i] + ke * fe[i]; };
  // The clamp keeps a factor that rounds below zero at a limit out of the sqrt.
  const V floor = splat(kSqrtFloor);
  const V ch = vsqrt_floor(vmax(factor(0) * factor(1), floor));  // 2 sqrt(ab) cos(w/2)
  const V sh = vsqrt_floor(vmax(factor(2) * factor(3), floor));  // 2 sqrt(ab) sin(w/2)
  // Relaxed (or balanced) muscles hold the rest angle exactly, as solve_tendons does.
  const auto rest = net == 0.0f;
  // f is unit to a few ulps, so the product is not normalised: the drift down a chain of
  // bones stays far below the 1e-5 the results are held to.
  if (kind >= 0) {
    // f = (w, s e_k), so q f = w q + s (q e_k), and q e_k is q's components shuffled and
    // signed: e_x (-x, w, z, -y), e_y (-y, -z, w, x), e_z (-z, y, -x, w).
    const V w = rest ? splat(1.0f) : ch * P[0] + sh * Q[0];
    const V sa = rest ? V{} : ch * P[1 + kind] + sh * Q[1 + kind];
    const V4 e = kind == 0   ? V4{-q.x, q.w, q.z, -q.y}
                 : kind == 1 ? V4{-q.y, -q.z, q.w, q.x}
                             : V4{-q.z, q.y, -q.x, q.w};
    return {w * q.w + sa * e.w, w * q.x + sa * e.x, w * q.y + sa * e.y, w * q.z + sa * e.z};
  }
  const V4 f{rest ? splat(1.0f) : ch * P[0] + sh * Q[0], rest ? V{} : ch * P[1] + sh * Q[1],
             rest ? V{} : ch * P[2] + sh * Q[2], rest ? V{} : ch * P[3] + sh * Q[3]};
  return mul(q, f);
}

// Joints of several turns (swings, twists, cones; docs/format.md, "Joints"). T is a lane vector
// or one float: the same steps serve every kernel.
template <class T>
inline T tmin(T a, T b) { return a < b ? a : b; }
template <class T>
inline T tmax(T a, T b) { return a > b ? a : b; }

// The cosine and sine of half-angles h in [-pi/2, pi/2] (every turn's: flexions lie in
// [-pi, pi]), to float precision: their Taylor series to the 12th and the 11th power, whose next
// terms are at most 6e-9 and 6e-8. h = 0 gives 1 and 0 exactly.
template <class T>
[[gnu::always_inline]] inline void half_sincos(T h, T& c, T& s) {
  const T x = h * h;
  c = 1.0f + x * (-0.5f + x * (1.0f / 24 + x * (-1.0f / 720 + x * (1.0f / 40320 + x * (-1.0f / 3628800 +
                                                                                     x * (1.0f / 479001600))))));
  s = h * (1.0f + x * (-1.0f / 6 + x * (1.0f / 120 + x * (-1.0f / 5040 + x * (1.0f / 362880 +
                                                                             x * (-1.0f / 39916800))))));
}

// atan(y / x) in [0, pi/2] for x, y >= 0, x + y > 0, to float precision: t = min / max in [0, 1],
// u = (t - 1) / (t + 1) past tan(pi/8) (atan t = pi/4 + atan u), so |u| <= tan(pi/8), and the
// series of atan u to the 17th power (the next term at most 3e-9).
template <class T>
[[gnu::always_inline]] inline T atan_pos(T y, T x) {
  const T t = tmin(x, y) / tmax(tmax(x, y), T{} + 1e-30f);
  const auto far = t > 0.41421356f;
  const T u = far ? (t - 1.0f) / (t + 1.0f) : t;
  const T v = u * u;
  T a = u * (1.0f + v * (-1.0f / 3 + v * (1.0f / 5 + v * (-1.0f / 7 + v * (1.0f / 9 + v * (-1.0f / 11 +
                         v * (1.0f / 13 + v * (-1.0f / 15 + v * (1.0f / 17)))))))));
  a = far ? a + 0.78539816f : a;
  return y > x ? 1.57079633f - a : a;
}

// Half the flexion of tendon t at net activation net, radians: a swing's or twist's is linear
// in net between its limits; a bend's is half its rest angle less half its joint angle w, where
// its four factors give 2 sqrt(ab) cos(w/2) and 2 sqrt(ab) sin(w/2) (0 at rest, exactly).
[[gnu::always_inline]] inline V half_flexion(const BatchTables& rig, int t, V net) {
  const V kf = vmin(vmax(net, V{}), splat(1.0f)), ke = vmin(vmax(-net, V{}), splat(1.0f));
  const float* turn = &rig.tendon_turn[4 * t];
  if (rig.tendon_linear[t]) return kf * turn[0] + ke * turn[1];
  const float *fr = &rig.tendon_factor_rest[4 * t], *ff = &rig.tendon_factor_flex[4 * t],
              *fe = &rig.tendon_factor_ext[4 * t];
  const auto factor = [&](int i) { return fr[i] + kf * ff[i] + ke * fe[i]; };
  const V floor = splat(kSqrtFloor);
  const V ch = vsqrt_floor(vmax(factor(0) * factor(1), floor));
  const V sh = vsqrt_floor(vmax(factor(2) * factor(3), floor));
  return net == 0.0f ? V{} : turn[2] - atan_pos(sh, ch);
}

// q turned by tendon t's half-flexion h: q (cos h, axis sin h), as a signed shuffle of q when the
// axis is a coordinate axis (flexed's form).
[[gnu::always_inline]] inline V4 turned(const BatchTables& rig, const V4& q, V h, int t) {
  V c, s;
  half_sincos(h, c, s);
  const float* axis = &rig.tendon_axis[4 * t];
  const int kind = rig.tendon_axis_kind[t];
  if (kind >= 0) {
    const V sa = s * axis[kind];
    const V4 e = kind == 0   ? V4{-q.x, q.w, q.z, -q.y}
                 : kind == 1 ? V4{-q.y, -q.z, q.w, q.x}
                             : V4{-q.z, q.y, -q.x, q.w};
    return {c * q.w + sa * e.w, c * q.x + sa * e.x, c * q.y + sa * e.y, c * q.z + sa * e.z};
  }
  return mul(q, V4{c, s * axis[0], s * axis[1], s * axis[2]});
}

// q turned by bone b's joint (not a hinge: bone_hinge), its turns in order, net_of(t) giving a
// tendon's net activation. With a cone, its two bends' half-flexions are first scaled onto it
// together where they pass it (solve_tendons' rule, in half-angles).
template <class NetOf>
[[gnu::always_inline]] inline V4 joint_turned(const BatchTables& rig, int b, V4 q, NetOf net_of) {
  const int* const dofs = &rig.bone_dofs[rig.bone_dof_start[b]];
  const int n = rig.bone_dof_count[b];
  int d = 0;
  if (const float cone = rig.bone_cone[b]; cone > 0.0f) {
    const V h0 = half_flexion(rig, dofs[0], net_of(dofs[0]));
    const V h1 = half_flexion(rig, dofs[1], net_of(dofs[1]));
    const V r2 = h0 * h0 + h1 * h1;
    const V k = r2 > cone * cone ? cone / vsqrt(vmax(r2, splat(kSqrtFloor))) : splat(1.0f);
    q = turned(rig, turned(rig, q, h0 * k, dofs[0]), h1 * k, dofs[1]);
    d = 2;
  }
  for (; d < n; ++d) {
    const int t = dofs[d];
    const V net = net_of(t);
    q = rig.tendon_linear[t] ? turned(rig, q, half_flexion(rig, t, net), t)
                             : flexed(q, net, &rig.tendon_factor_rest[4 * t], &rig.tendon_factor_flex[4 * t],
                                      &rig.tendon_factor_ext[4 * t], &rig.tendon_p[4 * t],
                                      &rig.tendon_q[4 * t], rig.tendon_axis_kind[t]);
  }
  return q;
}

// The first N * VL characters of block `block`, one rig item at a time, VL lanes at once. Lanes
// past the last character compute on whatever their storage holds and are never read back;
// lanes from N * VL on are left alone. N is a compile-time count, so the lane loop unrolls
// into independent chains with no loop counter, and the rig's arrays are read through local
// pointers the stores cannot alias (they are the rig's, never the pose's).
template <int N>
void update_lanes(const BatchTables& rig, const BatchStep& step, std::size_t block,
                  const BatchInput& in, const BatchPose& out, const BlockBody& body) {
  const int M = rig.muscles, B = rig.bones;
  float* const act = in.activation.data() + block * M * W;

  if (!in.command.empty()) advance_lanes<N>(step, M, in.command.data() + block * M * W, act);

  const int* __restrict const bone_parent = rig.bone_parent.data();
  const int* __restrict const bone_tendon = rig.bone_tendon.data();
  const char* __restrict const bone_hinge = rig.bone_hinge.data();
  const float* __restrict const one_offset = rig.one_offset.data();
  const float* __restrict const bone_root_start = rig.bone_root_start.data();
  const float* __restrict const bone_rest_frame = rig.bone_rest_frame.data();
  const int* __restrict const bone_muscle_start = rig.bone_muscle_start.data();
  const int* __restrict const bone_muscle_count = rig.bone_muscle_count.data();
  const int* __restrict const bone_muscles = rig.bone_muscles.data();
  const int* __restrict const tendon_muscle_start = rig.tendon_muscle_start.data();
  const int* __restrict const tendon_muscle_count = rig.tendon_muscle_count.data();
  const int* __restrict const tendon_muscles = rig.tendon_muscles.data();
  const float* __restrict const tendon_factor_rest = rig.tendon_factor_rest.data();
  const float* __restrict const tendon_factor_flex = rig.tendon_factor_flex.data();
  const float* __restrict const tendon_factor_ext = rig.tendon_factor_ext.data();
  const float* __restrict const tendon_p = rig.tendon_p.data();
  const float* __restrict const tendon_q = rig.tendon_q.data();
  const float* __restrict const muscle_sign = rig.muscle_sign.data();
  const float* __restrict const muscle_radius = rig.muscle_radius.data();
  const float* __restrict const muscle_radius_bulge = rig.muscle_radius_bulge.data();
  const int* __restrict const tendon_axis_kind = rig.tendon_axis_kind.data();
  const float* __restrict const one_side = rig.one_side.data();
  const float* __restrict const muscle_side_reuse = rig.bone_muscle_side_reuse.data();

  float* const start = out.bone_start.empty() ? nullptr : out.bone_start.data() + block * B * 3 * W;
  float* const end = out.bone_end.data() + block * B * 3 * W;
  float* const rot = out.bone_rotation.data() + block * B * 4 * W;
  const bool muscles = !out.muscle_center.empty();
  float* const center = muscles ? out.muscle_center.data() + block * M * 3 * W : nullptr;
  float* const radius = muscles ? out.muscle_radius.data() + block * M * W : nullptr;
  float* const mrot = muscles && !out.muscle_rotation.empty()
                          ? out.muscle_rotation.data() + block * M * 4 * W
                          : nullptr;
  // Breadth first, so bones next to each other in the loop do not wait on each other.
  const int* __restrict const order = rig.one_order.data();
  for (int o = 0; o < B; ++o) {
    const int b = order[o];
    const int p = bone_parent[b];
    const int t = bone_tendon[b];
    const float* v = &one_offset[12 * b];
#pragma GCC unroll 4
    for (int h = 0; h < N * VL; h += VL) {
      const V scale = load(&body.s[h]);
      // The parent's world rotation and this bone's start: the body's for a root.
      V4 q;
      V3 s;
      if (p < 0) {
        q = {load(&body.r[0][h]), load(&body.r[1][h]), load(&body.r[2][h]), load(&body.r[3][h])};
        const V3 r = rotate(q, &bone_root_start[3 * b]);
        s = {load(&body.t[0][h]) + scale * r.x, load(&body.t[1][h]) + scale * r.y,
             load(&body.t[2][h]) + scale * r.z};
      } else {
        q = load4(rot + p * 4 * W + h);
        s = load3(end + p * 3 * W + h);
      }

      // The tendon turns this bone by its flexion about its axis, after the parent's turn (a
      // joint of several turns: each in order).
      const auto net_of = [&](int u) {
        V net{};
        const int first = tendon_muscle_start[u];
        for (int k = first; k < first + tendon_muscle_count[u]; ++k) {
          const int m = tendon_muscles[k];
          net += muscle_sign[m] * load(act + m * W + h);
        }
        return net;
      };
      if (t >= 0 && bone_hinge[b]) {
        q = flexed(q, net_of(t), &tendon_factor_rest[4 * t], &tendon_factor_flex[4 * t],
                   &tendon_factor_ext[4 * t], &tendon_p[4 * t], &tendon_q[4 * t], tendon_axis_kind[t]);
      } else if (t >= 0) {
        q = joint_turned(rig, b, q, net_of);
      }

      const V3 d = rotate_record(q, v);
      const V3 e{s.x + scale * d.x, s.y + scale * d.y, s.z + scale * d.z};
      store4(rot + b * 4 * W + h, q);
      if (start) store3(start + b * 3 * W + h, s);
      store3(end + b * 3 * W + h, e);

      // The muscles over this bone share its rotation; each sits half its radius to its side.
      const int mc = bone_muscle_count[b];
      if (!muscles || mc == 0) continue;
      const V hs = 0.5f * scale;
      const V3 c{s.x + hs * d.x, s.y + hs * d.y, s.z + hs * d.z};  // the bone's midpoint
      // The muscles' rotation, only when asked for: each side is kept turned by the bone's rest
      // frame already (one_side), so q turns it the rest of the way.
      const V4 r = mrot ? mul(q, &bone_rest_frame[4 * b]) : V4{};
      V3 side{};
      for (int i = bone_muscle_start[b]; i < bone_muscle_start[b] + mc; ++i) {
        const int m = bone_muscles[i];
        const V rr = scale * (muscle_radius[m] + muscle_radius_bulge[m] * load(act + m * W + h));
        // An antagonist on the same bone reuses the side before it, with its sign in `off`.
        if (muscle_side_reuse[i] == 0.0f) side = rotate_record(q, &one_side[12 * m]);
        const V off = (muscle_side_reuse[i] < 0.0f ? -0.5f : 0.5f) * rr;
        store3(center + m * 3 * W + h, {c.x + off * side.x, c.y + off * side.y, c.z + off * side.z});
        store(radius + m * W + h, rr);
        if (mrot) store4(mrot + m * 4 * W + h, r);
      }
    }
  }
}

#include "batch_kernel_one.inc"
#include "batch_kernel_levels.inc"

// The first `lanes` characters (a multiple of VL, at most W) of block `block`.
template <int... Ns>
void update_some(std::integer_sequence<int, Ns...>, const BatchTables& rig, const BatchStep& step,
                 std::size_t block, int lanes, const BatchInput& in, const BatchPose& out,
                 const BlockBody& body) {
  ((lanes == (Ns + 1) * VL ? update_lanes<Ns + 1>(rig, step, block, in, out, body) : void()), ...);
}

[[maybe_unused]] void update_block(const BatchTables& rig, const BatchStep& step, std::size_t block, int lanes,
                  const BatchInput& in, const BatchPose& out, const BlockBody& body) {
  update_some(std::make_integer_sequence<int, W / VL>{}, rig, step, block, lanes, in, out, body);
}
