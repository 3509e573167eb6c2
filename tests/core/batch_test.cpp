#include "sinew/core/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sinew/core/solver.hpp"
#include "test_util.hpp"
// The kernels' tables, private to src/core: which kernel a rig takes.
#include "../../src/core/batch_tables.hpp"

// GCC sees free() in the replacement delete below inlined next to library calls of new and
// takes them for a mismatched pair; they are a matched malloc/free pair.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

// Every operator new in the test binary is counted, so a test can show that a call allocates
// nothing. All plain, nothrow and aligned forms are replaced together, so that whatever form
// allocates, the matching delete frees (AddressSanitizer checks the pairs).
namespace {
std::atomic<long> g_allocations{0};

void* counted_malloc(std::size_t n) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}

void* counted_aligned(std::size_t n, std::align_val_t align) noexcept {
  ++g_allocations;
  const std::size_t a = static_cast<std::size_t>(align);
  return std::aligned_alloc(a, n == 0 ? a : (n + a - 1) / a * a);  // a multiple of a
}
}  // namespace

void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_aligned(n, a);
}
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

void* operator new(std::size_t n) {
  if (void* p = counted_malloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = counted_malloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace sinew {
namespace {

// The rest pose's largest extent, model units: the scale of "within 1e-5 of model size".
double model_size(const Rig& rig) {
  Vec3 lo(1e300), hi(-1e300);
  for (int b = 0; b < rig.bone_count(); ++b) {
    for (const Vec3& p : {rig.bone_rest_start[b], rig.bone_rest_end[b]}) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  return glm::length(hi - lo);
}

Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return glm::normalize(Quat(n(rng), n(rng), n(rng), n(rng)));
}

// A command that sometimes holds 0 or 1 (so activations saturate) and sometimes anything between.
double random_command(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double pick = u(rng);
  return pick < 0.25 ? 0.0 : pick < 0.5 ? 1.0 : static_cast<double>(static_cast<float>(u(rng)));
}

struct Crowd {
  std::vector<State> state;
  std::vector<BodyTransform> body;
};

// Everything the batch writes for one character against the single-skeleton path.
void expect_same_pose(const Rig& rig, const BatchRig& br, BatchBuffers& buf, const Crowd& crowd,
                      const std::string& where, BatchIsa isa) {
  const double size = model_size(rig);
  std::vector<BoneSegment> bones(rig.bone_count());
  std::vector<Ellipsoid> muscles(rig.muscle_count());
  double worst = 0.0, worst_rot = 0.0;
  for (int k = 0; k < buf.characters; ++k) {
    const State& s = crowd.state[k];
    const BodyTransform& body = crowd.body[k];
    const double tol = 1e-5 * size * body.scale;
    bone_segments(rig, s, body, bones);
    muscle_ellipsoids(rig, s, body, muscles);
    for (int b = 0; b < rig.bone_count(); ++b) {
      const double ds = glm::length(batch_vec3(buf.bone_start, k, b, br.bones) - bones[b].start);
      const double de = glm::length(batch_vec3(buf.bone_end, k, b, br.bones) - bones[b].end);
      const Quat q = batch_quat(buf.bone_rotation, k, b, br.bones);
      const Quat r = bone_world_rotation(s, body, b);
      const double dq = glm::length(glm::dvec4(q.x - r.x, q.y - r.y, q.z - r.z, q.w - r.w));
      worst = std::max({worst, ds / tol, de / tol});
      worst_rot = std::max(worst_rot, dq);
      ASSERT_LE(ds, tol) << where << " character " << k << " bone " << rig.bone_id[b] << " start";
      ASSERT_LE(de, tol) << where << " character " << k << " bone " << rig.bone_id[b] << " end";
      ASSERT_LE(dq, 1e-5) << where << " character " << k << " bone " << rig.bone_id[b] << " rotation";
    }
    for (int m = 0; m < rig.muscle_count(); ++m) {
      const Ellipsoid& e = muscles[m];
      const double dc = glm::length(batch_vec3(buf.muscle_center, k, m, br.muscles) - e.center);
      // The radius is r; the ellipsoid's long semi-axis is its bone's half length, scaled.
      const double dr =
          std::abs(buf.muscle_radius[batch_index(k, m, 0, br.muscles, 1)] - e.radii.y);
      const Quat q = batch_quat(buf.muscle_rotation, k, m, br.muscles);
      const Quat& r = e.rotation;
      const double dq = glm::length(glm::dvec4(q.x - r.x, q.y - r.y, q.z - r.z, q.w - r.w));
      ASSERT_LE(dc, tol) << where << " character " << k << " muscle " << rig.muscle_id[m] << " center";
      ASSERT_LE(dr, tol) << where << " character " << k << " muscle " << rig.muscle_id[m] << " radii";
      ASSERT_LE(dq, 1e-5) << where << " character " << k << " muscle " << rig.muscle_id[m] << " rotation";
    }
  }
  ::testing::Test::RecordProperty(
      "worst_" + where + "_" + batch_isa_name(isa),
      std::to_string(worst) + " of tolerance, rotation " + std::to_string(worst_rot));
}

// A crowd of a size that leaves the last block partly filled, each with its own body transform.
Crowd make_crowd(const Rig& rig, int n, std::mt19937& rng) {
  const double size = model_size(rig);
  std::uniform_real_distribution<double> u(-1, 1);
  Crowd c;
  for (int k = 0; k < n; ++k) {
    c.state.push_back(make_state(rig));
    BodyTransform b;
    if (k % 5 != 0) {  // every fifth stays at identity
      b.translation = 2.0 * size * Vec3(u(rng), u(rng), u(rng));
      b.rotation = random_rotation(rng);
      b.scale = std::exp(0.7 * u(rng));
    }
    c.body.push_back(b);
  }
  return c;
}

// One step's random values for every muscle of every character, in order: commands (given:
// activations) into the single-skeleton states, which then step by dt (given: solve from the
// activations), and into each of the batch buffers.
void random_step(const Rig& rig, const BatchRig& br, Crowd& crowd,
                 std::initializer_list<BatchBuffers*> buffers, std::mt19937& rng, bool given,
                 double dt) {
  for (std::size_t k = 0; k < crowd.state.size(); ++k) {
    State& s = crowd.state[k];
    for (int m = 0; m < rig.muscle_count(); ++m) {
      const double v = random_command(rng);
      (given ? s.activation : s.command)[m] = v;
      for (BatchBuffers* b : buffers) {
        batch_set(given ? b->activation : b->command, static_cast<int>(k), m, br.muscles,
                  static_cast<float>(v));
      }
    }
    if (given) {
      solve_tendons(rig, s);
      update_bones(rig, s);
    } else {
      update(rig, s, dt);
    }
  }
}

// Random commands over many steps, for every bundled model: the batch against sinew::update
// followed by bone_segments and muscle_ellipsoids, character by character.
TEST(Batch, MatchesTheSingleSkeletonPathOnEveryBundledModel) {
  for (const std::string& path : test::bundled_models()) {
    const auto rig = test::load_or_fail(path);
    ASSERT_NE(rig, nullptr);
    const BatchRig br = make_batch_rig(*rig);
    for (BatchIsa isa : {BatchIsa::best, BatchIsa::avx2, BatchIsa::baseline}) {
      SCOPED_TRACE(batch_isa_name(isa));
      std::mt19937 rng(7);
      constexpr int kCharacters = kBatchLanes + 1;  // two blocks, the second with one character
      Crowd crowd = make_crowd(*rig, kCharacters, rng);
      BatchBuffers buf = make_batch_buffers(br, kCharacters);
      std::uniform_real_distribution<double> u(0, 1);
      for (double dt : {1.0 / 60, 1.0 / 240}) {
        const BatchStep step = make_batch_step(br, dt);
        for (int i = 0; i < 150; ++i) {
          for (int k = 0; k < kCharacters; ++k) {
            for (int m = 0; m < rig->muscle_count(); ++m) {
              // Commands change now and then, so activations also settle toward held values.
              if (u(rng) < 0.15) {
                const double c = random_command(rng);
                crowd.state[k].command[m] = c;
                batch_set(buf.command, k, m, br.muscles, static_cast<float>(c));
              }
            }
            update(*rig, crowd.state[k], dt);
          }
          batch_update(br, step, kCharacters, buf.input(crowd.body), buf.pose(), 1, isa);
          if (i % 10 == 9) {
            expect_same_pose(*rig, br, buf, crowd, rig->name, isa);
            if (HasFatalFailure()) return;
          }
        }
      }
    }
  }
}

// Given activations skip the dynamics: the batch against solve_tendons and update_bones.
TEST(Batch, GivenActivationsMatchTheSingleSkeletonPath) {
  for (const std::string& path : test::bundled_models()) {
    const auto rig = test::load_or_fail(path);
    ASSERT_NE(rig, nullptr);
    const BatchRig br = make_batch_rig(*rig);
    for (BatchIsa isa : {BatchIsa::best, BatchIsa::avx2, BatchIsa::baseline}) {
      SCOPED_TRACE(batch_isa_name(isa));
      std::mt19937 rng(11);
      // A full block and a partial one of 11 (more than half a block, so the full-block kernel).
      constexpr int kCharacters = kBatchLanes + 11;
      Crowd crowd = make_crowd(*rig, kCharacters, rng);
      BatchBuffers buf = make_batch_buffers(br, kCharacters);
      const BatchStep step = make_batch_step(br, 1.0 / 60);
      for (int i = 0; i < 20; ++i) {
        random_step(*rig, br, crowd, {&buf}, rng, true, step.dt);
        BatchInput in = buf.input(crowd.body);
        in.command = {};
        batch_update(br, step, kCharacters, in, buf.pose(), 1, isa);
        expect_same_pose(*rig, br, buf, crowd, rig->name, isa);
        if (HasFatalFailure()) return;
      }
    }
  }
}

// The paper's arm, analytically: a fully contracted instant biceps closes the elbow to its
// min_angle, so the forearm end lies at the law-of-cosines distance from the shoulder.
TEST(Batch, ArmClosesToItsMinAngle) {
  const auto rig = test::rig_from(test::kArmXml);
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  BatchBuffers buf = make_batch_buffers(br, 2);
  for (int k = 0; k < 2; ++k) batch_set(buf.command, k, rig->muscle_index.find("biceps"), 2, 1.0f);
  batch_update(br, make_batch_step(br, 1.0 / 60), 2, buf.input(), buf.pose());
  const double expected = side_by_angle(0.3, 0.3, 30 * kDegToRad);
  for (int k = 0; k < 2; ++k) {
    const Vec3 shoulder = batch_vec3(buf.bone_start, k, 0, 2);
    const Vec3 hand = batch_vec3(buf.bone_end, k, 1, 2);
    EXPECT_NEAR(glm::length(hand - shoulder), expected, 1e-6);
    EXPECT_NEAR(batch_vec3(buf.bone_start, k, 1, 2).y, 1.2, 1e-6);  // the elbow stays put
  }
}

// Threads split whole blocks and every block is computed the same way: 1, 2 and 5 threads give
// the same bits.
TEST(Batch, DeterministicWhateverTheThreadCount) {
  const auto rig = test::load_or_fail(test::models_dir() + "/centipede.xml");
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  constexpr int kCharacters = 517;
  std::mt19937 rng(3);
  const Crowd crowd = make_crowd(*rig, kCharacters, rng);
  std::vector<BatchBuffers> runs;
  for (int threads : {1, 2, 5, 0}) {
    BatchBuffers buf = make_batch_buffers(br, kCharacters);
    std::mt19937 commands(5);
    const BatchStep step = make_batch_step(br, 1.0 / 60);
    for (int i = 0; i < 10; ++i) {
      for (float& c : buf.command) c = static_cast<float>(random_command(commands));
      batch_update(br, step, kCharacters, buf.input(crowd.body), buf.pose(), threads);
    }
    runs.push_back(std::move(buf));
  }
  const auto same = [](const BatchFloats& a, const BatchFloats& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
  };
  for (std::size_t r = 1; r < runs.size(); ++r) {
    EXPECT_TRUE(same(runs[0].activation, runs[r].activation)) << "run " << r;
    EXPECT_TRUE(same(runs[0].bone_end, runs[r].bone_end)) << "run " << r;
    EXPECT_TRUE(same(runs[0].bone_rotation, runs[r].bone_rotation)) << "run " << r;
    EXPECT_TRUE(same(runs[0].muscle_center, runs[r].muscle_center)) << "run " << r;
    EXPECT_TRUE(same(runs[0].muscle_rotation, runs[r].muscle_rotation)) << "run " << r;
    EXPECT_TRUE(same(runs[0].muscle_radius, runs[r].muscle_radius)) << "run " << r;
  }
}

// Empty muscle spans skip the ellipsoids and leave the bones as they would be.
TEST(Batch, MusclesMayBeSkipped) {
  const auto rig = test::rig_from(test::kChainXml);
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  BatchBuffers all = make_batch_buffers(br, 9), bones_only = make_batch_buffers(br, 9);
  for (std::size_t i = 0; i < all.command.size(); ++i) {
    all.command[i] = bones_only.command[i] = static_cast<float>(i % 7) / 6.0f;
  }
  const BatchStep step = make_batch_step(br, 0.05);
  batch_update(br, step, 9, all.input(), all.pose());
  BatchPose pose = bones_only.pose();
  pose.muscle_center = pose.muscle_rotation = pose.muscle_radius = {};
  batch_update(br, step, 9, bones_only.input(), pose);
  EXPECT_EQ(all.bone_end, bones_only.bone_end);
  EXPECT_TRUE(std::all_of(bones_only.muscle_center.begin(), bones_only.muscle_center.end(),
                          [](float x) { return x == 0.0f; }));
}

// One character through batch_update_one, against the single-skeleton path: its records
// (bone_end[3 b + c], ...) and, when the compact pose leaves them out, the skipped fields kept.
struct OneBuffers {
  std::vector<float> command, activation, start, end, rotation, center, radius, muscle_rotation;
  explicit OneBuffers(const BatchRig& r)
      : command(r.muscles), activation(r.muscles), start(3 * r.bones), end(3 * r.bones),
        rotation(4 * r.bones), center(3 * r.muscles), radius(r.muscles),
        muscle_rotation(4 * r.muscles) {}
  OnePose pose(bool compact) {
    OnePose p{start, end, rotation, center, muscle_rotation, radius};
    if (compact) p.bone_start = p.muscle_rotation = {};
    return p;
  }
};

Vec3 rec3(const std::vector<float>& f, int i) { return Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]); }
Quat rec4(const std::vector<float>& f, int i) {
  return Quat(f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]);
}
double quat_distance(const Quat& q, const Quat& r) {
  return glm::length(glm::dvec4(q.x - r.x, q.y - r.y, q.z - r.z, q.w - r.w));
}

void expect_same_one(const Rig& rig, const OneBuffers& buf, const State& s, const BodyTransform& body,
                     bool compact, const std::string& where) {
  const double tol = 1e-5 * model_size(rig) * body.scale;
  std::vector<BoneSegment> bones(rig.bone_count());
  std::vector<Ellipsoid> muscles(rig.muscle_count());
  bone_segments(rig, s, body, bones);
  muscle_ellipsoids(rig, s, body, muscles);
  for (int b = 0; b < rig.bone_count(); ++b) {
    ASSERT_LE(glm::length(rec3(buf.end, b) - bones[b].end), tol) << where << " bone " << rig.bone_id[b];
    ASSERT_LE(quat_distance(rec4(buf.rotation, b), bone_world_rotation(s, body, b)), 1e-5)
        << where << " bone " << rig.bone_id[b] << " rotation";
    if (!compact) {
      ASSERT_LE(glm::length(rec3(buf.start, b) - bones[b].start), tol) << where << " bone " << rig.bone_id[b];
    }
  }
  for (int m = 0; m < rig.muscle_count(); ++m) {
    ASSERT_LE(glm::length(rec3(buf.center, m) - muscles[m].center), tol) << where << " muscle " << rig.muscle_id[m];
    ASSERT_LE(std::abs(buf.radius[m] - muscles[m].radii.y), tol) << where << " muscle " << rig.muscle_id[m];
    if (!compact) {
      ASSERT_LE(quat_distance(rec4(buf.muscle_rotation, m), muscles[m].rotation), 1e-5)
          << where << " muscle " << rig.muscle_id[m] << " rotation";
    }
  }
  if (compact) {  // fields left out are not written
    EXPECT_TRUE(std::all_of(buf.start.begin(), buf.start.end(), [](float x) { return x == -7.0f; }));
    EXPECT_TRUE(std::all_of(buf.muscle_rotation.begin(), buf.muscle_rotation.end(),
                            [](float x) { return x == -7.0f; }));
  }
}

// Random commands over many steps, with and without the compact pose, for each instruction set.
void check_one(const Rig& rig, const std::string& where) {
  const BatchRig br = make_batch_rig(rig);
  for (BatchIsa isa : {BatchIsa::best, BatchIsa::avx2, BatchIsa::baseline}) {
    for (bool compact : {false, true}) {
      SCOPED_TRACE(where + " " + batch_isa_name(isa) + (compact ? " compact" : " full"));
      std::mt19937 rng(5);
      State s = make_state(rig);
      BodyTransform body;
      body.translation = Vec3(0.3, -1.2, 2.0);
      body.rotation = random_rotation(rng);
      body.scale = 1.7;
      OneBuffers buf(br);
      std::fill(buf.start.begin(), buf.start.end(), -7.0f);
      std::fill(buf.muscle_rotation.begin(), buf.muscle_rotation.end(), -7.0f);
      std::uniform_real_distribution<double> u(0, 1);
      const BatchStep step = make_batch_step(br, 1.0 / 60);
      for (int i = 0; i < 60; ++i) {
        for (int m = 0; m < rig.muscle_count(); ++m) {
          if (u(rng) < 0.2) {
            s.command[m] = random_command(rng);
            buf.command[m] = static_cast<float>(s.command[m]);
          }
        }
        update(rig, s, step.dt);
        batch_update_one(br, step, OneInput{buf.command, buf.activation, body}, buf.pose(compact), isa);
        if (i % 6 == 5) {
          expect_same_one(rig, buf, s, body, compact, where);
          if (::testing::Test::HasFatalFailure()) return;
        }
      }
      // Given activations: no dynamics, the tendons solved from them as they are.
      for (int m = 0; m < rig.muscle_count(); ++m) {
        s.activation[m] = random_command(rng);
        buf.activation[m] = static_cast<float>(s.activation[m]);
      }
      solve_tendons(rig, s);
      update_bones(rig, s);
      batch_update_one(br, step, OneInput{{}, buf.activation, body}, buf.pose(compact), isa);
      expect_same_one(rig, buf, s, body, compact, where + " given activations");
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(BatchOne, MatchesTheSingleSkeletonPathOnEveryBundledModel) {
  for (const std::string& path : test::bundled_models()) {
    const auto rig = test::load_or_fail(path);
    ASSERT_NE(rig, nullptr);
    ASSERT_TRUE(make_batch_rig(*rig).tables->level_fits) << path << ": the level kernel should take it";
    check_one(*rig, rig->name);
    if (HasFatalFailure()) return;
  }
  const auto chain = test::rig_from(test::kChainXml);
  ASSERT_NE(chain, nullptr);
  check_one(*chain, "chain");
}

// A root with `children` bones on it, each turned by its own tendon with a flexor and an
// extensor: more than 8 at one depth leaves the level kernel out.
std::string star_xml(int children) {
  std::string x = R"(<skeleton name="star" version="1"><bone id="root" start="0 0 0" end="0 1 0"/>)";
  for (int i = 0; i < children; ++i) {
    const double a = 2 * kPi * i / children;
    const std::string id = "c" + std::to_string(i);
    x += "<bone id=\"" + id + "\" parent=\"root\" end=\"" + std::to_string(0.8 * std::cos(a)) +
         " 1.4 " + std::to_string(0.8 * std::sin(a)) + "\"/>";
    x += "<tendon id=\"t" + id + "\" start=\"root\" end=\"" + id + "\" min_angle=\"30\" max_angle=\"175\"/>";
    x += "<muscle id=\"f" + id + "\" bone=\"" + id + "\" tendon=\"t" + id + "\"/>";
    x += "<muscle id=\"e" + id + "\" bone=\"root\" tendon=\"t" + id + "\" action=\"extend\"/>";
  }
  return x + "</skeleton>";
}

// A zigzag chain of `bones` bones, a tendon and a flexor at each joint: deeper than the level
// kernel takes. (Float error grows along a chain, about with its length squared against a
// tolerance that grows with its size: at 600 bones it reaches 1e-5 of the model's size, so the
// tests stay at 100; a rig with more bones than the kernels keep on their stack is a wide one.)
std::string chain_xml(int bones) {
  std::string x = R"(<skeleton name="zigzag" version="1"><bone id="b0" start="0 0 0" end="0.05 0.1 0"/>)";
  for (int i = 1; i < bones; ++i) {
    const std::string id = "b" + std::to_string(i), up = "b" + std::to_string(i - 1);
    x += "<bone id=\"" + id + "\" parent=\"" + up + "\" end=\"" + (i % 2 ? "0" : "0.05") + " " +
         std::to_string(0.1 * (i + 1)) + " 0\"/>";
    x += "<tendon id=\"t" + id + "\" start=\"" + up + "\" end=\"" + id +
         "\" min_angle=\"60\" max_angle=\"178\"/>";
    x += "<muscle id=\"m" + id + "\" bone=\"" + id + "\" tendon=\"t" + id + "\"/>";
  }
  return x + "</skeleton>";
}

// Two roots; one tendon pulled by 12 muscles, nine of them on one bone (more than a vector of
// them), several flexors on the same side (the same side, not antagonists); and a rig with no
// muscles or tendons at all.
std::string odd_xml() {
  std::string x = R"(<skeleton name="odd" version="1">
  <bone id="a" start="0 0 0" end="0 1 0"/>
  <bone id="b" parent="a" end="0.5 1.8 0"/>
  <bone id="r2" start="2 0 0" end="2 1 0"/>
  <bone id="c" parent="r2" end="2.4 1.9 0.2"/>
  <tendon id="ab" start="a" end="b" min_angle="20" max_angle="180"/>
  <tendon id="rc" start="r2" end="c" min_angle="30" max_angle="180"/>
  <muscle id="g" bone="c" tendon="rc" bulge="2"/>)";
  for (int i = 0; i < 12; ++i) {
    x += "<muscle id=\"m" + std::to_string(i) + "\" bone=\"" + (i < 9 ? "a" : "b") +
         "\" tendon=\"ab\" action=\"" + (i % 3 == 2 ? "extend" : "flex") + "\" radius=\"" +
         std::to_string(0.02 + 0.01 * i) + "\" activation_time=\"" + std::to_string(0.02 * (i % 4)) + "\"/>";
  }
  return x + "</skeleton>";
}

TEST(BatchOne, OddRigsMatchTheSingleSkeletonPath) {
  const auto odd = test::rig_from(odd_xml());
  ASSERT_NE(odd, nullptr);
  const BatchRig br = make_batch_rig(*odd);
  EXPECT_TRUE(br.tables->level_fits);
  EXPECT_EQ(br.tables->level_taps, 12);
  check_one(*odd, "odd");
  if (HasFatalFailure()) return;
  const auto bare = test::rig_from(R"(<skeleton name="bare" version="1">
  <bone id="a" start="0 0 0" end="0 1 0"/><bone id="b" parent="a" end="1 1 0"/>
</skeleton>)");
  ASSERT_NE(bare, nullptr);
  check_one(*bare, "bare");
}

// The same rigs through batch_update: a full block and a block of one, with the compact pose and
// the full one, commands and given activations; and a crowd of none.
TEST(Batch, OddRigsMatchTheSingleSkeletonPath) {
  const auto rig = test::rig_from(odd_xml());
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  for (bool given : {false, true}) {
    std::mt19937 rng(13);
    constexpr int kCharacters = kBatchLanes + 1;
    Crowd crowd = make_crowd(*rig, kCharacters, rng);
    BatchBuffers buf = make_batch_buffers(br, kCharacters), compact = make_batch_buffers(br, kCharacters);
    const BatchStep step = make_batch_step(br, 1.0 / 60);
    for (int i = 0; i < 20; ++i) {
      random_step(*rig, br, crowd, {&buf, &compact}, rng, given, step.dt);
      BatchInput in = buf.input(crowd.body), in_compact = compact.input(crowd.body);
      if (given) in.command = in_compact.command = {};
      batch_update(br, step, kCharacters, in, buf.pose());
      batch_update(br, step, kCharacters, in_compact, compact.compact_pose());
    }
    expect_same_pose(*rig, br, buf, crowd, given ? "odd given" : "odd", BatchIsa::best);
    if (HasFatalFailure()) return;
    for (int k = 0; k < kCharacters; ++k) {
      for (int m = 0; m < br.muscles; ++m) {
        ASSERT_LE(glm::length(batch_vec3(compact.muscle_center, k, m, br.muscles) -
                              batch_vec3(buf.muscle_center, k, m, br.muscles)), 1e-5 * model_size(*rig) * crowd.body[k].scale)
            << k << " " << rig->muscle_id[m];
      }
    }
  }
  BatchBuffers none = make_batch_buffers(br, 0);
  batch_update(br, make_batch_step(br, 1.0 / 60), 0, none.input(), none.pose());  // nothing to do
  EXPECT_TRUE(none.bone_end.empty());
}

TEST(BatchOne, RigsTheLevelKernelCannotTakeFallBack) {
  const auto star = test::rig_from(star_xml(10));
  ASSERT_NE(star, nullptr);
  EXPECT_FALSE(make_batch_rig(*star).tables->level_fits);
  check_one(*star, "star");
  if (HasFatalFailure()) return;
  const auto deep = test::rig_from(chain_xml(100));
  ASSERT_NE(deep, nullptr);
  EXPECT_FALSE(make_batch_rig(*deep).tables->level_fits);
  check_one(*deep, "zigzag");
  if (HasFatalFailure()) return;
  const auto big = test::rig_from(star_xml(520));  // more bones than kOneMaxBones (512)
  ASSERT_NE(big, nullptr);
  check_one(*big, "big star");
}

// The same rigs through batch_update, whose block of one character takes the same fallbacks.
TEST(Batch, WideAndDeepRigsMatchTheSingleSkeletonPath) {
  for (const std::string& xml : {star_xml(10), chain_xml(100), star_xml(520)}) {
    const auto rig = test::rig_from(xml);
    ASSERT_NE(rig, nullptr);
    const BatchRig br = make_batch_rig(*rig);
    for (BatchIsa isa : {BatchIsa::best, BatchIsa::baseline}) {
      std::mt19937 rng(3);
      constexpr int kCharacters = kBatchLanes + 1;
      Crowd crowd = make_crowd(*rig, kCharacters, rng);
      BatchBuffers buf = make_batch_buffers(br, kCharacters);
      const BatchStep step = make_batch_step(br, 1.0 / 60);
      for (int i = 0; i < 20; ++i) {
        random_step(*rig, br, crowd, {&buf}, rng, false, step.dt);
        batch_update(br, step, kCharacters, buf.input(crowd.body), buf.pose(), 1, isa);
      }
      expect_same_pose(*rig, br, buf, crowd, rig->name, isa);
      if (HasFatalFailure()) return;
    }
  }
}

// The one-character update allocates nothing either.
TEST(BatchOne, AllocatesNothing) {
  const auto rig = test::load_or_fail(test::models_dir() + "/human.xml");
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  const BatchStep step = make_batch_step(br, 1.0 / 60);
  OneBuffers buf(br);
  const OneInput in{buf.command, buf.activation, {}};
  const OnePose pose = buf.pose(false);
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) batch_update_one(br, step, in, pose);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

// The compact pose (no bone starts, no muscle rotations) gives the fields it keeps as the full
// pose does, on every bundled model, a block of one character included (it takes the level
// kernel only with the compact pose); the fields it leaves out are not written.
TEST(Batch, CompactPoseMatchesTheFullOne) {
  for (const std::string& path : test::bundled_models()) {
    const auto rig = test::load_or_fail(path);
    ASSERT_NE(rig, nullptr);
    const BatchRig br = make_batch_rig(*rig);
    constexpr int kCharacters = 2 * kBatchLanes + 1;
    std::mt19937 rng(9);
    const Crowd crowd = make_crowd(*rig, kCharacters, rng);
    BatchBuffers full = make_batch_buffers(br, kCharacters), compact = make_batch_buffers(br, kCharacters);
    std::fill(compact.bone_start.begin(), compact.bone_start.end(), -7.0f);
    std::fill(compact.muscle_rotation.begin(), compact.muscle_rotation.end(), -7.0f);
    const BatchStep step = make_batch_step(br, 1.0 / 60);
    for (int i = 0; i < 30; ++i) {
      for (std::size_t c = 0; c < full.command.size(); ++c) {
        full.command[c] = compact.command[c] = static_cast<float>(random_command(rng));
      }
      batch_update(br, step, kCharacters, full.input(crowd.body), full.pose());
      batch_update(br, step, kCharacters, compact.input(crowd.body), compact.compact_pose());
    }
    const double tol = 1e-5 * model_size(*rig);
    for (int k = 0; k < kCharacters; ++k) {
      const double t = tol * crowd.body[k].scale;
      for (int b = 0; b < br.bones; ++b) {
        ASSERT_LE(glm::length(batch_vec3(compact.bone_end, k, b, br.bones) -
                              batch_vec3(full.bone_end, k, b, br.bones)), 2 * t) << path << " " << k;
        ASSERT_LE(quat_distance(batch_quat(compact.bone_rotation, k, b, br.bones),
                                batch_quat(full.bone_rotation, k, b, br.bones)), 2e-5) << path << " " << k;
      }
      for (int m = 0; m < br.muscles; ++m) {
        ASSERT_LE(glm::length(batch_vec3(compact.muscle_center, k, m, br.muscles) -
                              batch_vec3(full.muscle_center, k, m, br.muscles)), 2 * t) << path << " " << k;
        const std::size_t i = batch_index(k, m, 0, br.muscles, 1);
        ASSERT_LE(std::abs(compact.muscle_radius[i] - full.muscle_radius[i]), 2 * t) << path << " " << k;
      }
    }
    // What it leaves out follows from what it keeps.
    for (int k = 0; k < kCharacters; ++k) {
      for (int b = 0; b < br.bones; ++b) {
        ASSERT_LE(glm::length(batch_bone_start(br, compact.bone_end, crowd.body[k], k, b) -
                              batch_vec3(full.bone_start, k, b, br.bones)), 2 * tol * crowd.body[k].scale);
      }
      for (int m = 0; m < br.muscles; ++m) {
        ASSERT_LE(quat_distance(batch_muscle_rotation(br, compact.bone_rotation, k, m),
                                batch_quat(full.muscle_rotation, k, m, br.muscles)), 2e-5);
      }
    }
    EXPECT_TRUE(std::all_of(compact.bone_start.begin(), compact.bone_start.end(), [](float x) { return x == -7.0f; }));
    EXPECT_TRUE(std::all_of(compact.muscle_rotation.begin(), compact.muscle_rotation.end(),
                            [](float x) { return x == -7.0f; }));
  }
}

// The update allocates nothing: commands, state and pose all live in the caller's arrays.
TEST(Batch, UpdateAllocatesNothing) {
  const auto rig = test::load_or_fail(test::models_dir() + "/human.xml");
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  BatchBuffers buf = make_batch_buffers(br, 37);
  const std::vector<BodyTransform> body(37);
  const BatchStep step = make_batch_step(br, 1.0 / 60);
  for (float& c : buf.command) c = 0.5f;
  const BatchInput in = buf.input(body);
  const BatchPose pose = buf.pose();
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) batch_update(br, step, 37, in, pose);
  EXPECT_EQ(g_allocations.load() - before, 0);
  // The counter sees allocations: making buffers allocates.
  const BatchBuffers more = make_batch_buffers(br, 1);
  EXPECT_GT(g_allocations.load() - before, 0);
}

// Every field starts on a cache line, so a block's vectors never straddle two.
TEST(Batch, BuffersStartOnCacheLines) {
  const auto rig = test::load_or_fail(test::models_dir() + "/human.xml");
  ASSERT_NE(rig, nullptr);
  const BatchBuffers buf = make_batch_buffers(make_batch_rig(*rig), 3);
  for (const BatchFloats* f : {&buf.command, &buf.activation, &buf.bone_start, &buf.bone_end,
                               &buf.bone_rotation, &buf.muscle_center, &buf.muscle_rotation,
                               &buf.muscle_radius}) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(f->data()) % 64, 0u);
  }
}

