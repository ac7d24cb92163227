// Occupancy grid from posed 2D scans (MRPT COccupancyGridMap2D, Bayesian
// log-odds updates along every beam). Incremental, or in one call.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "slamnav/mapping/GridMapParams.h"
#include "slamnav/mapping/PosedScan.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::mapping {

class GridMapBuilder {
 public:
  /// The grid starts with the fixed bounds of `params` and grows as needed.
  explicit GridMapBuilder(const GridMapParams& params);
  /// The grid starts with the given bounds (metres).
  GridMapBuilder(const GridMapParams& params, double x_min, double x_max, double y_min, double y_max);
  ~GridMapBuilder();
  GridMapBuilder(const GridMapBuilder&) = delete;
  GridMapBuilder& operator=(const GridMapBuilder&) = delete;

  /// Insert one scan; false when MRPT rejects it (e.g. not horizontal).
  bool insert(const PosedScan& s);
  std::size_t inserted() const { return inserted_; }
  std::size_t rejected() const { return rejected_; }

  /// The grid so far (shared, keeps growing with later inserts).
  std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid() const { return grid_; }

 private:
  std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid_;
  std::size_t inserted_ = 0, rejected_ = 0;
};

/// Bounds [x_min, x_max, y_min, y_max] of every beam endpoint (clipped at
/// `max_range_m`) and robot position, grown by `margin_m`.
std::array<double, 4> scanBounds(const std::vector<PosedScan>& scans, double max_range_m, double margin_m);

/// Build a grid from all scans (sized to their endpoints when
/// params.fit_bounds_to_scans). Throws common::Error when the grid would exceed
/// params.max_grid_cells.
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> buildGridMap(const std::vector<PosedScan>& scans,
                                                              const GridMapParams& params);

}  // namespace slamnav::mapping
