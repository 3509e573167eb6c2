// The batch kernel, included by batch.cpp once per instruction set it is built for (the
// target's baseline, and AVX2+FMA, AVX-512VL at 8 lanes and AVX-512 at 16 chosen at run time
// where the CPU has them). Inside each copy SINEW_BATCH_VL says how many floats its vectors hold,
// and SINEW_BATCH_PERMUTE that it has AVX2's lane permutes (for the level kernel).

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

// The same for v given as a 12-float record (BatchRig::one_offset, one_side: v, then 2v as
// z x y and y z x): t from 2v with no doubling, and each component as three multiply-adds.
inline V3 rotate_record(const V4& q, const float* c) {
  const float vx = c[0], vy = c[1], vz = c[2], wx = c[5], wy = c[6], wz = c[4];  // w = 2v
  const V tx = q.y * wz - q.z * wy, ty = q.z * wx - q.x * wz, tz = q.x * wy - q.y * wx;
  return {vx + q.w * tx + q.y * tz - q.z * ty, vy + q.w * ty + q.z * tx - q.x * tz,
          vz + q.w * tz + q.x * ty - q.y * tx};
}

// The first N * VL characters of block `block`, one rig item at a time, VL lanes at once. Lanes
// past the last character compute on whatever their storage holds and are never read back;
// lanes from N * VL on are left alone. N is a compile-time count, so the lane loop unrolls
// into independent chains with no loop counter, and the rig's arrays are read through local
// pointers the stores cannot alias (they are the rig's, never the pose's).
template <int N>
void update_lanes(const BatchRig& rig, const BatchStep& step, std::size_t block,
                  const BatchInput& in, const BatchPose& out, const BlockBody& body) {
  const int M = rig.muscles, B = rig.bones;
  float* const act = in.activation.data() + block * M * W;

  // Activations: the exact first-order response, its exp worked out per muscle in make_batch_step.
  if (!in.command.empty()) {
    const float* const cmd = in.command.data() + block * M * W;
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

  const int* __restrict const bone_parent = rig.bone_parent.data();
  const int* __restrict const bone_tendon = rig.bone_tendon.data();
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

      // The tendon turns this bone by its flexion about its axis, after the parent's turn.
      if (t >= 0) {
        V net{};
        const int first = tendon_muscle_start[t];
        for (int k = first; k < first + tendon_muscle_count[t]; ++k) {
          const int m = tendon_muscles[k];
          net += muscle_sign[m] * load(act + m * W + h);
        }
        const float* fr = &tendon_factor_rest[4 * t];
        const float* ff = &tendon_factor_flex[4 * t];
        const float* fe = &tendon_factor_ext[4 * t];
        const float* P = &tendon_p[4 * t];
        const float* Q = &tendon_q[4 * t];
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
        const int kind = tendon_axis_kind[t];
        if (kind >= 0) {
          // f = (w, s e_k), so q f = w q + s (q e_k), and q e_k is q's components shuffled and
          // signed: e_x (-x, w, z, -y), e_y (-y, -z, w, x), e_z (-z, y, -x, w).
          const V w = rest ? splat(1.0f) : ch * P[0] + sh * Q[0];
          const V sa = rest ? V{} : ch * P[1 + kind] + sh * Q[1 + kind];
          const V4 e = kind == 0   ? V4{-q.x, q.w, q.z, -q.y}
                       : kind == 1 ? V4{-q.y, -q.z, q.w, q.x}
                                   : V4{-q.z, q.y, -q.x, q.w};
          q = {w * q.w + sa * e.w, w * q.x + sa * e.x, w * q.y + sa * e.y, w * q.z + sa * e.z};
        } else {
          const V4 f{rest ? splat(1.0f) : ch * P[0] + sh * Q[0], rest ? V{} : ch * P[1] + sh * Q[1],
                     rest ? V{} : ch * P[2] + sh * Q[2], rest ? V{} : ch * P[3] + sh * Q[3]};
          q = mul(q, f);
        }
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

// The one-character kernel: lane 0 of block `block`, bone by bone along the hierarchy, with a
// 4-float vector a quaternion (w x y z) or a point (x y z, lane 3 unused). A lane pass would
// spend the same instructions on VL - 1 lanes of nothing; here each bone costs about 40.
using F4 = float __attribute__((vector_size(16)));
using I4 = int __attribute__((vector_size(16)));

// yes ? a : b exactly, by a bit mask: no branch to mispredict where the choice is random.
inline float pick(bool yes, float a, float b) {
  const std::uint32_t m = 0u - static_cast<std::uint32_t>(yes);
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & m) |
                              (std::bit_cast<std::uint32_t>(b) & ~m));
}

inline F4 f4(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <int A, int B, int C, int D>
inline F4 sh(F4 v) {
  return __builtin_shuffle(v, I4{A, B, C, D});
}
inline F4 bc(float x) { return F4{x, x, x, x}; }
inline F4 vmax4(F4 x) { return x > 0.0f ? x : F4{}; }  // max(x, 0) a lane
inline F4 vmin4(F4 a, F4 b) { return a < b ? a : b; }
inline F4 sqrt4(F4 x) {
#if defined(__SSE__)
  return __builtin_ia32_sqrtps(x);
#else
  return F4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

// a * b, the Hamilton product, as a's components times signed shuffles of b.
inline F4 qmul(F4 a, F4 b) {
  return bc(a[0]) * b + bc(a[1]) * (sh<1, 0, 3, 2>(b) * F4{-1, 1, -1, 1}) +
         bc(a[2]) * (sh<2, 3, 0, 1>(b) * F4{-1, 1, 1, -1}) +
         bc(a[3]) * (sh<3, 2, 1, 0>(b) * F4{-1, -1, 1, 1});
}

// The rotation q v q* = v + w t + u x t with t = 2 u x v, u the vector part, as cross products
// of y z x and z x y forms; c is v's 12-float record (make_batch_rig's one_offset, one_side).
struct F4Rot {
  F4 w, yzx, zxy;
  explicit F4Rot(F4 q) : w(bc(q[0])), yzx(sh<2, 3, 1, 0>(q)), zxy(sh<3, 1, 2, 0>(q)) {}
  F4 apply(const float* c) const {
    const F4 t = yzx * f4(c + 4) - zxy * f4(c + 8);
    return f4(c) + w * t + (yzx * sh<2, 0, 1, 3>(t) - zxy * sh<1, 2, 0, 3>(t));
  }
  F4 apply(F4 v) const {
    const F4 t = 2.0f * (yzx * sh<2, 0, 1, 3>(v) - zxy * sh<1, 2, 0, 3>(v));
    return v + w * t + (yzx * sh<2, 0, 1, 3>(t) - zxy * sh<1, 2, 0, 3>(t));
  }
};

// Rigs up to this many bones keep their bones' results on the stack in one_along.
constexpr int kOneMaxBones = 512;

// The body a one-character kernel places the roots with.
struct LevelBody {
  float t[3], r[4], s;
};
// A block's first lane's body (a block of one character).
inline LevelBody lane0_body(const BlockBody& b) {
  return {{b.t[0][0], b.t[1][0], b.t[2][0]}, {b.r[0][0], b.r[1][0], b.r[2][0], b.r[3][0]}, b.s[0]};
}

// One character along its bones (update_one and, for one character's own arrays, the fallback
// of batch_update_one): CS is the distance between an item's components, W in the block layout
// and 1 in records; an item's are C * CS apart. cmd null: the activations are given.
template <int CS>
void one_along(const BatchRig& rig, const BatchStep& step, const float* cmd, float* act,
               const LevelBody& body, float* start, float* end, float* rot, float* center,
               float* radius, float* mrot) {
  const int M = rig.muscles, B = rig.bones;
  if (cmd != nullptr) {
    // Rising or falling by a bit mask, not a branch: commands cross activations at random, and
    // a mispredicted branch a muscle would cost more than the rest of its work. The rate is
    // exactly rise or fall, as the other kernels pick it.
    const float* const rise = step.rise.data();
    const float* const fall = step.fall.data();
    for (int m = 0; m < M; ++m) {
      const float c = cmd[m * CS], a = act[m * CS];
      act[m * CS] = c + (a - c) * pick(c > a, rise[m], fall[m]);
    }
  }
  const bool muscles = center != nullptr;
  const auto put3 = [](float* p, F4 v) { p[0] = v[0], p[CS] = v[1], p[2 * CS] = v[2]; };
  const auto put4 = [](float* p, F4 v) { p[0] = v[0], p[CS] = v[1], p[2 * CS] = v[2], p[3 * CS] = v[3]; };

  const float scale = body.s;
  const F4 body_q{body.r[0], body.r[1], body.r[2], body.r[3]};
  const F4 body_t{body.t[0], body.t[1], body.t[2], 0.0f};
  // Each bone's world rotation and end, for its children: kept here for rigs up to kOneMaxBones,
  // read back from the output beyond.
  F4 qs[kOneMaxBones], es[kOneMaxBones];
  const bool kept = B <= kOneMaxBones;
  for (int i = 0; i < B; ++i) {
    const int b = rig.one_order[i];
    const int p = rig.bone_parent[b], t = rig.bone_tendon[b];
    F4 q, s;
    if (p < 0) {
      q = body_q;
      const float* r = &rig.bone_root_start[3 * b];
      s = body_t + scale * F4Rot(q).apply(F4{r[0], r[1], r[2], 0.0f});
    } else if (kept) {
      q = qs[p];
      s = es[p];
    } else {
      const float* pq = rot + p * 4 * CS;
      const float* pe = end + p * 3 * CS;
      q = F4{pq[0], pq[CS], pq[2 * CS], pq[3 * CS]};
      s = F4{pe[0], pe[CS], pe[2 * CS], 0.0f};
    }
    if (t >= 0) {
      float net = 0.0f;
      const int first = rig.tendon_muscle_start[t];
      for (int k = first; k < first + rig.tendon_muscle_count[t]; ++k) {
        const int m = rig.tendon_muscles[k];
        net += rig.muscle_sign[m] * act[m * CS];
      }
      // The lane kernel's steps with net in every lane: no branch on its sign, which follows the
      // commands and would be mispredicted half the time.
      const F4 nets{net, -net, net, -net};
      const F4 k = vmin4(vmax4(nets), bc(1.0f));  // (kf, ke, kf, ke): one of the two is zero
      const F4 f = f4(&rig.tendon_factor_rest[4 * t]) + bc(k[0]) * f4(&rig.tendon_factor_flex[4 * t]) +
                   bc(k[1]) * f4(&rig.tendon_factor_ext[4 * t]);
      // (2 sqrt(ab) cos(w/2), -, 2 sqrt(ab) sin(w/2), -), as the lane kernel's ch and sh.
      const F4 cs = sqrt4(vmax4(f * sh<1, 0, 3, 2>(f)));
      const F4 flex = bc(cs[0]) * f4(&rig.tendon_p[4 * t]) + bc(cs[2]) * f4(&rig.tendon_q[4 * t]);
      // Relaxed (or balanced) muscles hold the rest angle exactly.
      q = qmul(q, nets == 0.0f ? F4{1.0f, 0.0f, 0.0f, 0.0f} : flex);
    }
    const F4Rot turn(q);
    const F4 d = turn.apply(&rig.one_offset[12 * b]);
    const F4 e = s + scale * d;
    if (kept) qs[b] = q, es[b] = e;
    put4(rot + b * 4 * CS, q);
    put3(end + b * 3 * CS, e);
    if (start) put3(start + b * 3 * CS, s);

    const int mc = rig.bone_muscle_count[b];
    if (!muscles || mc == 0) continue;
    const F4 mid = s + (0.5f * scale) * d;
    const F4 r = mrot ? qmul(q, f4(&rig.bone_rest_frame[4 * b])) : F4{};
    for (int j = rig.bone_muscle_start[b]; j < rig.bone_muscle_start[b] + mc; ++j) {
      const int m = rig.bone_muscles[j];
      const float rr = scale * (rig.muscle_radius[m] + rig.muscle_radius_bulge[m] * act[m * CS]);
      put3(center + m * 3 * CS, mid + (0.5f * rr) * turn.apply(&rig.one_side[12 * m]));
      radius[m * CS] = rr;
      if (mrot) put4(mrot + m * 4 * CS, r);
    }
  }
}

[[maybe_unused]] void update_one(const BatchRig& rig, const BatchStep& step, std::size_t block,
                                 int /*lanes*/,
                const BatchInput& in, const BatchPose& out, const BlockBody& body) {
  const int M = rig.muscles, B = rig.bones;
  const bool muscles = !out.muscle_center.empty();
  const LevelBody lb = lane0_body(body);
  one_along<W>(rig, step, in.command.empty() ? nullptr : in.command.data() + block * M * W,
               in.activation.data() + block * M * W, lb,
               out.bone_start.empty() ? nullptr : out.bone_start.data() + block * B * 3 * W,
               out.bone_end.data() + block * B * 3 * W, out.bone_rotation.data() + block * B * 4 * W,
               muscles ? out.muscle_center.data() + block * M * 3 * W : nullptr,
               muscles ? out.muscle_radius.data() + block * M * W : nullptr,
               muscles && !out.muscle_rotation.empty() ? out.muscle_rotation.data() + block * M * 4 * W
                                                       : nullptr);
}

// The body of a one-character call, as floats.
inline LevelBody level_body(const BodyTransform& b) {
  return {{static_cast<float>(b.translation.x), static_cast<float>(b.translation.y),
           static_cast<float>(b.translation.z)},
          {static_cast<float>(b.rotation.w), static_cast<float>(b.rotation.x),
           static_cast<float>(b.rotation.y), static_cast<float>(b.rotation.z)},
          static_cast<float>(b.scale)};
}

// batch_update_one where there is no level kernel: along the bones, into records.
[[maybe_unused]] void update_one_records(const BatchRig& rig, const BatchStep& step, const OneInput& in,
                        const OnePose& out) {
  const bool muscles = !out.muscle_center.empty();
  one_along<1>(rig, step, in.command.empty() ? nullptr : in.command.data(), in.activation.data(),
               level_body(in.body), out.bone_start.empty() ? nullptr : out.bone_start.data(),
               out.bone_end.data(), out.bone_rotation.data(),
               muscles ? out.muscle_center.data() : nullptr,
               muscles ? out.muscle_radius.data() : nullptr,
               muscles && !out.muscle_rotation.empty() ? out.muscle_rotation.data() : nullptr);
}

#if SINEW_BATCH_VL == 8 && defined(SINEW_BATCH_PERMUTE)
// The level kernel: one character (lane 0 of block `block`), one depth of the hierarchy a pass,
// a bone a lane (BatchRig::level_*). A bone's parent is in the level above, so its rotation and
// end come from that level's registers by one permute a component; the tendons' flexions, the
// products and the rotations all run 8 bones at a time. Results go to the block layout one float
// at a time, through a vector store and scalar copies (no shuffle port needed).
using VI = int __attribute__((vector_size(VL * sizeof(int))));

inline VI loadi(const int* p) {
  VI v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline V perm(V v, VI lane) { return __builtin_shuffle(v, lane); }
inline V4 perm(const V4& q, VI lane) {
  return {perm(q.w, lane), perm(q.x, lane), perm(q.y, lane), perm(q.z, lane)};
}
inline V3 perm(const V3& v, VI lane) { return {perm(v.x, lane), perm(v.y, lane), perm(v.z, lane)}; }
// v rotated by q, both a lane each, with w = 2v given: three multiply-adds a component.
inline V3 rotate2(const V4& q, const V3& v, const V3& w) {
  const V tx = q.y * w.z - q.z * w.y, ty = q.z * w.x - q.x * w.z, tz = q.x * w.y - q.y * w.x;
  return {v.x + q.w * tx + q.y * tz - q.z * ty, v.y + q.w * ty + q.z * tx - q.x * tz,
          v.z + q.w * tz + q.x * ty - q.y * tx};
}
// a * b with each component as two independent halves: shorter chains down the hierarchy.
inline V4 mul_short(const V4& a, const V4& b) {
  return {(a.w * b.w - a.x * b.x) - (a.y * b.y + a.z * b.z),
          (a.w * b.x + a.x * b.w) + (a.y * b.z - a.z * b.y),
          (a.w * b.y - a.x * b.z) + (a.y * b.w + a.z * b.x),
          (a.w * b.z + a.x * b.y) - (a.y * b.x - a.z * b.w)};
}
// v rotated by q, both a lane each.
inline V3 rotate(const V4& q, const V3& v) {
  const V tx = 2.0f * (q.y * v.z - q.z * v.y);
  const V ty = 2.0f * (q.z * v.x - q.x * v.z);
  const V tz = 2.0f * (q.x * v.y - q.y * v.x);
  return {v.x + q.w * tx + (q.y * tz - q.z * ty), v.y + q.w * ty + (q.z * tx - q.x * tz),
          v.z + q.w * tz + (q.x * ty - q.y * tx)};
}
// The first n lanes of v to base[offset[j] + c * W]: stores to separate cache lines, about one
// a cycle, are most of this kernel's time, so exactly the level's width of them, through a
// jump into a run of stores (a level's width repeats every update, so the jump is predicted).
// (Always inlined: as a call, the jump it makes is no longer one predicted per level.)
template <class F>
[[gnu::always_inline]] inline void first_lanes(int n, F f) {
  switch (n) {
    case 8: f(7); [[fallthrough]];
    case 7: f(6); [[fallthrough]];
    case 6: f(5); [[fallthrough]];
    case 5: f(4); [[fallthrough]];
    case 4: f(3); [[fallthrough]];
    case 3: f(2); [[fallthrough]];
    case 2: f(1); [[fallthrough]];
    case 1: f(0); [[fallthrough]];
    default: break;
  }
}
[[gnu::always_inline]] inline void put(float* base, const int* offset, int n, int c, V v) {
  alignas(32) float lanes[VL];
  store(lanes, v);
  base += c * W;
  first_lanes(n, [&](int j) { base[offset[j]] = lanes[j]; });
}

// The level kernel proper, for either layout (Out: BlockOut or OneOut below). act holds the
// activations `stride` floats apart (cmd too; cmd null: the activations are given).
template <int stride, class Out>
void run_levels(const BatchRig& rig, const BatchStep& step, const float* cmd, float* act,
                const LevelBody& body, Out& out) {
  constexpr int L = BatchRig::kLevelLanes;
  static_assert(L == VL);
  const int M = rig.muscles, T = rig.level_taps;
  // Each activation also goes to its tendon's tap slot and its group's slot, so the levels load
  // them as vectors; slots no muscle fills stay zero (their sign is zero too).
  alignas(32) float tap[BatchRig::kLevelMaxSlots], grouped[BatchRig::kLevelMaxSlots];
  std::memset(tap, 0, sizeof(float) * rig.level_count * T * L);
  std::memset(grouped, 0, sizeof(float) * 2 * rig.group_lane.size());
  const int* const tap_slot = rig.muscle_tap_slot.data();
  const int* const group_slot = rig.muscle_group_slot.data();
  if (cmd != nullptr) {
    // Rising or falling by a bit mask, not a branch (see one_along); vectorised where the
    // activations are contiguous.
    const float* const rise = step.rise.data();
    const float* const fall = step.fall.data();
    for (int m = 0; m < M; ++m) {
      const float c = cmd[m * stride], a = act[m * stride];
      act[m * stride] = c + (a - c) * pick(c > a, rise[m], fall[m]);
    }
  }
  for (int m = 0; m < M; ++m) tap[tap_slot[m]] = grouped[group_slot[m]] = act[m * stride];

  const V scale = splat(body.s);
  const int levels = rig.level_count;
  const auto level_floats = [&](int l) {
    return &rig.level_float[static_cast<std::size_t>(l) * BatchRig::kLevelFloats * L];
  };

  // Three passes, so no long chain waits on another: every tendon's flexion (independent of the
  // hierarchy), then the hierarchy (a permute, a product and a rotation a level), then every
  // muscle (independent of each other once their bones are placed).
  alignas(32) float flexion[BatchRig::kLevelMaxLevels][4][L];
  for (int l = 0; l < levels; ++l) {
    const float* const f = level_floats(l);
    const auto at = [f](int i) { return load(f + i * L); };
    // As the lane kernel makes them; a rigid lane has no taps, so net = 0.
    V net{};
    for (int k = 0; k < T; ++k) {
      const std::size_t i = (static_cast<std::size_t>(l) * T + k) * L;
      net += load(&rig.level_tap_sign[i]) * load(&tap[i]);
    }
    const V kf = vmin(vmax(net, V{}), splat(1.0f)), ke = vmin(vmax(-net, V{}), splat(1.0f));
    const auto factor = [&](int i) { return at(18 + i) + kf * at(22 + i) + ke * at(26 + i); };
    const V ch = vsqrt(vmax(factor(0) * factor(1), V{}));
    const V sh = vsqrt(vmax(factor(2) * factor(3), V{}));
    const auto rest = net == 0.0f;
    store(flexion[l][0], rest ? splat(1.0f) : ch * at(10) + sh * at(14));
    store(flexion[l][1], rest ? V{} : ch * at(11) + sh * at(15));
    store(flexion[l][2], rest ? V{} : ch * at(12) + sh * at(16));
    store(flexion[l][3], rest ? V{} : ch * at(13) + sh * at(17));
  }

  alignas(32) float placed[BatchRig::kLevelMaxLevels][7][L];  // rotation and midpoint a level
  V4 q_above{};  // the level above: rotations and ends, a bone a lane
  V3 e_above{};
  for (int l = 0; l < levels; ++l) {
    const float* const f = level_floats(l);
    const auto at = [f](int i) { return load(f + i * L); };
    V4 q;
    V3 s;
    if (l == 0) {  // the roots: the body's transform
      q = {splat(body.r[0]), splat(body.r[1]), splat(body.r[2]), splat(body.r[3])};
      const V3 r = rotate(q, V3{at(3), at(4), at(5)});
      s = {body.t[0] + scale * r.x, body.t[1] + scale * r.y, body.t[2] + scale * r.z};
    } else {
      if (rig.level_parent_same_lane[l]) {  // a chain going on in its lanes: no permute
        q = q_above;
        s = e_above;
      } else {
        const VI parent = loadi(&rig.level_parent_lane[l * L]);
        q = perm(q_above, parent);
        s = perm(e_above, parent);
      }
    }
    q = mul_short(q, V4{load(flexion[l][0]), load(flexion[l][1]), load(flexion[l][2]),
                        load(flexion[l][3])});
    const V3 d = rotate2(q, V3{at(0), at(1), at(2)}, V3{at(30), at(31), at(32)});
    const V3 e{s.x + scale * d.x, s.y + scale * d.y, s.z + scale * d.z};
    out.bones(rig, l, q, e, s);
    if (out.has_muscles) {  // for the muscle pass: q (it turns the sides, kept in the rest frame)
      const V hs = 0.5f * scale;
      store(placed[l][0], q.w), store(placed[l][1], q.x), store(placed[l][2], q.y);
      store(placed[l][3], q.z);
      store(placed[l][4], s.x + hs * d.x), store(placed[l][5], s.y + hs * d.y);
      store(placed[l][6], s.z + hs * d.z);
      if (out.has_mrot) {  // and the muscles' rotation, where this level's flexion was (it is used)
        const V4 frame = mul(q, V4{at(6), at(7), at(8), at(9)});
        store(flexion[l][0], frame.w), store(flexion[l][1], frame.x);
        store(flexion[l][2], frame.y), store(flexion[l][3], frame.z);
      }
    }
    q_above = q;
    e_above = e;
  }
  if (!out.has_muscles) return;

  const int groups = static_cast<int>(rig.level_group_width.size());
  for (int g = 0; g < groups; ++g) {
    const int l = rig.group_level[g];
    const float* const gf = &rig.group_float[static_cast<std::size_t>(g) * BatchRig::kGroupFloats * L];
    const VI lane = loadi(&rig.group_lane[g * L]);
    const bool same = rig.group_same_lane[g];
    const auto from = [&](int i) { return same ? load(placed[l][i]) : perm(load(placed[l][i]), lane); };
    const V4 q{from(0), from(1), from(2), from(3)};
    const V3 mid{from(4), from(5), from(6)};
    const V3 side = rotate2(q, V3{load(gf), load(gf + L), load(gf + 2 * L)},
                            V3{load(gf + 8 * L), load(gf + 9 * L), load(gf + 10 * L)});
    V4 frame{};
    if (out.has_mrot) {
      const auto framed = [&](int c) { return same ? load(flexion[l][c]) : perm(load(flexion[l][c]), lane); };
      frame = {framed(0), framed(1), framed(2), framed(3)};
    }
    // The first half, then its antagonists on the same side line (half_sign = +-0.5).
    const V rr = scale * (load(gf + 3 * L) + load(gf + 4 * L) * load(&grouped[2 * g * L]));
    const V off = 0.5f * rr;
    out.muscle_group(rig, g, 0, {mid.x + off * side.x, mid.y + off * side.y, mid.z + off * side.z},
                     rr, frame);
    if (rig.group_pairs[g] == 0) continue;
    const V rr2 = scale * (load(gf + 5 * L) + load(gf + 6 * L) * load(&grouped[(2 * g + 1) * L]));
    const V off2 = load(gf + 7 * L) * rr2;
    out.muscle_group(rig, g, 1, {mid.x + off2 * side.x, mid.y + off2 * side.y, mid.z + off2 * side.z},
                     rr2, frame);
  }
}

// The block layout: a level's lanes one float at a time, to lane 0 of their items.
struct BlockOut {
  float *start, *end, *rot, *center, *radius, *mrot;  // start and mrot may be null
  bool has_muscles, has_mrot;
  [[gnu::always_inline]] void bones(const BatchRig& rig, int l, const V4& q, const V3& e,
                                    const V3& s) const {
    const int* const b3 = &rig.level_offset3[l * VL];
    const int* const b4 = &rig.level_offset4[l * VL];
    const int n = rig.level_width[l];
    put(rot, b4, n, 0, q.w), put(rot, b4, n, 1, q.x), put(rot, b4, n, 2, q.y), put(rot, b4, n, 3, q.z);
    put(end, b3, n, 0, e.x), put(end, b3, n, 1, e.y), put(end, b3, n, 2, e.z);
    if (start) put(start, b3, n, 0, s.x), put(start, b3, n, 1, s.y), put(start, b3, n, 2, s.z);
  }
  // Half h of group g (batch.hpp, BatchRig::group_muscle).
  [[gnu::always_inline]] void muscle_group(const BatchRig& rig, int g, int h, const V3& c, V rr,
                                           const V4& r) const {
    const int* const m1 = &rig.group_offset1[h][g * VL];
    const int* const m3 = &rig.group_offset3[h][g * VL];
    const int n = h == 0 ? rig.level_group_width[g] : rig.group_pairs[g];
    put(center, m3, n, 0, c.x), put(center, m3, n, 1, c.y), put(center, m3, n, 2, c.z);
    put(radius, m1, n, 0, rr);
    if (mrot) {
      const int* const m4 = &rig.group_offset4[h][g * VL];
      put(mrot, m4, n, 0, r.w), put(mrot, m4, n, 1, r.x), put(mrot, m4, n, 2, r.y);
      put(mrot, m4, n, 3, r.z);
    }
  }
};

void update_levels(const BatchRig& rig, const BatchStep& step, std::size_t block, int /*lanes*/,
                   const BatchInput& in, const BatchPose& out, const BlockBody& body) {
  const int M = rig.muscles, B = rig.bones;
  const bool muscles = !out.muscle_center.empty();
  BlockOut o;
  o.start = out.bone_start.empty() ? nullptr : out.bone_start.data() + block * B * 3 * W;
  o.end = out.bone_end.data() + block * B * 3 * W;
  o.rot = out.bone_rotation.data() + block * B * 4 * W;
  o.center = muscles ? out.muscle_center.data() + block * M * 3 * W : nullptr;
  o.radius = muscles ? out.muscle_radius.data() + block * M * W : nullptr;
  o.mrot = muscles && !out.muscle_rotation.empty() ? out.muscle_rotation.data() + block * M * 4 * W
                                                   : nullptr;
  o.has_muscles = muscles;
  o.has_mrot = o.mrot != nullptr;
  const LevelBody lb = lane0_body(body);
  run_levels<W>(rig, step, in.command.empty() ? nullptr : in.command.data() + block * M * W,
                in.activation.data() + block * M * W, lb, o);
}

// One character's own arrays (batch_update_one): each item's components together, so a level's
// lanes are transposed to records, and each record is one store.
struct OneOut {
  float *start, *end, *rot, *center, *radius, *mrot;  // start and mrot may be null
  bool has_muscles, has_mrot;

  // Lanes of a, b, c, d as 4-float records: record j is half j >> 2 of r[j & 3].
  static void transpose(V a, V b, V c, V d, V (&r)[4]) {
    const VI lo{0, 8, 1, 9, 4, 12, 5, 13}, hi{2, 10, 3, 11, 6, 14, 7, 15};
    const VI lo2{0, 1, 8, 9, 4, 5, 12, 13}, hi2{2, 3, 10, 11, 6, 7, 14, 15};
    const V t0 = __builtin_shuffle(a, b, lo), t1 = __builtin_shuffle(a, b, hi);
    const V t2 = __builtin_shuffle(c, d, lo), t3 = __builtin_shuffle(c, d, hi);
    r[0] = __builtin_shuffle(t0, t2, lo2), r[1] = __builtin_shuffle(t0, t2, hi2);
    r[2] = __builtin_shuffle(t1, t3, lo2), r[3] = __builtin_shuffle(t1, t3, hi2);
  }
  static F4 record(const V (&r)[4], int j) {
    return j < 4 ? __builtin_shufflevector(r[j], r[j], 0, 1, 2, 3)
                 : __builtin_shufflevector(r[j - 4], r[j - 4], 4, 5, 6, 7);
  }
  // x y z of v to p[0..2], p[3] untouched.
  static void store_point(float* p, F4 v) {
#ifdef SINEW_BATCH_MASK512
    __builtin_ia32_storeups128_mask(p, v, 0x7);
#else
    __builtin_ia32_maskstoreps(reinterpret_cast<F4*>(p), I4{-1, -1, -1, 0}, v);
#endif
  }
  [[gnu::always_inline]] static void quads(float* dst, const int* item, int n, const V4& q) {
    V r[4];
    transpose(q.w, q.x, q.y, q.z, r);
    first_lanes(n, [&](int j) {
      const F4 v = record(r, j);
      std::memcpy(dst + 4 * item[j], &v, 16);
    });
  }
  [[gnu::always_inline]] static void points(float* dst, const int* item, int n, const V3& v) {
    V r[4];
    transpose(v.x, v.y, v.z, v.z, r);
    first_lanes(n, [&](int j) { store_point(dst + 3 * item[j], record(r, j)); });
  }

  [[gnu::always_inline]] void bones(const BatchRig& rig, int l, const V4& q, const V3& e,
                                    const V3& s) const {
    const int* const bone = &rig.level_bone[l * VL];
    const int n = rig.level_width[l];
    quads(rot, bone, n, q);
    points(end, bone, n, e);
    if (start) points(start, bone, n, s);
  }
  [[gnu::always_inline]] void muscle_group(const BatchRig& rig, int g, int h, const V3& c, V rr,
                                           const V4& r) const {
    const int* const muscle = &rig.group_muscle[h][g * VL];
    const int n = h == 0 ? rig.level_group_width[g] : rig.group_pairs[g];
    points(center, muscle, n, c);
    alignas(32) float lanes[VL];
    store(lanes, rr);
    first_lanes(n, [&](int j) { radius[muscle[j]] = lanes[j]; });
    if (mrot) quads(mrot, muscle, n, r);
  }
};

void update_one_levels(const BatchRig& rig, const BatchStep& step, const OneInput& in,
                       const OnePose& out) {
  const bool muscles = !out.muscle_center.empty();
  OneOut o;
  o.start = out.bone_start.empty() ? nullptr : out.bone_start.data();
  o.end = out.bone_end.data();
  o.rot = out.bone_rotation.data();
  o.center = muscles ? out.muscle_center.data() : nullptr;
  o.radius = muscles ? out.muscle_radius.data() : nullptr;
  o.mrot = muscles && !out.muscle_rotation.empty() ? out.muscle_rotation.data() : nullptr;
  o.has_muscles = muscles;
  o.has_mrot = o.mrot != nullptr;
  const LevelBody lb = level_body(in.body);
  run_levels<1>(rig, step, in.command.empty() ? nullptr : in.command.data(), in.activation.data(),
                lb, o);
}
#endif

// The first `lanes` characters (a multiple of VL, at most W) of block `block`.
template <int... Ns>
void update_some(std::integer_sequence<int, Ns...>, const BatchRig& rig, const BatchStep& step,
                 std::size_t block, int lanes, const BatchInput& in, const BatchPose& out,
                 const BlockBody& body) {
  ((lanes == (Ns + 1) * VL ? update_lanes<Ns + 1>(rig, step, block, in, out, body) : void()), ...);
}

[[maybe_unused]] void update_block(const BatchRig& rig, const BatchStep& step, std::size_t block, int lanes,
                  const BatchInput& in, const BatchPose& out, const BlockBody& body) {
  update_some(std::make_integer_sequence<int, W / VL>{}, rig, step, block, lanes, in, out, body);
}
