// What bench/mujoco's timing harnesses share: the thread's CPU time, as google-benchmark times
// sinew's single-threaded cases, and the one model the command line names.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdio>
#include <ctime>

inline double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

// The model of `program MODEL.xml`, or null after saying why on stderr.
inline mjModel* load_model(int argc, char** argv, const char* program) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MODEL.xml\n", program);
    return nullptr;
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, error, sizeof error);
  if (!m) std::fprintf(stderr, "%s: %s\n", argv[1], error);
  return m;
}
