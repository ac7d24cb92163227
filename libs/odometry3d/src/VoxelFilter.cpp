#include "slamnav/odometry3d/VoxelFilter.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "slamnav/odometry3d/Target3D.h"

namespace slamnav::odometry3d {

Cloud3 rangeFilter(const Cloud3& c, double min_range_m, double max_range_m) {
  std::vector<int> keep;
  keep.reserve(c.size());
  const float lo2 = float(min_range_m * min_range_m), hi2 = float(max_range_m * max_range_m);
  for (Eigen::Index i = 0; i < c.xyz.cols(); ++i) {
    const auto p = c.xyz.col(i);
    if (!p.allFinite()) continue;
    const float r2 = p.squaredNorm();
    if (r2 >= lo2 && r2 < hi2) keep.push_back(int(i));
  }
  return selectPoints(c, keep);
}

Cloud3 voxelDownsample(const Cloud3& c, double voxel_m) {
  std::unordered_set<VoxelKey, VoxelKeyHash> seen;
  seen.reserve(c.size());
  std::vector<int> keep;
  keep.reserve(c.size() / 4);
  const double inv = 1.0 / voxel_m;
  for (Eigen::Index i = 0; i < c.xyz.cols(); ++i) {
    const VoxelKey k{int(std::floor(c.xyz(0, i) * inv)), int(std::floor(c.xyz(1, i) * inv)),
                     int(std::floor(c.xyz(2, i) * inv))};
    if (seen.insert(k).second) keep.push_back(int(i));
  }
  return selectPoints(c, keep);
}

double adaptiveVoxelSize(std::size_t n, double ref_voxel_m, double ref_points, double exponent, double min_voxel_m,
                         double max_voxel_m) {
  if (n == 0) return max_voxel_m;
  const double s = ref_voxel_m * std::pow(double(n) / ref_points, -exponent);
  return std::clamp(s, min_voxel_m, max_voxel_m);
}

}  // namespace slamnav::odometry3d
