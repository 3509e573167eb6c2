// Times mj_step on a ragdoll: a second (240 steps at 1/240 s) from the model's initial state,
// the same falling and landing as sinew's BM_RagdollStep/1; the median over repetitions of the
// mean ns per step, in the thread's CPU time, as google-benchmark times sinew's cases.
// Built by bench/mujoco/ragdoll.py against the libmujoco of the PyPI wheel.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "mj_harness.hpp"

int main(int argc, char** argv) {
  mjModel* m = load_model(argc, argv, "mj_ragdoll");
  if (!m) return 2;
  mjData* d = mj_makeData(m);
  constexpr int kRepetitions = 15, kSteps = 240;
  std::vector<double> ns;
  double start_height = 0.0, end_height = 0.0;
  int most_contacts = 0;
  for (int r = 0; r < kRepetitions; ++r) {
    mj_resetData(m, d);
    mj_forward(m, d);
    start_height = d->xpos[3 * 1 + 1];  // the root body's origin, y
    const double t0 = cpu_ns();
    for (int i = 0; i < kSteps; ++i) {
      mj_step(m, d);
      most_contacts = std::max(most_contacts, d->ncon);
    }
    ns.push_back((cpu_ns() - t0) / kSteps);
    end_height = d->xpos[3 * 1 + 1];
  }
  std::sort(ns.begin(), ns.end());
  std::printf("{\"mujoco\": \"%s\", \"nbody\": %d, \"njnt\": %d, \"ngeom\": %d, \"median_ns\": %.1f, "
              "\"min_ns\": %.1f, \"root_start_y\": %.4f, \"root_end_y\": %.4f, \"most_contacts\": %d}\n",
              mj_versionString(), m->nbody, m->njnt, m->ngeom, ns[ns.size() / 2], ns.front(), start_height,
              end_height, most_contacts);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
