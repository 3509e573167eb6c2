// Times mj_kinematics on one model: the median over repetitions of the mean ns per call, in
// the thread's CPU time, as google-benchmark times sinew's single-threaded cases.
// Built by bench/mujoco/compare.py against the libmujoco of the PyPI wheel.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "mj_harness.hpp"

int main(int argc, char** argv) {
  mjModel* m = load_model(argc, argv, "mj_kinematics");
  if (!m) return 2;
  mjData* d = mj_makeData(m);
  constexpr int kRepetitions = 9, kCalls = 200000;
  std::vector<double> ns;
  for (int r = 0; r < kRepetitions; ++r) {
    const double t0 = cpu_ns();
    for (int i = 0; i < kCalls; ++i) {
      d->qpos[i % m->nq] = 0.001 * (i % 1000);  // a new pose every call
      mj_kinematics(m, d);
    }
    ns.push_back((cpu_ns() - t0) / kCalls);
  }
  std::sort(ns.begin(), ns.end());
  std::printf("{\"mujoco\": \"%s\", \"nbody\": %d, \"njnt\": %d, \"median_ns\": %.1f, \"min_ns\": %.1f}\n",
              mj_versionString(), m->nbody, m->njnt, ns[ns.size() / 2], ns.front());
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
