// The batch kernels' one-character kernel, and what the level kernel shares with it: part of
// batch_kernel.inc (included there, once per instruction set).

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
// v's lanes A B C D, by constant indices (__builtin_shufflevector: GCC 12 and clang both take it).
template <int A, int B, int C, int D>
inline F4 sh(F4 v) {
  return __builtin_shufflevector(v, v, A, B, C, D);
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

// One character's activations, `stride` floats apart (the commands too), rising or falling by a
// bit mask, not a branch: commands cross activations at random, and a mispredicted branch a
// muscle would cost more than the rest of its work. The rate is exactly rise or fall, as the
// lane kernel picks it; vectorised where the activations are contiguous (stride 1).
template <int stride>
[[gnu::always_inline]] inline void advance_one(const BatchStep& step, int M, const float* cmd,
                                               float* act) {
  const float* const rise = step.rise.data();
  const float* const fall = step.fall.data();
  for (int m = 0; m < M; ++m) {
    const float c = cmd[m * stride], a = act[m * stride];
    act[m * stride] = c + (a - c) * pick(c > a, rise[m], fall[m]);
  }
}

// Bend t's flexion quaternion at net activation net: the lane kernel's steps with net in every
// lane, no branch on its sign, which follows the commands and would be mispredicted half the time.
[[gnu::always_inline]] inline F4 bend_one(const BatchTables& rig, int t, float net) {
  const F4 nets{net, -net, net, -net};
  const F4 k = vmin4(vmax4(nets), bc(1.0f));  // (kf, ke, kf, ke): one of the two is zero
  const F4 f = f4(&rig.tendon_factor_rest[4 * t]) + bc(k[0]) * f4(&rig.tendon_factor_flex[4 * t]) +
               bc(k[1]) * f4(&rig.tendon_factor_ext[4 * t]);
  // (2 sqrt(ab) cos(w/2), -, 2 sqrt(ab) sin(w/2), -), as the lane kernel's ch and sh.
  const F4 cs = sqrt4(vmax4(f * sh<1, 0, 3, 2>(f)));
  const F4 flex = bc(cs[0]) * f4(&rig.tendon_p[4 * t]) + bc(cs[2]) * f4(&rig.tendon_q[4 * t]);
  // Relaxed (or balanced) muscles hold the rest angle exactly.
  return nets == 0.0f ? F4{1.0f, 0.0f, 0.0f, 0.0f} : flex;
}

// Half of tendon t's flexion at net, radians: half_flexion's steps for one character.
inline float half_flexion_one(const BatchTables& rig, int t, float net) {
  const float kf = std::min(std::max(net, 0.0f), 1.0f), ke = std::min(std::max(-net, 0.0f), 1.0f);
  const float* turn = &rig.tendon_turn[4 * t];
  if (rig.tendon_linear[t]) return kf * turn[0] + ke * turn[1];
  if (net == 0.0f) return 0.0f;
  const F4 f = f4(&rig.tendon_factor_rest[4 * t]) + bc(kf) * f4(&rig.tendon_factor_flex[4 * t]) +
               bc(ke) * f4(&rig.tendon_factor_ext[4 * t]);
  const F4 cs = sqrt4(vmax4(f * sh<1, 0, 3, 2>(f)));
  return turn[2] - atan_pos(cs[2], cs[0]);
}

// q turned by tendon t's half-flexion h: q (cos h, axis sin h).
inline F4 turned_one(const BatchTables& rig, F4 q, float h, int t) {
  float c, s;
  half_sincos(h, c, s);
  return qmul(q, F4{c, 0.0f, 0.0f, 0.0f} + bc(s) * sh<3, 0, 1, 2>(f4(&rig.tendon_axis[4 * t])));
}

// q turned by bone b's joint of several turns: joint_turned's steps for one character.
template <class NetOf>
inline F4 joint_one(const BatchTables& rig, int b, F4 q, NetOf net_of) {
  const int* const dofs = &rig.bone_dofs[rig.bone_dof_start[b]];
  const int n = rig.bone_dof_count[b];
  int d = 0;
  if (const float cone = rig.bone_cone[b]; cone > 0.0f) {
    const float h0 = half_flexion_one(rig, dofs[0], net_of(dofs[0]));
    const float h1 = half_flexion_one(rig, dofs[1], net_of(dofs[1]));
    const float r2 = h0 * h0 + h1 * h1;
    const float k = r2 > cone * cone ? cone / std::sqrt(r2) : 1.0f;
    q = turned_one(rig, turned_one(rig, q, h0 * k, dofs[0]), h1 * k, dofs[1]);
    d = 2;
  }
  for (; d < n; ++d) {
    const int t = dofs[d];
    const float net = net_of(t);
    q = rig.tendon_linear[t] ? turned_one(rig, q, half_flexion_one(rig, t, net), t)
                             : qmul(q, bend_one(rig, t, net));
  }
  return q;
}

// One character along its bones (update_one and, for one character's own arrays, the fallback
// of batch_update_one): CS is the distance between an item's components, W in the block layout
// and 1 in records; an item's are C * CS apart. cmd null: the activations are given.
template <int CS>
void one_along(const BatchTables& rig, const BatchStep& step, const float* cmd, float* act,
               const LevelBody& body, float* start, float* end, float* rot, float* center,
               float* radius, float* mrot) {
  const int M = rig.muscles, B = rig.bones;
  if (cmd != nullptr) advance_one<CS>(step, M, cmd, act);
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
    const auto net_of = [&](int u) {
      float net = 0.0f;
      const int first = rig.tendon_muscle_start[u];
      for (int k = first; k < first + rig.tendon_muscle_count[u]; ++k) {
        const int m = rig.tendon_muscles[k];
        net += rig.muscle_sign[m] * act[m * CS];
      }
      return net;
    };
    if (t >= 0 && rig.bone_hinge[b]) {
      q = qmul(q, bend_one(rig, t, net_of(t)));
    } else if (t >= 0) {
      q = joint_one(rig, b, q, net_of);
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

[[maybe_unused]] void update_one(const BatchTables& rig, const BatchStep& step, std::size_t block,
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
[[maybe_unused]] void update_one_records(const BatchTables& rig, const BatchStep& step, const OneInput& in,
                        const OnePose& out) {
  const bool muscles = !out.muscle_center.empty();
  one_along<1>(rig, step, in.command.empty() ? nullptr : in.command.data(), in.activation.data(),
               level_body(in.body), out.bone_start.empty() ? nullptr : out.bone_start.data(),
               out.bone_end.data(), out.bone_rotation.data(),
               muscles ? out.muscle_center.data() : nullptr,
               muscles ? out.muscle_radius.data() : nullptr,
               muscles && !out.muscle_rotation.empty() ? out.muscle_rotation.data() : nullptr);
}