// The block layout: every (character, item, component) has its own slot, inside the field.
TEST(Batch, LayoutIndicesAreDistinctAndInRange) {
  constexpr int kCharacters = 19, kItems = 5, kComponents = 3;
  std::vector<int> hits(batch_size(kCharacters, kItems, kComponents), 0);
  for (int k = 0; k < kCharacters; ++k) {
    for (int i = 0; i < kItems; ++i) {
      for (int c = 0; c < kComponents; ++c) ++hits.at(batch_index(k, i, c, kItems, kComponents));
    }
  }
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), kCharacters * kItems * kComponents);
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 2), 0);
}

// ---- Joints of two and three degrees of freedom (docs/format.md, "Joints"): swings, twists and
// cones in every kernel (the lane kernel of a block, the one-character kernels along the bones
// and a depth at a time) and every instruction set, against the single-skeleton path, and
// analytically.

// Every kind of joint at once, several on one depth (so a level of the level kernel mixes them):
// a spine of two swings (one about a coordinate axis, one not) in a cone and a twist; a rigid
// hip bone; a hip of a bend in a cone, a swing and a twist about a coordinate axis; a knee hinge
// beside ball joints; a clavicle's bend and swing; a neck that only twists; a shoulder at a bent
// rest pose (bend in a cone, swing, twist); a head that nods and turns; an elbow with a forearm
// twist about a slanted bone; a wrist of two bends at a straight joint in a cone; an ankle of two
// swings in a cone. The shoulder's swing has three muscles.
const char* kBallsXml = R"(<skeleton name="balls" version="1">
  <bone id="pelvis" start="0 1 0" end="0 1.1 0"/>
  <bone id="spine" parent="pelvis" end="0 1.4 0.02"/>
  <bone id="hip" parent="pelvis" end="0.1 0.95 0"/>
  <bone id="thigh" parent="hip" end="0.1 0.5 0"/>
  <bone id="shin" parent="thigh" end="0.1 0.08 -0.04"/>
  <bone id="foot" parent="shin" end="0.1 0.03 0.12"/>
  <bone id="clavicle" parent="spine" end="0.2 1.38 0.02"/>
  <bone id="neck" parent="spine" end="0 1.52 0.03"/>
  <bone id="arm" parent="clavicle" end="0.2 1.08 0.02"/>
  <bone id="head" parent="neck" end="0 1.72 0.05"/>
  <bone id="fore" parent="arm" end="0.2 0.85 0.12"/>
  <bone id="hand" parent="fore" end="0.2 0.735 0.17"/>
  <tendon id="spine_flex" start="pelvis" end="spine" kind="swing" axis="1 0 0" min_angle="-30" max_angle="60" cone="50"/>
  <tendon id="spine_side" start="pelvis" end="spine" kind="swing" axis="0 0 1" min_angle="-40" max_angle="40"/>
  <tendon id="spine_turn" start="pelvis" end="spine" kind="twist" min_angle="-45" max_angle="45"/>
  <tendon id="hip_bend" start="hip" end="thigh" min_angle="30" max_angle="180" cone="100"/>
  <tendon id="hip_swing" start="hip" end="thigh" kind="swing" axis="1 0 0" min_angle="-40" max_angle="120"/>
  <tendon id="hip_turn" start="hip" end="thigh" kind="twist" min_angle="-45" max_angle="40"/>
  <tendon id="knee" start="thigh" end="shin" min_angle="40"/>
  <tendon id="ankle_a" start="shin" end="foot" kind="swing" axis="1 0 0" min_angle="-50" max_angle="30" cone="40"/>
  <tendon id="ankle_b" start="shin" end="foot" kind="swing" axis="0 1 0" min_angle="-30" max_angle="20"/>
  <tendon id="clav_lift" start="spine" end="clavicle" min_angle="80" max_angle="130"/>
  <tendon id="clav_fwd" start="spine" end="clavicle" kind="swing" axis="0 1 0" min_angle="-20" max_angle="25"/>
  <tendon id="neck_turn" start="spine" end="neck" kind="twist" min_angle="-75" max_angle="75"/>
  <tendon id="abduction" start="clavicle" end="arm" min_angle="20" max_angle="180" cone="110"/>
  <tendon id="flexion" start="clavicle" end="arm" kind="swing" axis="1 0 0" min_angle="-50" max_angle="170"/>
  <tendon id="rotation" start="clavicle" end="arm" kind="twist" min_angle="-80" max_angle="70"/>
  <tendon id="nod" start="neck" end="head" kind="swing" axis="1 0 0" min_angle="-20" max_angle="25"/>
  <tendon id="head_turn" start="neck" end="head" kind="twist" min_angle="-40" max_angle="40"/>
  <tendon id="elbow" start="arm" end="fore" min_angle="30" origin="0.2" insertion="0.3"/>
  <tendon id="pronation" start="arm" end="fore" kind="twist" min_angle="-85" max_angle="80"/>
  <tendon id="wrist_flex" start="fore" end="hand" axis="1 0 0" min_angle="100"/>
  <tendon id="wrist_dev" start="fore" end="hand" axis="0 0.1 0.23" min_angle="140" cone="60"/>
  <muscle id="front" bone="arm" tendon="flexion" activation_time="0.05"/>
  <muscle id="front2" bone="clavicle" tendon="flexion" radius="0.03"/>
  <muscle id="back" bone="arm" tendon="flexion" action="extend"/>
)";

