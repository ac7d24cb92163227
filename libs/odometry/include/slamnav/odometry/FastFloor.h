// std::floor to an integer without the libm call (the build targets
// baseline x86-64, which has no rounding instruction, so std::floor is a call
// through the PLT on every nearest-neighbour query and voxel key). The same
// integer as (long)std::floor(v) for every v with |v| < 2^52; beyond (and for
// NaN) it defers to std::floor.
#pragma once

#include <cmath>

namespace slamnav::odometry::detail {

inline long floorToLong(double v) {
  if (!(std::abs(v) < 4503599627370496.0)) return long(std::floor(v));
  const long t = long(v);  // truncation toward zero, exact here
  return double(t) > v ? t - 1 : t;
}

/// int(std::floor(v)) for grid cells and voxel keys: floorToLong where the
/// result fits an int (|v| < 2e9), std::floor beyond.
inline int floorToInt(double v) {
  if (!(std::abs(v) < 2e9)) return int(std::floor(v));
  return int(floorToLong(v));
}

}  // namespace slamnav::odometry::detail
