#include "slamnav/common/PeakMemory.h"

#include <sys/resource.h>

namespace slamnav::common {

double peakRssMiB() {
  struct rusage ru {};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux reports KiB
}

}  // namespace slamnav::common