// Each tendon of kBallsXml but the shoulder's swing gets a flexor on its end bone and an
// extensor on its start bone.
std::string balls_xml() {
  std::string x = kBallsXml;
  const auto rig = test::rig_from(x + "</skeleton>");
  if (!rig) return "";
  for (int t = 0; t < rig->tendon_count(); ++t) {
    const std::string& id = rig->tendon_id[t];
    if (id == "flexion") continue;
    x += "<muscle id=\"" + id + "_f\" bone=\"" + rig->bone_id[rig->tendon_end[t]] + "\" tendon=\"" + id +
         "\" activation_time=\"0.03\"/>";
    x += "<muscle id=\"" + id + "_e\" bone=\"" + rig->bone_id[rig->tendon_start[t]] + "\" tendon=\"" + id +
         "\" action=\"extend\"/>";
  }
  return x + "</skeleton>";
}

// A root with `children` shoulders on it, each a bend in a cone, a swing and a twist: more than 8
// at one depth leaves the level kernel out.
std::string ball_star_xml(int children) {
  std::string x = R"(<skeleton name="ball star" version="1"><bone id="root" start="0 0 0" end="0 1 0"/>)";
  for (int i = 0; i < children; ++i) {
    const double a = 2 * kPi * i / children;
    const std::string id = "c" + std::to_string(i);
    x += "<bone id=\"" + id + "\" parent=\"root\" end=\"" + std::to_string(0.8 * std::cos(a)) + " 0.6 " +
         std::to_string(0.8 * std::sin(a)) + "\"/>";
    x += "<tendon id=\"b" + id + "\" start=\"root\" end=\"" + id + "\" min_angle=\"20\" max_angle=\"175\" cone=\"70\"/>";
    x += "<tendon id=\"s" + id + "\" start=\"root\" end=\"" + id + "\" kind=\"swing\" axis=\"0 1 0\" min_angle=\"-60\" max_angle=\"80\"/>";
    x += "<tendon id=\"t" + id + "\" start=\"root\" end=\"" + id + "\" kind=\"twist\" min_angle=\"-50\" max_angle=\"60\"/>";
    for (const char* t : {"b", "s", "t"}) {
      x += "<muscle id=\"f" + std::string(t) + id + "\" bone=\"" + id + "\" tendon=\"" + t + id + "\"/>";
      x += "<muscle id=\"e" + std::string(t) + id + "\" bone=\"" + id + "\" tendon=\"" + t + id + "\" action=\"extend\"/>";
    }
  }
  return x + "</skeleton>";
}

