// The batch kernels' level kernel, for 8-lane vectors with permutes: part of batch_kernel.inc
// (included there, once per instruction set).

#if SINEW_BATCH_VL == 8 && defined(SINEW_BATCH_PERMUTE)
// The level kernel: one character (lane 0 of block `block`), one depth of the hierarchy a pass,
// a bone a lane (BatchTables::level_*). A bone's parent is in the level above, so its rotation and
// end come from that level's registers by one permute a component; the tendons' flexions, the
// products and the rotations all run 8 bones at a time. Results go to the block layout one float
// at a time, through a vector store and scalar copies (no shuffle port needed).
using VI = int __attribute__((vector_size(VL * sizeof(int))));

inline VI loadi(const int* p) {
  VI v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// v's lanes picked by lane: GCC's generic permute (it may fold it into AVX-512's two-source
// permutes); clang has none for vector extensions, so there AVX2's vpermps by its builtin.
#if defined(__clang__)
inline V perm(V v, VI lane) { return __builtin_ia32_permvarsf256(v, lane); }
#else
inline V perm(V v, VI lane) { return __builtin_shuffle(v, lane); }
#endif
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

// One slot of a level's joints, before any cone: the half-angle h of its swings and twists (and
// of its bends in a cone) and its bends' flexion quaternions.
struct SlotTurn {
  V h;
  V4 bend;
};

// Slot d of level l: its net activations from the taps, then only the kinds it holds
// (BatchTables::level_mix), each as the lane kernel makes it.
[[gnu::always_inline]] inline SlotTurn slot_turn(const BatchTables& rig, int l, int d, const float* tap) {
  constexpr int L = BatchTables::kLevelLanes, N = BatchTables::kDofFloats;
  const int S = rig.level_slots, T = rig.level_taps, mix = rig.level_mix[l * S + d];
  const float* const g = &rig.level_dof_float[(static_cast<std::size_t>(l) * S + d) * N * L];
  const auto at = [g](int i) { return load(g + i * L); };
  V net{};  // a rigid lane, or an empty slot, has no taps: net = 0
  for (int k = 0; k < T; ++k) {
    const std::size_t i = ((static_cast<std::size_t>(l) * S + d) * T + k) * L;
    net += load(&rig.level_tap_sign[i]) * load(&tap[i]);
  }
  const V kf = vmin(vmax(net, V{}), splat(1.0f)), ke = vmin(vmax(-net, V{}), splat(1.0f));
  SlotTurn s{(mix & 2) ? kf * at(20) + ke * at(21) : V{}, {splat(1.0f), V{}, V{}, V{}}};
  if (!(mix & 1)) return s;
  const auto factor = [&](int i) { return at(8 + i) + kf * at(12 + i) + ke * at(16 + i); };
  const V ch = vsqrt(vmax(factor(0) * factor(1), V{}));
  const V sh = vsqrt(vmax(factor(2) * factor(3), V{}));
  const auto rest = net == 0.0f;
  s.bend = {rest ? splat(1.0f) : ch * at(0) + sh * at(4), rest ? V{} : ch * at(1) + sh * at(5),
            rest ? V{} : ch * at(2) + sh * at(6), rest ? V{} : ch * at(3) + sh * at(7)};
  if (mix & 8) {  // a bend in a cone: its half-flexion, for the cone
    const V hb = rest ? V{} : at(22) - atan_pos(sh, ch);
    s.h = at(26) != 0.0f ? s.h : hb;
  }
  return s;
}

// q times slot d's turn (q null: the turn alone): (cos h, axis sin h) where a half-angle rules
// (a swing or twist, or any turn in a cone), the bend's quaternion elsewhere; as a signed shuffle
// of q where every turn of the slot is about the same coordinate axis (BatchTables::level_axis).
[[gnu::always_inline]] inline V4 times_turn(const BatchTables& rig, int l, int d, const SlotTurn& s,
                                            V cone, const V4* q) {
  constexpr int L = BatchTables::kLevelLanes, N = BatchTables::kDofFloats;
  const int S = rig.level_slots, mix = rig.level_mix[l * S + d], kind = rig.level_axis[l * S + d];
  const float* const g = &rig.level_dof_float[(static_cast<std::size_t>(l) * S + d) * N * L];
  const auto at = [g](int i) { return load(g + i * L); };
  V4 f = s.bend;
  if (mix & ~1) {
    V c, sn;
    half_sincos(s.h, c, sn);
    const V4 a{c, sn * at(23), sn * at(24), sn * at(25)};
    if (!(mix & 1)) {
      f = a;
    } else {
      const auto angle = (at(26) != 0.0f) | (d < 2 ? cone > 0.0f : cone < 0.0f);
      f = {angle ? a.w : f.w, angle ? a.x : f.x, angle ? a.y : f.y, angle ? a.z : f.z};
    }
  }
  if (q == nullptr) return f;
  if (kind < 0) return mul(*q, f);
  const V w = f.w, sa = kind == 0 ? f.x : kind == 1 ? f.y : f.z;
  const V4 e = kind == 0   ? V4{-q->x, q->w, q->z, -q->y}
               : kind == 1 ? V4{-q->y, -q->z, q->w, q->x}
                           : V4{-q->z, q->y, -q->x, q->w};
  return {w * q->w + sa * e.w, w * q->x + sa * e.x, w * q->y + sa * e.y, w * q->z + sa * e.z};
}

// Level l's joints' turns, a lane a bone, into out (w, x, y, z, L floats each): the product of
// each joint's turns in order (identity for a rigid bone), a cone first scaling its two
// half-angles onto its edge where they pass it. A level of hinges takes the hinge kernel's steps
// exactly.
[[gnu::always_inline]] inline void level_turns(const BatchTables& rig, int l, const float* tap, float* out) {
  constexpr int L = BatchTables::kLevelLanes;
  const int S = rig.level_slots, D = rig.level_dofs[l];
  const auto put4 = [out](const V4& f) {
    store(out, f.w), store(out + L, f.x), store(out + 2 * L, f.y), store(out + 3 * L, f.z);
  };
  if (D <= 1 && (rig.level_mix[l * S] & ~1) == 0) {  // hinges (and rigid bones)
    put4(slot_turn(rig, l, 0, tap).bend);
    return;
  }
  SlotTurn s0 = slot_turn(rig, l, 0, tap), s1{}, s2{};
  if (D > 1) s1 = slot_turn(rig, l, 1, tap);
  if (D > 2) s2 = slot_turn(rig, l, 2, tap);
  const V cone = load(&rig.level_float[(static_cast<std::size_t>(l) * BatchTables::kLevelFloats + 13) * L]);
  if (rig.level_mix[l * S] & 4) {
    const V r2 = s0.h * s0.h + s1.h * s1.h;
    const V k = ((cone > 0.0f) & (r2 > cone * cone)) ? cone / vsqrt(vmax(r2, splat(kSqrtFloor))) : splat(1.0f);
    s0.h *= k;
    s1.h *= k;
  }
  V4 local = times_turn(rig, l, 0, s0, cone, nullptr);
  if (D > 1) local = times_turn(rig, l, 1, s1, cone, &local);
  if (D > 2) local = times_turn(rig, l, 2, s2, cone, &local);
  put4(local);
}

// The level kernel proper, for either layout (Out: BlockOut or OneOut below). act holds the
// activations `stride` floats apart (cmd too; cmd null: the activations are given).
template <int stride, class Out>
void run_levels(const BatchTables& rig, const BatchStep& step, const float* cmd, float* act,
                const LevelBody& body, Out& out) {
  constexpr int L = BatchTables::kLevelLanes;
  static_assert(L == VL);
  const int M = rig.muscles, T = rig.level_taps;
  // Each activation also goes to its tendon's tap slot and its group's slot, so the levels load
  // them as vectors; slots no muscle fills stay zero (their sign is zero too).
  alignas(32) float tap[BatchTables::kLevelMaxSlots], grouped[BatchTables::kLevelMaxSlots];
  std::memset(tap, 0, sizeof(float) * rig.level_count * rig.level_slots * T * L);
  std::memset(grouped, 0, sizeof(float) * 2 * rig.group_lane.size());
  const int* const tap_slot = rig.muscle_tap_slot.data();
  const int* const group_slot = rig.muscle_group_slot.data();
  if (cmd != nullptr) advance_one<stride>(step, M, cmd, act);
  // One scalar store each: vectorised, this loop becomes scatters, which cost AMD's CPUs (Zen 4
  // and 5) far more than the stores (the empty asm keeps the vectoriser out).
  for (int m = 0; m < M; ++m) {
    float a = act[m * stride];
#if defined(__x86_64__) || defined(__i386__)
    __asm__("" : "+x"(a));  // (the level kernel is x86 only: AVX2's permutes)
#endif
    tap[tap_slot[m]] = grouped[group_slot[m]] = a;
  }

  const V scale = splat(body.s);
  const int levels = rig.level_count;
  const auto level_floats = [&](int l) {
    return &rig.level_float[static_cast<std::size_t>(l) * BatchTables::kLevelFloats * L];
  };

  // Three passes, so no long chain waits on another: every joint's turn (independent of the
  // hierarchy), then the hierarchy (a permute, a product and a rotation a level), then every
  // muscle (independent of each other once their bones are placed).
  alignas(32) float flexion[BatchTables::kLevelMaxLevels][4][L];
  for (int l = 0; l < levels; ++l) level_turns(rig, l, tap, flexion[l][0]);

  alignas(32) float placed[BatchTables::kLevelMaxLevels][7][L];  // rotation and midpoint a level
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
    const V3 d = rotate2(q, V3{at(0), at(1), at(2)}, V3{at(10), at(11), at(12)});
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
    const float* const gf = &rig.group_float[static_cast<std::size_t>(g) * BatchTables::kGroupFloats * L];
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
  [[gnu::always_inline]] void bones(const BatchTables& rig, int l, const V4& q, const V3& e,
                                    const V3& s) const {
    const int* const b3 = &rig.level_offset3[l * VL];
    const int* const b4 = &rig.level_offset4[l * VL];
    const int n = rig.level_width[l];
    put(rot, b4, n, 0, q.w), put(rot, b4, n, 1, q.x), put(rot, b4, n, 2, q.y), put(rot, b4, n, 3, q.z);
    put(end, b3, n, 0, e.x), put(end, b3, n, 1, e.y), put(end, b3, n, 2, e.z);
    if (start) put(start, b3, n, 0, s.x), put(start, b3, n, 1, s.y), put(start, b3, n, 2, s.z);
  }
  // Half h of group g (BatchTables::group_muscle).
  [[gnu::always_inline]] void muscle_group(const BatchTables& rig, int g, int h, const V3& c, V rr,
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

void update_levels(const BatchTables& rig, const BatchStep& step, std::size_t block, int /*lanes*/,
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
    // Constant indices into the pair (8 and up: the second), unpacks of 32- then 64-bit halves.
#define SINEW_LO(x, y) __builtin_shufflevector(x, y, 0, 8, 1, 9, 4, 12, 5, 13)
#define SINEW_HI(x, y) __builtin_shufflevector(x, y, 2, 10, 3, 11, 6, 14, 7, 15)
#define SINEW_LO2(x, y) __builtin_shufflevector(x, y, 0, 1, 8, 9, 4, 5, 12, 13)
#define SINEW_HI2(x, y) __builtin_shufflevector(x, y, 2, 3, 10, 11, 6, 7, 14, 15)
    const V t0 = SINEW_LO(a, b), t1 = SINEW_HI(a, b);
    const V t2 = SINEW_LO(c, d), t3 = SINEW_HI(c, d);
    r[0] = SINEW_LO2(t0, t2), r[1] = SINEW_HI2(t0, t2);
    r[2] = SINEW_LO2(t1, t3), r[3] = SINEW_HI2(t1, t3);
#undef SINEW_LO
#undef SINEW_HI
#undef SINEW_LO2
#undef SINEW_HI2
  }
  static F4 record(const V (&r)[4], int j) {
    return j < 4 ? __builtin_shufflevector(r[j], r[j], 0, 1, 2, 3)
                 : __builtin_shufflevector(r[j - 4], r[j - 4], 4, 5, 6, 7);
  }
  // x y z of v to p[0..2], p[3] untouched.
  static void store_point(float* p, F4 v) {
#if defined(SINEW_BATCH_MASK512) && defined(__clang__)
    __builtin_ia32_storeups128_mask(reinterpret_cast<F4*>(p), v, 0x7);  // clang's form
#elif defined(SINEW_BATCH_MASK512)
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

  [[gnu::always_inline]] void bones(const BatchTables& rig, int l, const V4& q, const V3& e,
                                    const V3& s) const {
    const int* const bone = &rig.level_bone[l * VL];
    const int n = rig.level_width[l];
    quads(rot, bone, n, q);
    points(end, bone, n, e);
    if (start) points(start, bone, n, s);
  }
  [[gnu::always_inline]] void muscle_group(const BatchTables& rig, int g, int h, const V3& c, V rr,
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

void update_one_levels(const BatchTables& rig, const BatchStep& step, const OneInput& in,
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
