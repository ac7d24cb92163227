#pragma once
// CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID): what per-stage timings and the
// benchmarks report, because on a shared machine wall time measures the neighbours too.

#include <time.h>

namespace slamnav::common {

inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

inline double threadCpuMs() { return 1e3 * threadCpuSeconds(); }

/// Splits one thread's CPU time into consecutive stages: lap(acc) adds the time since
/// the previous lap (or construction / restart()) to acc.
class CpuLaps {
 public:
  CpuLaps() : mark_(threadCpuSeconds()) {}
  void lap(double& acc) {
    const double now = threadCpuSeconds();
    acc += now - mark_;
    mark_ = now;
  }
  /// Starts the next stage now, dropping the time since the last lap (timed elsewhere).
  void restart() { mark_ = threadCpuSeconds(); }

 private:
  double mark_;
};

}  // namespace slamnav::common
