// Peak resident set size of this process, for run reports.
#pragma once

namespace slamnav::common {

/// Peak RSS in MiB (getrusage), 0 when unavailable.
double peakRssMiB();

}  // namespace slamnav::common
