// The [world] section of a 3D scenario: a ground plane plus boxes and
// cylinders, given one by one or as evenly spaced rows (parked cars, trees,
// poles), and optional random clutter, all deterministic for a seed.
#pragma once

#include <cstdint>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/sim3d/World.h"

namespace slamnav::sim3d {

struct WorldParams {
  double ground_z_m = 0;
  double cell_size_m = 4;
  int ground_reflectivity = 15;
  int box_reflectivity = 70;
  int cylinder_reflectivity = 35;
  /// Groups of 7: cx_m cy_m size_x_m size_y_m z_min_m z_max_m yaw_deg.
  std::vector<double> boxes;
  /// Groups of 5: cx_m cy_m radius_m z_min_m z_max_m.
  std::vector<double> cylinders;
  /// Groups of 8: x0 y0 x1 y1 count size_along_m size_across_m height_m (boxes evenly from (x0,y0) to (x1,y1), aligned with the row).
  std::vector<double> box_rows;
  /// Groups of 7: x0 y0 x1 y1 count radius_m height_m.
  std::vector<double> cylinder_rows;
  /// Groups of 4: x_min y_min x_max y_max: areas filled with random clutter.
  std::vector<double> clutter_areas;
  int clutter_per_area = 0;
  double clutter_clearance_m = 3;  ///< no clutter closer than this to the driven path

  template <class V>
  void visit(V& v) {
    v.field("ground_z_m", ground_z_m, "height of the ground plane");
    v.field("cell_size_m", cell_size_m, "ray-casting grid cell", config::between(0.5, 100));
    v.field("ground_reflectivity", ground_reflectivity, "lidar reflectivity of the ground (0..255)", config::between(1, 255));
    v.field("box_reflectivity", box_reflectivity, "reflectivity of boxes", config::between(1, 255));
    v.field("cylinder_reflectivity", cylinder_reflectivity, "reflectivity of cylinders", config::between(1, 255));
    v.field("boxes", boxes, "boxes: groups of cx_m cy_m size_x_m size_y_m z_min_m z_max_m yaw_deg");
    v.field("cylinders", cylinders, "cylinders: groups of cx_m cy_m radius_m z_min_m z_max_m");
    v.field("box_rows", box_rows, "rows of boxes: groups of x0 y0 x1 y1 count size_along_m size_across_m height_m");
    v.field("cylinder_rows", cylinder_rows, "rows of cylinders: groups of x0 y0 x1 y1 count radius_m height_m");
    v.field("clutter_areas", clutter_areas, "random small boxes/cylinders inside: groups of x_min y_min x_max y_max");
    v.field("clutter_per_area", clutter_per_area, "clutter objects per area", config::between(0, 10000));
    v.field("clutter_clearance_m", clutter_clearance_m, "keep clutter this far from the driven path",
            config::nonNegative());
  }
  void validate() const;
};

/// Builds the world; `seed` drives the clutter, which keeps clutter_clearance_m
/// away from the points of `path_xy` (the driven path, sampled).
World buildWorld(const WorldParams& p, std::uint64_t seed, const std::vector<Eigen::Vector2d>& path_xy = {});

}  // namespace slamnav::sim3d
