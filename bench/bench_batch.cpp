// The crowd path (batch.hpp) on the human and the 70-bone centipede:
//   K1  one character, ns per update: through batch_update (a block of one) and through
//       batch_update_one (the character's own records, "one")
//   K2  1,024 characters: every array fits in cache
//   K3  65,536 characters: the arrays come from memory
// each with the full pose and the compact one ("pose:compact": no bone starts, no muscle
// rotations; batch.hpp), and, in the same run, a streaming copy (memcpy) of as many bytes as the
// K2/K3 update touches (commands, activations, bodies, the pose), the memory bound K3 is measured
// against.
// Single-threaded unless the name says threads:all; those run on every core and are timed by
// the wall clock, the others by the thread's CPU time (so per-core figures hold on a shared
// machine). A "joint" is a bone: one transform of the hierarchy a frame; a degree of freedom
// ("dof") is a tendon: one turn of a joint (a hinge has one, a shoulder three).
// SINEW_BENCH_MODELS=DIR reads the models from DIR instead of models/ (to time a model not yet
// bundled under the bundled one's name).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <thread>

#include "sinew/core/batch.hpp"
#include "sinew/io/xml.hpp"

namespace {

std::shared_ptr<const sinew::Rig> load(const char* name) {
  const char* dir = std::getenv("SINEW_BENCH_MODELS");
  auto rig = sinew::load_rig(std::string(dir != nullptr ? dir : SINEW_MODELS_DIR) + "/" + name);
  if (!rig) std::abort();
  return rig.value();
}

struct Scene {
  sinew::BatchRig rig;
  sinew::BatchStep step;
  sinew::BatchBuffers buf;
  sinew::BatchFloats other_command;  // a second set, swapped in every update
  std::vector<sinew::BodyTransform> body;
  bool compact = false;  // the compact pose: no bone starts, no muscle rotations

  sinew::BatchPose pose() { return compact ? buf.compact_pose() : buf.pose(); }

