#include "slamnav/odometry/ScanPreprocessor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_set>

namespace slamnav::odometry {

std::vector<double> evenBearings(std::size_t n, double fov_rad) {
  std::vector<double> a(n);
  if (n == 1) return {0.0};
  for (std::size_t i = 0; i < n; ++i) a[i] = -0.5 * fov_rad + fov_rad * double(i) / double(n - 1);
  return a;
}

void PreprocessParams::validate() const {
  if (max_range_m <= min_range_m) throw config::InvalidParam("max_range_m", "must exceed min_range_m");
  if (adaptive_max_voxel_m < adaptive_min_voxel_m)
    throw config::InvalidParam("adaptive_max_voxel_m", "must be >= adaptive_min_voxel_m");
}

Points2 scanToPoints(const PolarScan& scan, double min_range_m, double max_range_m) {
  assert(scan.angles_rad.size() == scan.ranges_m.size());
  assert(scan.valid.empty() || scan.valid.size() == scan.ranges_m.size());
  Points2 out;
  out.reserve(scan.ranges_m.size());
  const Eigen::Matrix2d R = scan.T_base_laser.rotation();
  const Eigen::Vector2d t = scan.T_base_laser.translation();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!scan.valid.empty() && !scan.valid[i]) continue;
    if (!std::isfinite(r) || r < min_range_m || r >= max_range_m) continue;
    const double a = scan.angles_rad[i];
    if (!std::isfinite(a)) continue;
    out.push_back(R * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)) + t);
  }
  return out;
}

Points2 voxelDownsample(const Points2& points, double voxel_m) {
  assert(voxel_m > 0);
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(points.size() * 2);
  Points2 out;
  out.reserve(points.size());
  const double inv = 1.0 / voxel_m;
  for (const auto& p : points) {
    const auto ix = static_cast<std::int32_t>(std::floor(p.x() * inv));
    const auto iy = static_cast<std::int32_t>(std::floor(p.y() * inv));
    const std::uint64_t key = (std::uint64_t(std::uint32_t(ix)) << 32) | std::uint32_t(iy);
    if (seen.insert(key).second) out.push_back(p);
  }
  return out;
}

double adaptiveVoxelSize(std::size_t n_points, const PreprocessParams& p) {
  if (n_points == 0) return p.adaptive_max_voxel_m;
  const double s = p.adaptive_ref_voxel_m * std::pow(double(n_points) / p.adaptive_ref_points, -0.5);
  return std::clamp(s, p.adaptive_min_voxel_m, p.adaptive_max_voxel_m);
}

Points2 preprocessScan(const PolarScan& scan, const PreprocessParams& p) {
  Points2 pts = scanToPoints(scan, p.min_range_m, p.max_range_m);
  if (p.decimation == "voxel") return voxelDownsample(pts, p.voxel_size_m);
  if (p.decimation == "adaptive") return voxelDownsample(pts, adaptiveVoxelSize(pts.size(), p));
  return pts;
}

}  // namespace slamnav::odometry
