#include "sinew/batch.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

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

// One block's body transforms, lane by lane.
struct BlockBody {
  float t[3][W];  // translation
  float r[4][W];  // rotation w x y z
  float s[W];     // scale
};

void load_body(std::span<const BodyTransform> body, int first, int characters, BlockBody& out) {
  for (int l = 0; l < W; ++l) {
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
}

// v rotated by the unit quaternion (w, x, y, z): v + w t + u x t with t = 2 u x v.
inline void rotate(float w, float x, float y, float z, float vx, float vy, float vz, float& ox,
                   float& oy, float& oz) {
  const float tx = 2.0f * (y * vz - z * vy);
  const float ty = 2.0f * (z * vx - x * vz);
  const float tz = 2.0f * (x * vy - y * vx);
  ox = vx + w * tx + (y * tz - z * ty);
  oy = vy + w * ty + (z * tx - x * tz);
  oz = vz + w * tz + (x * ty - y * tx);
}

// One block of characters, one rig item at a time, lanes innermost. Every lane loop is
// straight-line code with selects, so GCC turns each into a few vector instructions. L is how
// many of the block's W lanes are computed: W for full blocks, fewer for a last, partial block
// (one character alone is not charged for eight).
template <int L>
void update_block(const BatchRig& rig, const BatchStep& step, std::size_t block,
                  const BatchInput& in, const BatchPose& out, const BlockBody& body) {
  const int M = rig.muscles, B = rig.bones;
  float* __restrict act = in.activation.data() + block * M * W;

  // Activations: the exact first-order response, its exp worked out per muscle in make_batch_step.
  if (!in.command.empty()) {
    const float* __restrict cmd = in.command.data() + block * M * W;
    for (int m = 0; m < M; ++m) {
      const float rise = step.rise[m], fall = step.fall[m];
      float* __restrict a = act + m * W;
      const float* __restrict c = cmd + m * W;
      for (int l = 0; l < L; ++l) {
        const float e = c[l] > a[l] ? rise : fall;
        a[l] = c[l] + (a[l] - c[l]) * e;
      }
    }
  }

  float* const start = out.bone_start.data() + block * B * 3 * W;
  float* const end = out.bone_end.data() + block * B * 3 * W;
  float* const rot = out.bone_rotation.data() + block * B * 4 * W;
  for (int b = 0; b < B; ++b) {
    const int p = rig.bone_parent[b];
    const int t = rig.bone_tendon[b];
    float* __restrict qo = rot + b * 4 * W;
    float* __restrict so = start + b * 3 * W;
    float* __restrict eo = end + b * 3 * W;

    // The parent's world rotation and this bone's start: the body's for a root.
    if (p < 0) {
      const float rx = rig.bone_root_start[3 * b], ry = rig.bone_root_start[3 * b + 1],
                  rz = rig.bone_root_start[3 * b + 2];
      for (int l = 0; l < L; ++l) {
        float x, y, z;
        rotate(body.r[0][l], body.r[1][l], body.r[2][l], body.r[3][l], rx, ry, rz, x, y, z);
        so[0 * W + l] = body.t[0][l] + body.s[l] * x;
        so[1 * W + l] = body.t[1][l] + body.s[l] * y;
        so[2 * W + l] = body.t[2][l] + body.s[l] * z;
        for (int c = 0; c < 4; ++c) qo[c * W + l] = body.r[c][l];
      }
    } else {
      const float* __restrict qp = rot + p * 4 * W;
      const float* __restrict ep = end + p * 3 * W;
      for (int c = 0; c < 4; ++c) {
        for (int l = 0; l < L; ++l) qo[c * W + l] = qp[c * W + l];
      }
      for (int c = 0; c < 3; ++c) {
        for (int l = 0; l < L; ++l) so[c * W + l] = ep[c * W + l];
      }
    }

    // The tendon turns this bone by its flexion about its axis, composed after the parent's turn.
    if (t >= 0) {
      float net[W] = {};
      const int first = rig.tendon_muscle_start[t];
      for (int k = first; k < first + rig.tendon_muscle_count[t]; ++k) {
        const int m = rig.tendon_muscles[k];
        const float sign = rig.muscle_sign[m];
        const float* __restrict a = act + m * W;
        for (int l = 0; l < L; ++l) net[l] += sign * a[l];
      }
      // Per-tendon constants in locals, so the lane loop has no loads to predicate.
      float fr[4], ff[4], fe[4], P[4], Q[4];
      for (int c = 0; c < 4; ++c) {
        fr[c] = rig.tendon_factor_rest[4 * t + c];
        ff[c] = rig.tendon_factor_flex[4 * t + c];
        fe[c] = rig.tendon_factor_ext[4 * t + c];
        P[c] = rig.tendon_p[4 * t + c];
        Q[c] = rig.tendon_q[4 * t + c];
      }
      for (int l = 0; l < L; ++l) {
        const float n = net[l];
        const float k = std::min(std::abs(n), 1.0f);
        const float j = 1.0f - k;
        // One of kf, ke is exactly zero: the interpolation toward the limit the net points to.
        const float kf = n >= 0.0f ? k : 0.0f;
        const float ke = n >= 0.0f ? 0.0f : k;
        const float f0 = j * fr[0] + kf * ff[0] + ke * fe[0];
        const float f1 = j * fr[1] + kf * ff[1] + ke * fe[1];
        const float f2 = j * fr[2] + kf * ff[2] + ke * fe[2];
        const float f3 = j * fr[3] + kf * ff[3] + ke * fe[3];
        const float ch = std::sqrt(f0 * f1);  // 2 sqrt(ab) cos(w/2)
        const float sh = std::sqrt(f2 * f3);  // 2 sqrt(ab) sin(w/2)
        // Relaxed (or balanced) muscles hold the rest angle exactly, as solve_tendons does.
        const bool rest = n == 0.0f;
        const float fw = rest ? 1.0f : ch * P[0] + sh * Q[0];
        const float fx = rest ? 0.0f : ch * P[1] + sh * Q[1];
        const float fy = rest ? 0.0f : ch * P[2] + sh * Q[2];
        const float fz = rest ? 0.0f : ch * P[3] + sh * Q[3];
        const float qw = qo[l], qx = qo[W + l], qy = qo[2 * W + l], qz = qo[3 * W + l];
        const float nw = qw * fw - qx * fx - qy * fy - qz * fz;
        const float nx = qw * fx + qx * fw + qy * fz - qz * fy;
        const float ny = qw * fy - qx * fz + qy * fw + qz * fx;
        const float nz = qw * fz + qx * fy - qy * fx + qz * fw;
        // Both factors are unit to a few ulps, so one Newton step from 1 normalises exactly
        // enough, with no sqrt or division.
        const float g = 1.5f - 0.5f * (nw * nw + nx * nx + ny * ny + nz * nz);
        qo[l] = nw * g;
        qo[W + l] = nx * g;
        qo[2 * W + l] = ny * g;
        qo[3 * W + l] = nz * g;
      }
    }

    const float vx = rig.bone_offset[3 * b], vy = rig.bone_offset[3 * b + 1],
                vz = rig.bone_offset[3 * b + 2];
    for (int l = 0; l < L; ++l) {
      float x, y, z;
      rotate(qo[l], qo[W + l], qo[2 * W + l], qo[3 * W + l], vx, vy, vz, x, y, z);
      eo[l] = so[l] + body.s[l] * x;
      eo[W + l] = so[W + l] + body.s[l] * y;
      eo[2 * W + l] = so[2 * W + l] + body.s[l] * z;
    }
  }

  if (out.muscle_center.empty()) return;
  float* const center = out.muscle_center.data() + block * M * 3 * W;
  float* const mrot = out.muscle_rotation.data() + block * M * 4 * W;
  float* const radii = out.muscle_radii.data() + block * M * 3 * W;
  for (int m = 0; m < M; ++m) {
    const int b = rig.muscle_bone[m];
    const float* __restrict so = start + b * 3 * W;
    const float* __restrict eo = end + b * 3 * W;
    const float* __restrict q = rot + b * 4 * W;
    const float* __restrict a = act + m * W;
    float* __restrict co = center + m * 3 * W;
    float* __restrict ro = mrot + m * 4 * W;
    float* __restrict ra = radii + m * 3 * W;
    float f[4];
    for (int c = 0; c < 4; ++c) f[c] = rig.bone_rest_frame[4 * b + c];
    const float half = rig.bone_half_length[b], radius = rig.muscle_radius[m],
                bulge = rig.muscle_bulge[m];
    for (int c = 0; c < 3; ++c) {
      for (int l = 0; l < L; ++l) co[c * W + l] = 0.5f * (so[c * W + l] + eo[c * W + l]);
    }
    for (int l = 0; l < L; ++l) {
      const float qw = q[l], qx = q[W + l], qy = q[2 * W + l], qz = q[3 * W + l];
      ro[l] = qw * f[0] - qx * f[1] - qy * f[2] - qz * f[3];
      ro[W + l] = qw * f[1] + qx * f[0] + qy * f[3] - qz * f[2];
      ro[2 * W + l] = qw * f[2] - qx * f[3] + qy * f[0] + qz * f[1];
      ro[3 * W + l] = qw * f[3] + qx * f[2] - qy * f[1] + qz * f[0];
      const float r = body.s[l] * radius * (1.0f + bulge * a[l]);
      ra[l] = body.s[l] * half;
      ra[W + l] = r;
      ra[2 * W + l] = r;
    }
  }
}

}  // namespace