// A chain of `bones` bones up the y axis, each joint two swings in a cone and a twist: deeper
// than the level kernel takes.
std::string ball_chain_xml(int bones) {
  std::string x = R"(<skeleton name="ball chain" version="1"><bone id="b0" start="0 0 0" end="0 0.1 0"/>)";
  for (int i = 1; i < bones; ++i) {
    const std::string id = "b" + std::to_string(i), up = "b" + std::to_string(i - 1);
    x += "<bone id=\"" + id + "\" parent=\"" + up + "\" end=\"0 " + std::to_string(0.1 * (i + 1)) + " 0\"/>";
    x += "<tendon id=\"x" + id + "\" start=\"" + up + "\" end=\"" + id + "\" kind=\"swing\" axis=\"1 0 0\" min_angle=\"-20\" max_angle=\"20\" cone=\"15\"/>";
    x += "<tendon id=\"z" + id + "\" start=\"" + up + "\" end=\"" + id + "\" kind=\"swing\" axis=\"0 0.2 1\" min_angle=\"-20\" max_angle=\"20\"/>";
    x += "<tendon id=\"t" + id + "\" start=\"" + up + "\" end=\"" + id + "\" kind=\"twist\" min_angle=\"-10\" max_angle=\"10\"/>";
    for (const char* t : {"x", "z", "t"}) {
      x += "<muscle id=\"f" + std::string(t) + id + "\" bone=\"" + id + "\" tendon=\"" + t + id + "\"/>";
      x += "<muscle id=\"e" + std::string(t) + id + "\" bone=\"" + up + "\" tendon=\"" + t + id + "\" action=\"extend\"/>";
    }
  }
  return x + "</skeleton>";
}

