// Range and voxel filters for 3D clouds, and the density-adaptive voxel rule
// of seed 001 §3.1: voxel = 0.5 m * (N / 10000)^-0.33 ("the sparser, the larger").
#pragma once

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d {

/// Points whose range (distance from the frame origin) is in [min_range_m, max_range_m)
/// and finite; attributes kept.
Cloud3 rangeFilter(const Cloud3& cloud, double min_range_m, double max_range_m);

/// One point per occupied voxel of edge `voxel_m`: the first one seen (a real
/// measurement with its time and ring, not an average); first-seen order kept.
Cloud3 voxelDownsample(const Cloud3& cloud, double voxel_m);

/// The seed's rule s = ref_voxel_m * (n_points / ref_points)^(-exponent), clamped
/// to [min_voxel_m, max_voxel_m]. With the seed's constants (0.5 m, 1e4, 0.33) a
/// 28k-point VLP-16 sweep gets 0.36 m and a 3k-point one 0.74 m. The exponent 1/3
/// is the 3D one (density per volume); 2D scans need 1/2 (libs/odometry).
double adaptiveVoxelSize(std::size_t n_points, double ref_voxel_m, double ref_points, double exponent,
                         double min_voxel_m, double max_voxel_m);

}  // namespace slamnav::odometry3d