BatchRig make_batch_rig(const Rig& rig) {
  BatchRig r;
  r.bones = rig.bone_count();
  r.tendons = rig.tendon_count();
  r.muscles = rig.muscle_count();
  r.bone_parent = rig.bone_parent;
  r.bone_tendon = rig.bone_tendon;
  for (int b = 0; b < r.bones; ++b) {
    const Vec3 o = rig.bone_rest_end[b] - rig.bone_rest_start[b];
    const Vec3& s = rig.bone_rest_start[b];
    const Quat& f = rig.bone_rest_frame[b];
    push(r.bone_offset, {o.x, o.y, o.z});
    push(r.bone_root_start, {s.x, s.y, s.z});
    push(r.bone_rest_frame, {f.w, f.x, f.y, f.z});
    push(r.bone_half_length, {0.5 * rig.bone_length[b]});
  }
  for (int t = 0; t < r.tendons; ++t) {
    const double a = rig.tendon_a[t], b = rig.tendon_b[t];
    for (auto [c, v] : {std::pair{rig.tendon_rest_length[t], &r.tendon_factor_rest},
                        std::pair{rig.tendon_min_length[t], &r.tendon_factor_flex},
                        std::pair{rig.tendon_max_length[t], &r.tendon_factor_ext}}) {
      const std::array<double, 4> f = factors(a, b, c);
      push(*v, {f[0], f[1], f[2], f[3]});
    }
    const double h = 0.5 * rig.tendon_rest_angle[t];
    const double inv = 1.0 / (2.0 * std::sqrt(a * b));
    const double cr = std::cos(h) * inv, sr = std::sin(h) * inv;
    const Vec3& ax = rig.tendon_axis[t];
    push(r.tendon_p, {cr, ax.x * sr, ax.y * sr, ax.z * sr});
    push(r.tendon_q, {sr, -ax.x * cr, -ax.y * cr, -ax.z * cr});
  }
  r.tendon_muscle_start = rig.tendon_muscle_start;
  r.tendon_muscle_count = rig.tendon_muscle_count;
  r.tendon_muscles = rig.tendon_muscles;
  for (int m = 0; m < r.muscles; ++m) {
    push(r.muscle_sign, {rig.muscle_sign[m]});
    push(r.muscle_radius, {rig.muscle_radius[m]});
    push(r.muscle_bulge, {rig.muscle_bulge[m]});
  }
  r.muscle_bone = rig.muscle_bone;
  r.muscle_activation_time = rig.muscle_activation_time;
  r.muscle_deactivation_time = rig.muscle_deactivation_time;
  return r;
}

