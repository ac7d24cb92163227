// Thread CPU time: the machine is shared, so wall-clock time would measure the
// neighbours; CPU time of this thread is what a match costs.
#pragma once

#include <ctime>

namespace slamnav::bench {
inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace slamnav::bench