  // Bytes one update reads or writes.
  std::size_t bytes() const {
    const auto f = [](const sinew::BatchFloats& v) { return v.size() * sizeof(float); };
    const std::size_t full_only = f(buf.bone_start) + f(buf.muscle_rotation);
    return f(buf.command) + f(buf.activation) + f(buf.bone_start) + f(buf.bone_end) +
           f(buf.bone_rotation) + f(buf.muscle_center) + f(buf.muscle_rotation) +
           f(buf.muscle_radius) + body.size() * sizeof(sinew::BodyTransform) -
           (compact ? full_only : 0);
  }
};

Scene make_scene(const char* model, int characters, bool compact) {
  const auto rig = load(model);
  Scene s{sinew::make_batch_rig(*rig), {}, {}, {}, {}, compact};
  s.step = sinew::make_batch_step(s.rig, 1.0 / 60);
  s.buf = sinew::make_batch_buffers(s.rig, characters);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  for (float& c : s.buf.command) c = u(rng);
  s.other_command.resize(s.buf.command.size());
  for (float& c : s.other_command) c = u(rng);
  for (int k = 0; k < characters; ++k) {
    sinew::BodyTransform b;
    b.translation = sinew::Vec3(k % 256, 0, k / 256);
    b.rotation = sinew::Quat(std::cos(0.01 * k), 0, std::sin(0.01 * k), 0);
    s.body.push_back(b);
  }
  return s;
}

void report(benchmark::State& bench, const Scene& s, int characters, int threads) {
  const double updates = static_cast<double>(bench.iterations()) * characters;
  const double joints = updates * s.rig.bones;
  using C = benchmark::Counter;
  bench.counters["ns_per_update"] = C(updates, C::kIsRate | C::kInvert);
  bench.counters["ns_per_joint"] = C(joints * threads, C::kIsRate | C::kInvert);  // per core
  bench.counters["ns_per_dof"] = C(updates * s.rig.tendons * threads, C::kIsRate | C::kInvert);
  bench.counters["joint_updates_per_s"] = C(joints, C::kIsRate);
  bench.counters["chars_60hz_per_core"] = C(updates / 60.0 / threads, C::kIsRate);
  bench.counters["bytes_per_update"] = static_cast<double>(s.bytes()) / characters;
}

enum Pose { kFull, kCompact };

void BM_Batch(benchmark::State& bench, const char* model, int characters, int threads,
              Pose pose = kFull, sinew::BatchIsa isa = sinew::BatchIsa::best) {
  Scene s = make_scene(model, characters, pose == kCompact);
  for (auto _ : bench) {
    s.buf.command.swap(s.other_command);  // commands change every update
    sinew::batch_update(s.rig, s.step, characters, s.buf.input(s.body), s.pose(), threads, isa);
    benchmark::DoNotOptimize(s.buf.muscle_radius.data());
    benchmark::ClobberMemory();
  }
  report(bench, s, characters, threads);
  bench.SetLabel(sinew::batch_isa_name(isa));
}

// One character through batch_update_one, into its own records (OnePose).
void BM_One(benchmark::State& bench, const char* model, Pose pose,
            sinew::BatchIsa isa = sinew::BatchIsa::best) {
  const auto rig = load(model);
  const sinew::BatchRig br = sinew::make_batch_rig(*rig);
  const sinew::BatchStep step = sinew::make_batch_step(br, 1.0 / 60);
  const int B = br.bones, M = br.muscles;
  std::vector<float> command(M), other(M), activation(M), start(3 * B), end(3 * B),
      rotation(4 * B), center(3 * M), radius(M), muscle_rotation(4 * M);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  for (float& c : command) c = u(rng);
  for (float& c : other) c = u(rng);
  sinew::OnePose out{start, end, rotation, center, muscle_rotation, radius};
  if (pose == kCompact) out.bone_start = out.muscle_rotation = {};
  sinew::BodyTransform body;
  body.rotation = sinew::Quat(std::cos(0.3), 0, std::sin(0.3), 0);
  for (auto _ : bench) {
    command.swap(other);  // commands change every update
    sinew::batch_update_one(br, step, sinew::OneInput{command, activation, body}, out, isa);
    benchmark::DoNotOptimize(radius.data());
    benchmark::ClobberMemory();
  }
  const double updates = static_cast<double>(bench.iterations());
  using C = benchmark::Counter;
  bench.counters["ns_per_update"] = C(updates, C::kIsRate | C::kInvert);
  bench.counters["ns_per_joint"] = C(updates * B, C::kIsRate | C::kInvert);
  bench.counters["ns_per_dof"] = C(updates * br.tendons, C::kIsRate | C::kInvert);
  bench.counters["joint_updates_per_s"] = C(updates * B, C::kIsRate);
  bench.counters["chars_60hz_per_core"] = C(updates / 60.0, C::kIsRate);
  bench.SetLabel(sinew::batch_isa_name(isa));
}

// The memory bound: memcpy of as many bytes as the update of the same scene touches.
void BM_StreamCopy(benchmark::State& bench, const char* model, int characters,
                   Pose pose = kFull) {
  const Scene s = make_scene(model, characters, pose == kCompact);
  const std::size_t n = s.bytes();
  std::vector<char> from(n, 1), to(n, 0);
  for (auto _ : bench) {
    std::memcpy(to.data(), from.data(), n);
    benchmark::DoNotOptimize(to.data());
    benchmark::ClobberMemory();
  }
  bench.counters["ns_per_update"] = benchmark::Counter(
      static_cast<double>(bench.iterations()) * characters,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  bench.SetBytesProcessed(static_cast<std::int64_t>(bench.iterations() * n));
}

constexpr int kK2 = 1024, kK3 = 65536;

int cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

}  // namespace

BENCHMARK_CAPTURE(BM_Batch, K1/human, "human.xml", 1, 1);
BENCHMARK_CAPTURE(BM_Batch, K2/human, "human.xml", kK2, 1);
BENCHMARK_CAPTURE(BM_Batch, K3/human, "human.xml", kK3, 1);
BENCHMARK_CAPTURE(BM_StreamCopy, K2/human, "human.xml", kK2);
BENCHMARK_CAPTURE(BM_StreamCopy, K3/human, "human.xml", kK3);
BENCHMARK_CAPTURE(BM_Batch, K1/centipede, "centipede.xml", 1, 1);
BENCHMARK_CAPTURE(BM_Batch, K2/centipede, "centipede.xml", kK2, 1);
BENCHMARK_CAPTURE(BM_Batch, K3/centipede, "centipede.xml", kK3, 1);
BENCHMARK_CAPTURE(BM_StreamCopy, K2/centipede, "centipede.xml", kK2);
BENCHMARK_CAPTURE(BM_StreamCopy, K3/centipede, "centipede.xml", kK3);
// The compact pose (batch.hpp): bone ends and rotations, muscle centres and radii.
BENCHMARK_CAPTURE(BM_Batch, K1/human/pose:compact, "human.xml", 1, 1, kCompact);
BENCHMARK_CAPTURE(BM_Batch, K2/human/pose:compact, "human.xml", kK2, 1, kCompact);
BENCHMARK_CAPTURE(BM_Batch, K3/human/pose:compact, "human.xml", kK3, 1, kCompact);
BENCHMARK_CAPTURE(BM_StreamCopy, K2/human/pose:compact, "human.xml", kK2, kCompact);
BENCHMARK_CAPTURE(BM_StreamCopy, K3/human/pose:compact, "human.xml", kK3, kCompact);
BENCHMARK_CAPTURE(BM_Batch, K1/centipede/pose:compact, "centipede.xml", 1, 1, kCompact);
BENCHMARK_CAPTURE(BM_Batch, K2/centipede/pose:compact, "centipede.xml", kK2, 1, kCompact);
BENCHMARK_CAPTURE(BM_Batch, K3/centipede/pose:compact, "centipede.xml", kK3, 1, kCompact);
BENCHMARK_CAPTURE(BM_StreamCopy, K2/centipede/pose:compact, "centipede.xml", kK2, kCompact);
BENCHMARK_CAPTURE(BM_StreamCopy, K3/centipede/pose:compact, "centipede.xml", kK3, kCompact);
// One character into its own records (batch_update_one), the layout of a single character.
BENCHMARK_CAPTURE(BM_One, K1/human/one, "human.xml", kFull);
BENCHMARK_CAPTURE(BM_One, K1/human/one/pose:compact, "human.xml", kCompact);
BENCHMARK_CAPTURE(BM_One, K1/centipede/one, "centipede.xml", kFull);
BENCHMARK_CAPTURE(BM_One, K1/centipede/one/pose:compact, "centipede.xml", kCompact);
BENCHMARK_CAPTURE(BM_One, K1/human/one/isa:baseline, "human.xml", kFull, sinew::BatchIsa::baseline);
// The build's baseline instruction set (SSE2 on x86-64) on a CPU that has more.
BENCHMARK_CAPTURE(BM_Batch, K1/human/isa:baseline, "human.xml", 1, 1, kFull, sinew::BatchIsa::baseline);
BENCHMARK_CAPTURE(BM_Batch, K2/human/isa:baseline, "human.xml", kK2, 1, kFull,
                  sinew::BatchIsa::baseline);
BENCHMARK_CAPTURE(BM_Batch, K2/centipede/isa:baseline, "centipede.xml", kK2, 1, kFull,
                  sinew::BatchIsa::baseline);
// AVX2+FMA at most, on a CPU with AVX-512: the 8-lane kernel on the 16-lane blocks.
BENCHMARK_CAPTURE(BM_Batch, K2/human/isa:avx2, "human.xml", kK2, 1, kFull, sinew::BatchIsa::avx2);
BENCHMARK_CAPTURE(BM_Batch, K2/centipede/isa:avx2, "centipede.xml", kK2, 1, kFull,
                  sinew::BatchIsa::avx2);
// Multithreaded: OpenMP over every core of the machine (per-core counters divide by them).
BENCHMARK_CAPTURE(BM_Batch, K2/human/threads:all, "human.xml", kK2,
                  cores())->UseRealTime();
BENCHMARK_CAPTURE(BM_Batch, K3/human/threads:all, "human.xml", kK3,
                  cores())->UseRealTime();
BENCHMARK_CAPTURE(BM_Batch, K3/centipede/threads:all, "centipede.xml", kK3,
                  cores())->UseRealTime();

// Where the crowd falls out of each cache level: the human from 8 to 65,536 characters.
void BM_BatchSweep(benchmark::State& bench) {
  BM_Batch(bench, "human.xml", static_cast<int>(bench.range(0)), 1,
           bench.range(1) ? kCompact : kFull);
}
BENCHMARK(BM_BatchSweep)->ArgNames({"n", "compact"})->ArgsProduct({{8, 32, 128, 512, 1024, 2048, 8192, kK3}, {0, 1}});

BENCHMARK_MAIN();
