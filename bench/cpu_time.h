// CPU time of this process, for benchmarks that report per-core figures.
#pragma once

#include <time.h>

namespace flatslide {

inline double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace flatslide
