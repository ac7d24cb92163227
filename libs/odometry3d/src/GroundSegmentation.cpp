#include "slamnav/odometry3d/GroundSegmentation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace slamnav::odometry3d {

namespace {
/// Least-squares plane of the points `idx` (normal up); nullopt-like `ok` when too few.
bool fitPlane(const Cloud3& c, const std::vector<int>& idx, Eigen::Vector4d& plane) {
  if (idx.size() < 10) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : idx) mean += c.xyz.col(i).cast<double>();
  mean /= double(idx.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int i : idx) {
    const Eigen::Vector3d d = c.xyz.col(i).cast<double>() - mean;
    C += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.z() < 0) n = -n;
  plane << n, -n.dot(mean);
  return true;
}
}  // namespace

GroundSplit segmentGround(const Cloud3& c, const GroundParams& p) {
  GroundSplit out;
  std::vector<int> cand;
  const double z0 = -p.sensor_height_m;
  for (Eigen::Index i = 0; i < c.xyz.cols(); ++i)
    if (std::abs(c.xyz(2, i) - z0) < p.seed_band_m) cand.push_back(int(i));
  Eigen::Vector4d plane;
  for (int it = 0; it < p.iterations; ++it) {
    if (!fitPlane(c, cand, plane)) break;
    out.found = std::acos(std::min(1.0, plane.z())) <= p.max_slope_deg * M_PI / 180.0;
    if (!out.found) break;
    out.plane = plane;
    cand.clear();
    for (Eigen::Index i = 0; i < c.xyz.cols(); ++i)
      if (std::abs(plane.head<3>().dot(c.xyz.col(i).cast<double>()) + plane(3)) < p.distance_m) cand.push_back(int(i));
  }
  if (!out.found) {
    out.non_ground.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) out.non_ground[i] = int(i);
    return out;
  }
  for (Eigen::Index i = 0; i < c.xyz.cols(); ++i) {
    const double d = out.plane.head<3>().dot(c.xyz.col(i).cast<double>()) + out.plane(3);
    (std::abs(d) < p.distance_m ? out.ground : out.non_ground).push_back(int(i));
  }
  return out;
}

}  // namespace slamnav::odometry3d
