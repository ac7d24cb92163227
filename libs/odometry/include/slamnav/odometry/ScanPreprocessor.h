// Scan preprocessing: invalid beams and range limits out, laser pose applied,
// then voxel decimation (fixed or density-adaptive). Pure: values in, values out.
#pragma once

#include <string>

#include "slamnav/odometry/Scan.h"

namespace slamnav::odometry {

/// INI section [preprocess].
struct PreprocessParams {
  double min_range_m = 0.1;   ///< closer returns (robot body, dust) are dropped
  double max_range_m = 30.0;  ///< farther returns (and "no echo" max readings) are dropped
  std::string decimation = "voxel";  ///< none | voxel | adaptive
  double voxel_size_m = 0.05;        ///< voxel edge for decimation = voxel
  // decimation = adaptive: s = ref_voxel_m * (N / ref_points)^(-1/2), clamped.
  // (A planar scan's density goes with N per area, hence the 2D exponent -1/2;
  // the 3D rule 0.5*(N/1e4)^-0.33 of the seed would give ~1.9 m voxels for a
  // 180-beam scan, which erases the structure of an indoor room.)
  double adaptive_ref_voxel_m = 0.05;
  double adaptive_ref_points = 360;
  double adaptive_min_voxel_m = 0.02;
  double adaptive_max_voxel_m = 0.3;

  template <class V>
  void visit(V& v);
  void validate() const;
};

/// Range limits and validity, then each beam into the base frame (T_base_laser applied).
Points2 scanToPoints(const PolarScan& scan, double min_range_m, double max_range_m);

/// One point per occupied voxel of edge `voxel_m` (the first seen, so real
/// measurements are kept, not averages); order of first occurrence kept.
Points2 voxelDownsample(const Points2& points, double voxel_m);

/// Voxel edge of the density-adaptive rule for a scan of `n_points` valid points.
double adaptiveVoxelSize(std::size_t n_points, const PreprocessParams& p);

/// The whole preprocessing: points in the base frame, decimated.
Points2 preprocessScan(const PolarScan& scan, const PreprocessParams& p);

}  // namespace slamnav::odometry

#include "slamnav/config/Field.h"

namespace slamnav::odometry {
template <class V>
void PreprocessParams::visit(V& v) {
  v.field("min_range_m", min_range_m, "returns closer than this are dropped", config::nonNegative());
  v.field("max_range_m", max_range_m, "returns at or beyond this are dropped", config::positive());
  v.field("decimation", decimation, "none | voxel | adaptive", config::Choices{{"none", "voxel", "adaptive"}});
  v.field("voxel_size_m", voxel_size_m, "voxel edge when decimation = voxel", config::positive());
  v.field("adaptive_ref_voxel_m", adaptive_ref_voxel_m, "adaptive: voxel at ref_points", config::positive());
  v.field("adaptive_ref_points", adaptive_ref_points, "adaptive: reference point count", config::positive());
  v.field("adaptive_min_voxel_m", adaptive_min_voxel_m, "adaptive: smallest voxel", config::positive());
  v.field("adaptive_max_voxel_m", adaptive_max_voxel_m, "adaptive: largest voxel", config::positive());
}
}  // namespace slamnav::odometry
