// Sweep preprocessing: range limits, optional LOAM features (on the full-rate
// rings, before anything thins them), optional ground segmentation, then a
// fixed or density-adaptive voxel filter. Pure: values in, values out.
// INI section [preprocess3d].
#pragma once

#include <string>

#include "slamnav/config/Field.h"
#include "slamnav/odometry3d/Cloud3.h"
#include "slamnav/odometry3d/GroundSegmentation.h"
#include "slamnav/odometry3d/LoamFeatures.h"

namespace slamnav::odometry3d {

struct Preprocess3DParams {
  double min_range_m = 1.0;    ///< the car body and the sensor's dead zone
  double max_range_m = 100.0;
  std::string voxel = "adaptive";  ///< none | fixed | adaptive
  double voxel_m = 0.5;            ///< voxel = fixed
  // voxel = adaptive (seed 001 §3.1): voxel = ref_voxel_m * (N / ref_points)^-exponent, clamped.
  double adaptive_ref_voxel_m = 0.5;
  double adaptive_ref_points = 10000;
  double adaptive_exponent = 0.33;
  double adaptive_min_voxel_m = 0.2;
  double adaptive_max_voxel_m = 1.5;
  std::string ground = "none";  ///< none | remove | thin (ground voxel ground_voxel_m)
  double ground_voxel_m = 1.0;
  GroundParams ground_params;
  std::string features = "none";  ///< none | loam (keep only edge + planar points)
  FeatureParams feature_params;

  template <class V>
  void visit(V& v);
  void validate() const {
    if (max_range_m <= min_range_m) throw config::InvalidParam("max_range_m", "must be > min_range_m");
    if (adaptive_max_voxel_m < adaptive_min_voxel_m)
      throw config::InvalidParam("adaptive_max_voxel_m", "must be >= adaptive_min_voxel_m");
  }
};

struct PreprocessStats {
  std::size_t input = 0, in_range = 0, features = 0, ground = 0, output = 0;
  double voxel_m = 0;  ///< the voxel edge used (0: none)
};

Cloud3 preprocess(const Cloud3& cloud, const Preprocess3DParams& p);
/// The same, with what each step kept.
Cloud3 preprocess(const Cloud3& cloud, const Preprocess3DParams& p, PreprocessStats& stats);

template <class V>
void Preprocess3DParams::visit(V& v) {
  v.field("min_range_m", min_range_m, "closer returns are dropped", config::nonNegative());
  v.field("max_range_m", max_range_m, "returns at or beyond are dropped", config::positive());
  v.field("voxel", voxel, "none | fixed | adaptive", config::Choices{{"none", "fixed", "adaptive"}});
  v.field("voxel_m", voxel_m, "voxel edge when voxel = fixed", config::positive());
  v.field("adaptive_ref_voxel_m", adaptive_ref_voxel_m, "adaptive: voxel at ref_points", config::positive());
  v.field("adaptive_ref_points", adaptive_ref_points, "adaptive: reference point count", config::positive());
  v.field("adaptive_exponent", adaptive_exponent, "adaptive: density exponent (1/3 in 3D)", config::between(0, 2));
  v.field("adaptive_min_voxel_m", adaptive_min_voxel_m, "adaptive: smallest voxel", config::positive());
  v.field("adaptive_max_voxel_m", adaptive_max_voxel_m, "adaptive: largest voxel", config::positive());
  v.field("ground", ground, "none | remove | thin", config::Choices{{"none", "remove", "thin"}});
  v.field("ground_voxel_m", ground_voxel_m, "voxel of ground points when ground = thin", config::positive());
  v.field("ground_sensor_height_m", ground_params.sensor_height_m, "ground expected at z = -this", config::anyValue());
  v.field("ground_seed_band_m", ground_params.seed_band_m, "initial ground band", config::positive());
  v.field("ground_distance_m", ground_params.distance_m, "ground: within this of the plane", config::positive());
  v.field("ground_max_slope_deg", ground_params.max_slope_deg, "steeper plane = no ground", config::between(0, 90));
  v.field("ground_iterations", ground_params.iterations, "plane refits", config::between(1, 20));
  v.field("features", features, "none | loam", config::Choices{{"none", "loam"}});
  v.field("feature_half_window", feature_params.half_window, "curvature neighbours per side", config::between(1, 20));
  v.field("feature_sectors", feature_params.sectors, "azimuth sectors per ring", config::between(1, 64));
  v.field("feature_edges_per_sector", feature_params.edges_per_sector, "edges per sector", config::between(0, 1000));
  v.field("feature_planar_per_sector", feature_params.planar_per_sector, "planar points per sector",
          config::between(0, 10000));
  v.field("feature_edge_threshold", feature_params.edge_threshold, "edge: curvature above", config::positive());
  v.field("feature_planar_threshold", feature_params.planar_threshold, "planar: curvature below", config::positive());
  v.field("feature_max_edges_per_sweep", feature_params.max_edges_per_sweep, "seed cap on edges (by curvature)",
          config::between(0, 1000000));
  v.field("feature_max_planar_per_sweep", feature_params.max_planar_per_sweep, "cap on planar points",
          config::between(0, 1000000));
}

}  // namespace slamnav::odometry3d
