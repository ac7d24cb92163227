// Best rigid (or similarity) alignment of 3D point sets: Umeyama (1991),
// "Least-squares estimation of transformation parameters between two point
// patterns", for SE(3) trajectories and scale-ambiguous (monocular) ones.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace slamnav::eval {

/// Homogeneous S_dst_src (rotation, translation and, with `with_scale`, a
/// uniform scale) minimising sum |dst_i - S * src_i|^2; nullopt for fewer than
/// 3 pairs or coincident source points.
std::optional<Eigen::Matrix4d> alignSpatial(const std::vector<Eigen::Vector3d>& src,
                                            const std::vector<Eigen::Vector3d>& dst, bool with_scale);

}  // namespace slamnav::eval
