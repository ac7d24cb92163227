// Deterministic benchmark maps "drawn by us": a maze of rooms with doors and
// furniture, any size (the benchmark uses 2000 x 2000 cells at 5 cm).
#pragma once

#include <cstdint>

#include "slamnav/planning/OccupancyGrid.h"

namespace slamnav::bench {

struct OfficeMapSpec {
  int cells = 2000;             ///< square side in cells
  double resolution_m = 0.05;
  double room_m = 10.0;         ///< room pitch
  double wall_m = 0.2;
  double door_m = 1.2;
  double extra_door_fraction = 0.15;  ///< doors beyond the spanning tree (loops)
  int furniture_per_room = 3;
  std::uint64_t seed = 2024;
};

planning::OccupancyGrid makeOfficeMap(const OfficeMapSpec& spec);

}  // namespace slamnav::bench
