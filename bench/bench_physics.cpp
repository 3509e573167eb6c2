// Ragdoll physics: one human ragdoll step at 240 Hz (standing, alive, feet on the ground), and a
// hundred ragdolls in one world; the bundled scenes' shapes (tests/physics) on the same models.
#include <benchmark/benchmark.h>

#include "sinew/physics.hpp"
#include "sinew/xml.hpp"

namespace {

std::shared_ptr<const sinew::Rig> human() {
  auto rig = sinew::load_rig(std::string(SINEW_MODELS_DIR) + "/human.xml");
  if (!rig) std::abort();
  return rig.value();
}

// n humans in a row, alive and falling over limp at once (tone 0), so that none sleeps during a
// short benchmark: every step solves joints and ground contacts of tumbling bodies.
void add_humans(sinew::World& w, int n, double tone) {
  const auto rig = human();
  for (int k = 0; k < n; ++k) {
    sinew::CharacterDef def;
    def.tone = tone;
    def.body.translation = sinew::Vec3(1.0 * (k % 10), 0.03, 1.0 * (k / 10));
    if (!w.add_character(rig, def)) std::abort();
  }
}

// Sleeping off: a resting body costs almost nothing, and these measure the solver.
sinew::PhysicsSettings awake() {
  sinew::PhysicsSettings s;
  s.sleep_speed = 0.0;
  return s;
}

void report(benchmark::State& bench, int ragdolls) {
  bench.counters["s_per_ragdoll_step"] = benchmark::Counter(
      static_cast<double>(bench.iterations()) * ragdolls,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_RagdollStep(benchmark::State& bench) {
  const int n = static_cast<int>(bench.range(0));
  for (auto _ : bench) {
    bench.PauseTiming();
    sinew::World w(awake());
    add_humans(w, n, 0.0);
    bench.ResumeTiming();
    // A second of falling and landing: steps while the bodies move.
    for (int k = 0; k < 240; ++k) benchmark::DoNotOptimize(w.step());
  }
  report(bench, n * 240);
}
BENCHMARK(BM_RagdollStep)->Arg(1)->Arg(100)->Unit(benchmark::kMillisecond);

// A living human standing on its feet: joint drives, balance and ground contacts every step.
void BM_StandingRagdollStep(benchmark::State& bench) {
  sinew::World w(awake());
  add_humans(w, 1, 1.0);
  for (auto _ : bench) benchmark::DoNotOptimize(w.step());
  report(bench, 1);
}
BENCHMARK(BM_StandingRagdollStep)->Unit(benchmark::kMicrosecond);

// The same at other passes a substep (the argument): 4 was the default before 3.
void BM_StandingRagdollStepPasses(benchmark::State& bench) {
  sinew::PhysicsSettings set = awake();
  set.iterations = static_cast<int>(bench.range(0));
  sinew::World w(set);
  add_humans(w, 1, 1.0);
  for (auto _ : bench) benchmark::DoNotOptimize(w.step());
  report(bench, 1);
}
BENCHMARK(BM_StandingRagdollStepPasses)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