BatchStep make_batch_step(const BatchRig& rig, double dt) {
  SINEW_ASSERT(dt >= 0.0 && std::isfinite(dt));
  BatchStep s;
  s.dt = dt;
  const auto decay = [dt](double tau) { return static_cast<float>(tau > 0.0 ? std::exp(-dt / tau) : 0.0); };
  for (int m = 0; m < rig.muscles; ++m) {
    s.rise.push_back(decay(rig.muscle_activation_time[m]));
    s.fall.push_back(decay(rig.muscle_deactivation_time[m]));
  }
  return s;
}

void batch_update(const BatchRig& rig, const BatchStep& step, int characters,
                  const BatchInput& in, const BatchPose& out, int threads) {
  SINEW_ASSERT(characters >= 0 && threads >= 0);
  SINEW_ASSERT(step.rise.size() == static_cast<std::size_t>(rig.muscles));
  SINEW_ASSERT(in.command.empty() || in.command.size() == batch_size(characters, rig.muscles, 1));
  SINEW_ASSERT(in.activation.size() == batch_size(characters, rig.muscles, 1));
  SINEW_ASSERT(in.body.empty() || in.body.size() == static_cast<std::size_t>(characters));
  SINEW_ASSERT(out.bone_start.size() == batch_size(characters, rig.bones, 3));
  SINEW_ASSERT(out.bone_end.size() == batch_size(characters, rig.bones, 3));
  SINEW_ASSERT(out.bone_rotation.size() == batch_size(characters, rig.bones, 4));
  const bool muscles = !out.muscle_center.empty();
  SINEW_ASSERT(!muscles || (out.muscle_center.size() == batch_size(characters, rig.muscles, 3) &&
                            out.muscle_rotation.size() == batch_size(characters, rig.muscles, 4) &&
                            out.muscle_radii.size() == batch_size(characters, rig.muscles, 3)));
  const int blocks = batch_blocks(characters);
#ifdef _OPENMP
  const int team = threads == 0 ? omp_get_max_threads() : threads;
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1 && blocks > 1)
#endif
  for (int k = 0; k < blocks; ++k) {
    BlockBody body;
    load_body(in.body, k * W, characters, body);
    const int left = characters - k * W;
    const std::size_t block = static_cast<std::size_t>(k);
    if (left >= 5) {
      update_block<W>(rig, step, block, in, out, body);
    } else if (left >= 3) {
      update_block<4>(rig, step, block, in, out, body);
    } else if (left == 2) {
      update_block<2>(rig, step, block, in, out, body);
    } else {
      update_block<1>(rig, step, block, in, out, body);
    }
  }
}

BatchPose BatchBuffers::pose() {
  return {bone_start, bone_end, bone_rotation, muscle_center, muscle_rotation, muscle_radii};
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
  s.muscle_rotation.assign(batch_size(characters, rig.muscles, 4), 0.0f);
  s.muscle_radii.assign(batch_size(characters, rig.muscles, 3), 0.0f);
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

}  // namespace sinew
