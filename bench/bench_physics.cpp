// Ragdoll physics: one human ragdoll step at 240 Hz (standing, alive, feet on the ground), and a
// hundred ragdolls in one world; the bundled scenes' shapes (tests/physics) on the same models.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "articulation.hpp"
#include "sinew/physics/world.hpp"
#include "sinew/io/xml.hpp"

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

// n limp humans, a second of falling and landing: steps while the bodies move.
void tumble(benchmark::State& bench, int n, const sinew::PhysicsSettings& set) {
  for (auto _ : bench) {
    bench.PauseTiming();
    sinew::World w(set);
    add_humans(w, n, 0.0);
    bench.ResumeTiming();
    for (int k = 0; k < 240; ++k) benchmark::DoNotOptimize(w.step());
  }
  report(bench, n * 240);
}

// Sleeping off, with the character solver of argument 1 (0 xpbd, 1 articulated).
sinew::PhysicsSettings awake(std::int64_t solver) {
  sinew::PhysicsSettings s = awake();
  s.solver = solver == 1 ? sinew::Solver::articulated : sinew::Solver::xpbd;
  return s;
}

// Arguments: humans, solver (0 xpbd, 1 articulated).
void BM_RagdollStep(benchmark::State& bench) {
  tumble(bench, static_cast<int>(bench.range(0)), awake(bench.range(1)));
}
BENCHMARK(BM_RagdollStep)->Args({1, 0})->Args({100, 0})->Args({1, 1})->Args({100, 1})->Unit(benchmark::kMillisecond);

// Five limp humans dropped lying, one above another 0.6 m apart (a little offset), for 2 s:
// each lands on the one below and slides or rolls off, so that most steps solve contacts
// between characters. Argument: solver (0 xpbd, 1 articulated).
void BM_RagdollPile(benchmark::State& bench) {
  const auto rig = human();
  for (auto _ : bench) {
    bench.PauseTiming();
    sinew::World w(awake(bench.range(0)));
    for (int k = 0; k < 5; ++k) {
      sinew::CharacterDef def;
      def.tone = 0.0;
      def.body.translation = sinew::Vec3(0.1 * k, 0.3 + 0.6 * k, 0);
      def.body.rotation = sinew::Quat(std::sqrt(0.5), std::sqrt(0.5), 0, 0);  // lying, face down
      if (!w.add_character(rig, def)) std::abort();
    }
    bench.ResumeTiming();
    for (int k = 0; k < 480; ++k) benchmark::DoNotOptimize(w.step());
  }
  report(bench, 5 * 480);
}
BENCHMARK(BM_RagdollPile)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The shins' flexors hold the toes up so that the soles are level (as in tests/physics), and the
// body takes that pose at rest. They start at their command (set_activation), as in a body that
// has been standing: every stand-up, a crowd's first as a lone body's later ones, starts from
// the same settled pose, rather than the first with the toes still rising.
void stand_up(sinew::World& w, int c) {
  sinew::Skeleton& s = w.skeleton(c);
  for (const char* shin : {"tibialis_anterior_l", "tibialis_anterior_r"}) {
    const int m = s.rig().muscle_index.find(shin);
    if (m < 0 || !s.contract(m, 0.9) || !s.set_activation(m, 0.9)) std::abort();
  }
  s.update(0.0);
  w.reset_pose(c);
}

// A living human standing on flat feet (the shins' flexors lift the toes until the soles are
// level, as in tests/physics), the world's only body. It stands for several seconds and then
// loses its balance, so every 2 s of steps it is stood up again (not timed).
struct Standing {
  sinew::World world;
  int character;
  int steps = 0;
  explicit Standing(const sinew::PhysicsSettings& set) : world(set) {
    sinew::CharacterDef def;
    def.body.translation = sinew::Vec3(0, 0.03, 0);
    character = world.add_character(human(), def).value();
    stand_up();
  }
  void stand_up() {
    ::stand_up(world, character);
    steps = 0;
  }
  void step(benchmark::State& bench) {
    if (++steps > 480) {
      bench.PauseTiming();
      stand_up();
      bench.ResumeTiming();
    }
    benchmark::DoNotOptimize(world.step());
  }
};

