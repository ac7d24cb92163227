// Occupancy grid parameters, INI section [grid_map]: geometry, the Bayesian
// cell update of scan insertion and the likelihood model later used for
// localisation on the map (MRPT COccupancyGridMap2D options).
#pragma once

#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::mapping {

struct GridMapParams {
  double resolution_m = 0.05;
  bool fit_bounds_to_scans = true;  ///< else the fixed bounds below (the grid still grows)
  double bounds_margin_m = 2.0;
  double x_min_m = -10, x_max_m = 10, y_min_m = -10, y_max_m = 10;

  double max_grid_cells = 100e6;  ///< refuse larger grids (diverged poses), 1 byte per cell
  double max_insertion_range_m = 30.0;
  double occupied_update_certainty = 0.65;  ///< (0.5, 1): strength of one hit
  double free_update_certainty = 0.55;      ///< weaker than a hit, keeps thin walls (0 = as occupied)
  bool invalid_ranges_as_free = true;       ///< no-echo beams clear space
  int decimation = 1;
  bool widen_beams_with_distance = false;

  std::string likelihood_method = "likelihood_field_thrun";
  double lf_sigma_hit_m = 0.35;
  double lf_max_correspondence_m = 0.3;
  double lf_z_hit = 0.95, lf_z_random = 0.05;
  double lf_max_range_m = 81.0;
  int lf_decimation = 5;

  template <class V>
  void visit(V& v) {
    v.field("resolution_m", resolution_m, "cell size", config::between(0.005, 10));
    v.field("fit_bounds_to_scans", fit_bounds_to_scans, "size the grid to the scan endpoints");
    v.field("bounds_margin_m", bounds_margin_m, "free border around the endpoints", config::nonNegative());
    v.field("x_min_m", x_min_m, "initial bounds (when not fitted)");
    v.field("x_max_m", x_max_m, "initial bounds (when not fitted)");
    v.field("y_min_m", y_min_m, "initial bounds (when not fitted)");
    v.field("y_max_m", y_max_m, "initial bounds (when not fitted)");
    v.field("max_grid_cells", max_grid_cells, "refuse to build a larger grid (e.g. diverged poses)",
            config::positive());
    v.field("max_insertion_range_m", max_insertion_range_m, "beams are inserted up to this range", config::positive());
    v.field("occupied_update_certainty", occupied_update_certainty, "Bayesian update of a hit",
            {0.5, 1.0, true, false});
    v.field("free_update_certainty", free_update_certainty, "update of a traversed cell (0 = as occupied)",
            config::between(0, 1));
    v.field("invalid_ranges_as_free", invalid_ranges_as_free, "beams without echo clear space up to the max range");
    v.field("decimation", decimation, "insert one beam out of N", config::atLeast(1));
    v.field("widen_beams_with_distance", widen_beams_with_distance, "rays widen with range");
    v.field("likelihood_method", likelihood_method, "scan likelihood model for localisation",
            config::Choices{{"likelihood_field_thrun", "likelihood_field_ii", "ray_tracing", "consensus",
                             "mean_information", "cells_difference"}});
    v.field("lf_sigma_hit_m", lf_sigma_hit_m, "likelihood field: range sigma", config::positive());
    v.field("lf_max_correspondence_m", lf_max_correspondence_m, "likelihood field: search radius",
            config::positive());
    v.field("lf_z_hit", lf_z_hit, "likelihood field: hit weight", config::between(0, 1));
    v.field("lf_z_random", lf_z_random, "likelihood field: random weight", config::between(0, 1));
    v.field("lf_max_range_m", lf_max_range_m, "likelihood field: sensor max range", config::positive());
    v.field("lf_decimation", lf_decimation, "likelihood field: one beam out of N", config::atLeast(1));
  }
  void validate() const;
};

/// Occupancy grid output thresholds (ROS map_server conventions), used by the
/// PNG writer and the statistics.
struct OccupancyThresholds {
  double occupied = 0.65;  ///< p(occupied) above: occupied
  double free = 0.196;     ///< p(occupied) below: free
};

}  // namespace slamnav::mapping