// Random commands and given activations, through batch_update for each instruction set: a full
// block and a block of one character (the level kernel with the compact pose, a lane pass with
// the full one), and a full block and a partial one of more than half a block.
void check_crowd(const Rig& rig, const std::string& where) {
  const BatchRig br = make_batch_rig(rig);
  for (BatchIsa isa : {BatchIsa::best, BatchIsa::avx2, BatchIsa::baseline}) {
    for (int characters : {kBatchLanes + 1, kBatchLanes + 11}) {
      for (bool given : {false, true}) {
        SCOPED_TRACE(where + " " + batch_isa_name(isa) + " " + std::to_string(characters) +
                     (given ? " given activations" : " commands"));
        std::mt19937 rng(17);
        Crowd crowd = make_crowd(rig, characters, rng);
        BatchBuffers buf = make_batch_buffers(br, characters), compact = make_batch_buffers(br, characters);
        const BatchStep step = make_batch_step(br, 1.0 / 60);
        for (int i = 0; i < 30; ++i) {
          random_step(rig, br, crowd, {&buf, &compact}, rng, given, step.dt);
          BatchInput in = buf.input(crowd.body), in_compact = compact.input(crowd.body);
          if (given) in.command = in_compact.command = {};
          batch_update(br, step, characters, in, buf.pose(), 1, isa);
          batch_update(br, step, characters, in_compact, compact.compact_pose(), 1, isa);
          if (i % 5 == 4) {
            expect_same_pose(rig, br, buf, crowd, where, isa);
            if (::testing::Test::HasFatalFailure()) return;
          }
        }
        const double tol = 1e-5 * model_size(rig);
        for (int k = 0; k < characters; ++k) {
          for (int b = 0; b < br.bones; ++b) {
            ASSERT_LE(glm::length(batch_vec3(compact.bone_end, k, b, br.bones) -
                                  batch_vec3(buf.bone_end, k, b, br.bones)), 2 * tol * crowd.body[k].scale)
                << k << " " << rig.bone_id[b];
          }
        }
      }
    }
  }
}

