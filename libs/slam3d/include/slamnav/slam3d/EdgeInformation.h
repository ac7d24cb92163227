// Information of a lidar edge (odometry or loop) in the keyframe graph from a
// registration's Hessian and a per-edge covariance floor:
//   information = ( (scale * H)^-1 + diag(sigma_t^2 I3, sigma_r^2 I3) )^-1
// tangent (translation, rotation). The registration Hessian sizes how well
// one scan is pinned to one target (thousands of correlated points: sigma of
// a millimetre or less); the drift between keyframes and a loop match's
// error are centimetres and milliradians (the simulator's ground truth:
// 5-17 mm and 0.15-1 mrad per keyframe). The floor keeps the graph from
// trusting the edge absolutely while H keeps its shape where it is weak: a
// degenerate direction (small eigenvalue, a corridor's axis) keeps its large
// variance. Eigenvalues of scale * H are floored at min_information.
#pragma once

#include <Eigen/Core>

namespace slamnav::slam3d {

Eigen::Matrix<double, 6, 6> edgeInformation(const Eigen::Matrix<double, 6, 6>& hessian, double scale,
                                            double sigma_translation_m, double sigma_rotation_rad,
                                            double min_information = 1.0);

}  // namespace slamnav::slam3d