// Joint drives, balance and ground contacts under the feet every step.
// Argument: solver (0 xpbd, 1 articulated).
void BM_StandingRagdollStep(benchmark::State& bench) {
  Standing h(awake(bench.range(0)));
  for (auto _ : bench) h.step(bench);
  report(bench, 1);
}
BENCHMARK(BM_StandingRagdollStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The same body waving (models/clips/wave.xml, looped) as a blended ragdoll (fully physical,
// its muscles pulling toward the clip's pose): the clip moves the muscles' targets every step,
// so that the kinematic driver poses its bones every step too (a body whose commands have
// settled skips that). Argument: solver (0 xpbd, 1 articulated).
void BM_WavingRagdollStep(benchmark::State& bench) {
  Standing h(awake(bench.range(0)));
  sinew::Skeleton& s = h.world.skeleton(h.character);
  const auto clip = sinew::load_clip(std::string(SINEW_MODELS_DIR) + "/clips/wave.xml", s.rig());
  if (!clip || !s.play(clip.value())) std::abort();
  for (auto _ : bench) h.step(bench);
  report(bench, 1);
}
BENCHMARK(BM_WavingRagdollStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The same with the argument's passes in every substep of every step (min_iterations =
// iterations): 3 is the full count, which a standing body's slow steps cut to 1 by default.
void BM_StandingRagdollStepFixedPasses(benchmark::State& bench) {
  sinew::PhysicsSettings set = awake(0);
  set.iterations = set.min_iterations = static_cast<int>(bench.range(0));
  Standing h(set);
  for (auto _ : bench) h.step(bench);
  report(bench, 1);
}
BENCHMARK(BM_StandingRagdollStepFixedPasses)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);

// A tumbling limp human with every pass in every step, against BM_RagdollStep/1.
void BM_RagdollStepFixedPasses(benchmark::State& bench) {
  sinew::PhysicsSettings set = awake(0);
  set.min_iterations = set.iterations;
  tumble(bench, 1, set);
}
BENCHMARK(BM_RagdollStepFixedPasses)->Unit(benchmark::kMillisecond);

// A hundred living humans standing in a 10 x 10 grid, 1.5 m apart, for 2 s (480 steps, after a
// stand-up that is not timed; the steps in which their feet settle onto the ground, taking every
// pass, are); every quarter second the first argument's number of them is shoved (40 N s at the
// pelvis), and with the xpbd solver those take every pass while the others stand in slow steps.
// Second argument: solver (0 xpbd, 1 articulated).
void BM_StandingCrowd(benchmark::State& bench) {
  const int shoved = static_cast<int>(bench.range(0));
  sinew::World w(awake(bench.range(1)));
  const auto rig = human();
  std::vector<int> crowd;
  for (int k = 0; k < 100; ++k) {
    sinew::CharacterDef def;
    def.body.translation = sinew::Vec3(1.5 * (k % 10), 0.03, 1.5 * (k / 10));
    crowd.push_back(w.add_character(rig, def).value());
  }
  int next = 0;
  for (auto _ : bench) {
    bench.PauseTiming();
    for (const int c : crowd) stand_up(w, c);
    bench.ResumeTiming();
    for (int k = 1; k <= 480; ++k) {
      if (k % 60 == 0) {
        for (int n = 0; n < shoved; ++n) {
          const int c = crowd[static_cast<std::size_t>(next++ % 100)];
          if (!w.apply_impulse(c, 0, w.bone_center(c, 0), sinew::Vec3(0, 0, 40))) std::abort();
        }
      }
      benchmark::DoNotOptimize(w.step());
    }
  }
  report(bench, 100 * 480);
}
BENCHMARK(BM_StandingCrowd)
    ->ArgsProduct({{0, 1, 10, 100}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The reduced-coordinate articulation (src/physics/articulation.hpp) alone, without a world: one
// human, a second of falling from standing onto the ground, one step of 1/240 s a step and no
// substeps. Argument 0: limp; 1: every joint driven toward the rest pose (300 N m/rad, at most
// 150 N m), a stiff body that topples whole.
void BM_ArticulationStep(benchmark::State& bench) {
  const auto rig = human();
  const auto radii = sinew::capsule_radii(*rig, {}, 1.0);
  const auto bodies = sinew::capsule_bodies(*rig, 1.0, radii.value(), 1000.0);
  std::vector<sinew::JointDrive> drives;
  if (bench.range(0) == 1) drives.assign(rig->tendon_count(), {0.0, 300.0, 150.0, 150.0, 10.0});
  const sinew::PlaneShape ground;
  const sinew::ArticulationSettings set;
  std::vector<double> rest(rig->tendon_count(), 0.0);
  std::vector<sinew::ArticulationContact> contacts;
  for (auto _ : bench) {
    bench.PauseTiming();
    sinew::Articulation a = sinew::Articulation::build(*rig, 1.0, bodies).value();
    a.set_pose(a.center(0) + sinew::Vec3(0, 0.03, 0), a.rotation(0), rest);
    a.apply_impulse(0, a.center(0), sinew::Vec3(0, 0, 20));  // a shove, so that it falls
    bench.ResumeTiming();
    for (int k = 0; k < 240; ++k) {
      contacts.clear();
      sinew::plane_contacts(a, {&ground, 1}, contacts);
      a.step(1.0 / 240.0, set, drives, contacts);
    }
    benchmark::DoNotOptimize(a.center(0));
  }
  report(bench, 240);
}
BENCHMARK(BM_ArticulationStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
