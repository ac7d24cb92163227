#include "slamnav/slam3d/GnssAlignment.h"

#include <cmath>

namespace slamnav::slam3d {

std::optional<Eigen::Isometry3d> fitYawTranslation(const std::vector<Eigen::Vector3d>& enu,
                                                   const std::vector<Eigen::Vector3d>& map) {
  if (enu.size() < 2 || enu.size() != map.size()) return std::nullopt;
  Eigen::Vector3d ce = Eigen::Vector3d::Zero(), cm = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < enu.size(); ++i) {
    ce += enu[i];
    cm += map[i];
  }
  ce /= double(enu.size());
  cm /= double(map.size());
  double sxx = 0, sxy = 0, spread = 0;  // 2D Procrustes: yaw = atan2(sum cross, sum dot)
  for (std::size_t i = 0; i < enu.size(); ++i) {
    const Eigen::Vector2d a = (enu[i] - ce).head<2>(), b = (map[i] - cm).head<2>();
    sxx += a.dot(b);
    sxy += a.x() * b.y() - a.y() * b.x();
    spread += a.squaredNorm();
  }
  if (spread < 1e-6) return std::nullopt;
  const double yaw = std::atan2(sxy, sxx);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = cm - T.linear() * ce;
  return T;
}

double mahalanobis2(const Eigen::Vector3d& r, const Eigen::Matrix3d& covariance) {
  return r.dot(covariance.ldlt().solve(r));
}

}  // namespace slamnav::slam3d
