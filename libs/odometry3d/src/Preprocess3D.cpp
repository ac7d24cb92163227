#include "slamnav/odometry3d/Preprocess3D.h"

#include <algorithm>

#include "slamnav/odometry3d/VoxelFilter.h"

namespace slamnav::odometry3d {

namespace {
double voxelFor(std::size_t n, const Preprocess3DParams& p) {
  if (p.voxel == "fixed") return p.voxel_m;
  if (p.voxel == "adaptive")
    return adaptiveVoxelSize(n, p.adaptive_ref_voxel_m, p.adaptive_ref_points, p.adaptive_exponent,
                             p.adaptive_min_voxel_m, p.adaptive_max_voxel_m);
  return 0.0;
}
Cloud3 voxelised(const Cloud3& c, double voxel_m) { return voxel_m > 0 ? voxelDownsample(c, voxel_m) : c; }
}  // namespace

Cloud3 preprocess(const Cloud3& cloud, const Preprocess3DParams& p) {
  PreprocessStats s;
  return preprocess(cloud, p, s);
}

Cloud3 preprocess(const Cloud3& cloud, const Preprocess3DParams& p, PreprocessStats& stats) {
  stats = {};
  stats.input = cloud.size();
  // 1. Range limits (and non-finite points).
  Cloud3 c = rangeFilter(cloud, p.min_range_m, p.max_range_m);
  stats.in_range = c.size();
  // 2. LOAM features on the full-rate rings: only edges and planar points stay.
  if (p.features == "loam") {
    const Features f = extractFeatures(c, p.feature_params);
    std::vector<int> keep = f.edges;
    keep.insert(keep.end(), f.planar.begin(), f.planar.end());
    std::sort(keep.begin(), keep.end());
    c = selectPoints(c, keep);
    stats.features = c.size();
  }
  // 3. The voxel: fixed, or from the density of what is left (seed 001 §3.1).
  stats.voxel_m = voxelFor(c.size(), p);
  // 4. Ground: dropped, or thinned with its own (coarser) voxel.
  if (p.ground != "none") {
    const GroundSplit g = segmentGround(c, p.ground_params);
    stats.ground = g.ground.size();
    Cloud3 rest = voxelised(selectPoints(c, g.non_ground), stats.voxel_m);
    if (p.ground == "thin") rest = concatenate(rest, voxelDownsample(selectPoints(c, g.ground), p.ground_voxel_m));
    stats.output = rest.size();
    return rest;
  }
  c = voxelised(c, stats.voxel_m);
  stats.output = c.size();
  return c;
}

}  // namespace slamnav::odometry3d