TEST(BatchBall, MatchesTheSingleSkeletonPath) {
  const auto rig = test::rig_from(balls_xml());
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  EXPECT_FALSE(br.tables->hinges_only);
  ASSERT_TRUE(br.tables->level_fits);
  EXPECT_EQ(br.tables->level_slots, 3);
  check_crowd(*rig, "balls");
}

TEST(BatchBallOne, MatchesTheSingleSkeletonPath) {
  const auto rig = test::rig_from(balls_xml());
  ASSERT_NE(rig, nullptr);
  check_one(*rig, "balls");
}

// Ball joints where the level kernel cannot go: wider than a vector, deeper than it takes.
TEST(BatchBall, RigsTheLevelKernelCannotTakeMatchTheSingleSkeletonPath) {
  for (const std::string& xml : {ball_star_xml(10), ball_chain_xml(70)}) {
    const auto rig = test::rig_from(xml);
    ASSERT_NE(rig, nullptr);
    EXPECT_FALSE(make_batch_rig(*rig).tables->level_fits) << rig->name;
    check_one(*rig, rig->name);
    if (HasFatalFailure()) return;
    check_crowd(*rig, rig->name);
    if (HasFatalFailure()) return;
  }
}

// One joint, analytically: a bone along +y from the origin turned by `tendons` (given as XML),
// each pulled fully by an instant flexor or extensor as `sign` says. Returns, for each kernel
// and instruction set, the batch's rotation of the bone and its end.
struct Posed {
  std::string where;
  Quat rotation;
  Vec3 end;
};
std::vector<Posed> pose_joint(const Rig& rig, const std::vector<double>& sign) {
  const BatchRig br = make_batch_rig(rig);
  const BatchStep step = make_batch_step(br, 1.0 / 60);
  std::vector<Posed> out;
  const int b = br.bones - 1;
  const auto pulled = [&](int t) {  // joint_rig's muscles: TENDON_f flexes, TENDON_e extends
    return rig.muscle_index.find(rig.tendon_id[t] + (sign[t] > 0 ? "_f" : "_e"));
  };
  for (BatchIsa isa : {BatchIsa::best, BatchIsa::avx2, BatchIsa::baseline}) {
    for (int characters : {1, 2, kBatchLanes}) {  // the level kernel, the half and the full block
      BatchBuffers buf = make_batch_buffers(br, characters);
      for (int k = 0; k < characters; ++k) {
        for (int t = 0; t < rig.tendon_count(); ++t) batch_set(buf.command, k, pulled(t), br.muscles, 1.0f);
      }
      batch_update(br, step, characters, buf.input(), buf.compact_pose(), 1, isa);
      for (int k = 0; k < characters; ++k) {
        out.push_back({std::string(batch_isa_name(isa)) + " crowd of " + std::to_string(characters),
                       batch_quat(buf.bone_rotation, k, b, br.bones), batch_vec3(buf.bone_end, k, b, br.bones)});
      }
    }
    std::vector<float> command(br.muscles, 0.0f), activation(br.muscles), end(3 * br.bones),
        rotation(4 * br.bones), center(3 * br.muscles), radius(br.muscles);
    for (int t = 0; t < rig.tendon_count(); ++t) command[pulled(t)] = 1.0f;
    batch_update_one(br, step, OneInput{command, activation, {}}, OnePose{{}, end, rotation, center, {}, radius}, isa);
    out.push_back({std::string(batch_isa_name(isa)) + " one", rec4(rotation, b), rec3(end, b)});
  }
  return out;
}

