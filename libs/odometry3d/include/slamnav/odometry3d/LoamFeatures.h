// LOAM-style features (Zhang & Singh, RSS 2014, eq. 1): per ring, the curvature
// c = |sum_j (p_j - p_i)| / (|S| |p_i|) over `half_window` neighbours on each side;
// the highest curvatures are edges, the lowest planar points. Each of `sectors`
// azimuth sectors per ring gets at most its share; the whole sweep is capped by
// curvature as in the seed (LeGO-LOAM's cornerPointsSharp cut to 200 with
// nth_element on curvature).
#pragma once

#include <vector>

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d {

struct FeatureParams {
  int half_window = 5;
  int sectors = 6;
  int edges_per_sector = 2;
  int planar_per_sector = 4;
  double edge_threshold = 0.1;     ///< curvature above: edge candidate
  double planar_threshold = 0.1;   ///< curvature below: planar candidate
  int max_edges_per_sweep = 200;   ///< the seed's cap (highest curvature kept)
  int max_planar_per_sweep = 2000; ///< lowest curvature kept
};

struct Features {
  std::vector<int> edges;         ///< indices into the cloud, highest curvature first
  std::vector<int> planar;        ///< lowest curvature first
  std::vector<float> curvature;   ///< per point (NaN where undefined: ring ends, no ring)
};

/// Needs ring numbers and each ring's points in firing (azimuth) order;
/// throws std::invalid_argument when the cloud has no ring.
Features extractFeatures(const Cloud3& cloud, const FeatureParams& p);

/// Keep the `cap` indices with the largest (highest = true) or smallest
/// curvature, sorted that way (the seed's nth_element rule).
std::vector<int> capByCurvature(std::vector<int> indices, const std::vector<float>& curvature, std::size_t cap,
                                bool highest);

}  // namespace slamnav::odometry3d
