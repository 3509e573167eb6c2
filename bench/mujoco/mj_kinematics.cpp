// Times mj_kinematics on one model: the median over repetitions of the mean ns per call.
// Built by bench/mujoco/compare.py against the libmujoco of the PyPI wheel.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mj_kinematics MODEL.xml\n");
    return 2;
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, error, sizeof error);
  if (!m) {
    std::fprintf(stderr, "%s: %s\n", argv[1], error);
    return 2;
  }
  mjData* d = mj_makeData(m);
  constexpr int kRepetitions = 9, kCalls = 200000;
  std::vector<double> ns;
  for (int r = 0; r < kRepetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kCalls; ++i) {
      d->qpos[i % m->nq] = 0.001 * (i % 1000);  // a new pose every call
      mj_kinematics(m, d);
    }
    const auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / kCalls);
  }
  std::sort(ns.begin(), ns.end());
  std::printf("{\"mujoco\": \"%s\", \"nbody\": %d, \"njnt\": %d, \"median_ns\": %.1f, \"min_ns\": %.1f}\n",
              mj_versionString(), m->nbody, m->njnt, ns[ns.size() / 2], ns.front());
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