// A bone up +y from (0, 1, 0) under a root along +y, its joint given as XML tendons, each with a
// flexor (listed first) and an extensor, all instant.
std::shared_ptr<const Rig> joint_rig(const std::string& tendons, const std::string& child_end = "0 2 0") {
  std::string x = R"(<skeleton name="joint" version="1"><bone id="root" start="0 0 0" end="0 1 0"/>)";
  x += "<bone id=\"child\" parent=\"root\" end=\"" + child_end + "\"/>" + tendons;
  const auto probe = test::rig_from(x + "</skeleton>");
  if (!probe) return nullptr;
  for (const std::string& t : probe->tendon_id) {
    x += "<muscle id=\"" + t + "_f\" bone=\"child\" tendon=\"" + t + "\"/>";
    x += "<muscle id=\"" + t + "_e\" bone=\"root\" tendon=\"" + t + "\" action=\"extend\"/>";
  }
  return test::rig_from(x + "</skeleton>");
}

void expect_posed(const std::vector<Posed>& posed, const Quat& rotation, const Vec3& start, const Vec3& offset) {
  for (const Posed& p : posed) {
    const Quat r = glm::dot(p.rotation, rotation) < 0.0 ? -p.rotation : p.rotation;
    EXPECT_LE(quat_distance(r, rotation), 2e-6) << p.where;
    EXPECT_LE(glm::length(p.end - (start + rotation * offset)), 2e-6) << p.where;
  }
}

