// The single-skeleton update on the bundled models: one character, and a thousand sharing a rig.
#include <benchmark/benchmark.h>

#include <random>

#include "sinew/core/skeleton.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/io/xml.hpp"

namespace {

std::shared_ptr<const sinew::Rig> load(const char* name) {
  auto rig = sinew::load_rig(std::string(SINEW_MODELS_DIR) + "/" + name);
  if (!rig) std::abort();
  return rig.value();
}

// Commands that change every update, so nothing is skipped or cached.
void drive(sinew::State& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  s.command[rng() % s.command.size()] = u(rng);
}

void report(benchmark::State& bench, const sinew::Rig& rig, int characters) {
  const double updates = static_cast<double>(bench.iterations()) * characters;
  bench.counters["ns_per_update"] =
      benchmark::Counter(updates, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  bench.counters["tendon_updates_per_s"] =
      benchmark::Counter(updates * rig.tendon_count(), benchmark::Counter::kIsRate);
}

void BM_UpdateOne(benchmark::State& bench, const char* model) {
  const auto rig = load(model);
  sinew::State s = sinew::make_state(*rig);
  std::mt19937 rng(1);
  for (auto _ : bench) {
    drive(s, rng);
    sinew::update(*rig, s, 1.0 / 60);
    benchmark::DoNotOptimize(s.end.data());
  }
  report(bench, *rig, 1);
}

// The paper's forward-facing class: update plus the world-space bones and muscle ellipsoids.
void BM_SkeletonUpdate(benchmark::State& bench, const char* model) {
  sinew::Skeleton sk(load(model));
  const auto& rig = sk.rig();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  for (auto _ : bench) {
    (void)sk.contract(static_cast<int>(rng() % rig.muscle_count()), u(rng));
    sk.update(1.0 / 60);
    benchmark::DoNotOptimize(sk.muscles().data());
  }
  report(bench, rig, 1);
}

void BM_UpdateThousand(benchmark::State& bench, const char* model) {
  const auto rig = load(model);
  constexpr int kCharacters = 1000;
  std::vector<sinew::State> crowd(kCharacters, sinew::make_state(*rig));
  std::mt19937 rng(1);
  for (auto _ : bench) {
    for (sinew::State& s : crowd) {
      drive(s, rng);
      sinew::update(*rig, s, 1.0 / 60);
    }
    benchmark::DoNotOptimize(crowd.back().end.data());
  }
  report(bench, *rig, kCharacters);
}

void BM_LoadHuman(benchmark::State& bench) {
  for (auto _ : bench) benchmark::DoNotOptimize(load("human.xml"));
}

}  // namespace

BENCHMARK_CAPTURE(BM_UpdateOne, human, "human.xml");
BENCHMARK_CAPTURE(BM_UpdateOne, dog, "dog.xml");
BENCHMARK_CAPTURE(BM_UpdateOne, arm, "arm.xml");
BENCHMARK_CAPTURE(BM_SkeletonUpdate, human, "human.xml");
BENCHMARK_CAPTURE(BM_UpdateThousand, human, "human.xml");
BENCHMARK(BM_LoadHuman);

BENCHMARK_MAIN();
