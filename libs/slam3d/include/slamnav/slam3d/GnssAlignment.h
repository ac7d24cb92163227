// GNSS in the map frame: the local ENU frame and the map frame share "up"
// (the map is gravity-aligned) but not yaw or origin, so the map <- ENU
// transform is a yaw + translation fitted (least squares) to pairs of map
// antenna positions and ENU fixes once the path is long enough to fix the yaw.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace slamnav::slam3d {

/// Yaw about z + translation minimising sum |map_i - T * enu_i|^2 (z offsets
/// are averaged); nullopt for fewer than 2 pairs or coincident ENU points.
std::optional<Eigen::Isometry3d> fitYawTranslation(const std::vector<Eigen::Vector3d>& enu,
                                                   const std::vector<Eigen::Vector3d>& map);

/// Squared Mahalanobis distance of a residual under a covariance.
double mahalanobis2(const Eigen::Vector3d& r, const Eigen::Matrix3d& covariance);

}  // namespace slamnav::slam3d