// Two swings about x and z, both at full flex (60 and 80 degrees), held by a 50-degree cone: both
// flexions scale by 50 / hypot(60, 80) = 0.5, to 30 and 40 degrees; the turns compose in order.
TEST(BatchBall, TwoSwingsInAConeScaleOntoItsEdge) {
  const auto rig = joint_rig(
      R"(<tendon id="a" start="root" end="child" kind="swing" axis="1 0 0" min_angle="-10" max_angle="60" cone="50"/>
         <tendon id="b" start="root" end="child" kind="swing" axis="0 0 1" min_angle="-80" max_angle="10"/>)");
  ASSERT_NE(rig, nullptr);
  // b pulled by its extensor: -80, scaled to -40.
  const Quat expected = axis_angle(Vec3(1, 0, 0), 30 * kDegToRad) * axis_angle(Vec3(0, 0, 1), -40 * kDegToRad);
  expect_posed(pose_joint(*rig, {1, -1}), expected, Vec3(0, 1, 0), Vec3(0, 1, 0));
  // Inside the cone nothing scales: 10 and -10 (hypot 14 < 50).
  const Quat inside = axis_angle(Vec3(1, 0, 0), -10 * kDegToRad) * axis_angle(Vec3(0, 0, 1), 10 * kDegToRad);
  expect_posed(pose_joint(*rig, {-1, 1}), inside, Vec3(0, 1, 0), Vec3(0, 1, 0));
}

// A bend in a cone: the child bent at rest to 90 degrees (along +x), its bend closing to 30
// degrees (a flexion of 60) and a swing about the child's own... across axis z' = the bone's
// normal, at 80: hypot(60, 80) = 100 against a 50-degree cone halves both.
TEST(BatchBall, ABendInAConeScalesOntoItsEdge) {
  const auto rig = joint_rig(
      R"(<tendon id="bend" start="root" end="child" min_angle="30" max_angle="180" cone="50"/>
         <tendon id="swing" start="root" end="child" kind="swing" axis="0 1 0" min_angle="-80" max_angle="80"/>)",
      "1 1 0");
  ASSERT_NE(rig, nullptr);
  const Vec3 bend_axis = rig->tendon_axis[0];  // implied: across both bones
  EXPECT_NEAR(std::abs(bend_axis.z), 1.0, 1e-12);
  EXPECT_NEAR(rig->tendon_rest_angle[0], 90 * kDegToRad, 1e-12);
  const Quat expected = axis_angle(bend_axis, 30 * kDegToRad) * axis_angle(Vec3(0, 1, 0), 40 * kDegToRad);
  expect_posed(pose_joint(*rig, {1, 1}), expected, Vec3(0, 1, 0), Vec3(1, 0, 0));
}

// A twist turns the bone about itself: at full flex (70 degrees) its end stays where it was, its
// rotation is the turn about its own direction, and a muscle beside it goes round with it.
TEST(BatchBall, ATwistTurnsTheBoneAboutItself) {
  const auto rig = joint_rig(R"(<tendon id="turn" start="root" end="child" kind="twist" min_angle="-30" max_angle="70"/>)",
                             "0.6 1.8 0");
  ASSERT_NE(rig, nullptr);
  const Vec3 dir = glm::normalize(Vec3(0.6, 0.8, 0));
  expect_posed(pose_joint(*rig, {1}), axis_angle(dir, 70 * kDegToRad), Vec3(0, 1, 0), Vec3(0.6, 0.8, 0));
  expect_posed(pose_joint(*rig, {-1}), axis_angle(dir, -30 * kDegToRad), Vec3(0, 1, 0), Vec3(0.6, 0.8, 0));
}

// Ball-jointed crowds split over threads give the same bits whatever the thread count.
TEST(BatchBall, DeterministicWhateverTheThreadCount) {
  const auto rig = test::rig_from(balls_xml());
  ASSERT_NE(rig, nullptr);
  const BatchRig br = make_batch_rig(*rig);
  constexpr int kCharacters = 301;
  std::mt19937 rng(3);
  const Crowd crowd = make_crowd(*rig, kCharacters, rng);
  std::vector<BatchBuffers> runs;
  for (int threads : {1, 2, 0}) {
    BatchBuffers buf = make_batch_buffers(br, kCharacters);
    std::mt19937 commands(5);
    const BatchStep step = make_batch_step(br, 1.0 / 60);
    for (int i = 0; i < 5; ++i) {
      for (float& c : buf.command) c = static_cast<float>(random_command(commands));
      batch_update(br, step, kCharacters, buf.input(crowd.body), buf.pose(), threads);
    }
    runs.push_back(std::move(buf));
  }
  for (std::size_t r = 1; r < runs.size(); ++r) {
    EXPECT_EQ(std::memcmp(runs[0].bone_rotation.data(), runs[r].bone_rotation.data(),
                          runs[0].bone_rotation.size() * sizeof(float)), 0) << "run " << r;
    EXPECT_EQ(std::memcmp(runs[0].muscle_center.data(), runs[r].muscle_center.data(),
                          runs[0].muscle_center.size() * sizeof(float)), 0) << "run " << r;
  }
}

}  // namespace
}  // namespace sinew
