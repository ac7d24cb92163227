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
#include <Eigen/Geometry>

namespace slamnav::slam3d {

Eigen::Matrix<double, 6, 6> edgeInformation(const Eigen::Matrix<double, 6, 6>& hessian, double scale,
                                            double sigma_translation_m, double sigma_rotation_rad,
                                            double min_information = 1.0);

/// The information with its degenerate directions replaced: along each of the first `dims`
/// columns of `basis` (orthonormal, in the registration's scaled tangent: translation in metres,
/// rotation times `rms_radius_m`, Registration3DResult::degenerate_basis) the result has the
/// information 1 / sigma_m^2 and no coupling to the other directions; across them it is the
/// input's (projected). A front end that kept its prediction along a direction measured
/// nothing there: the sigma floor's confidence would pin the graph to the prediction.
Eigen::Matrix<double, 6, 6> replaceDegenerateDirections(const Eigen::Matrix<double, 6, 6>& information,
                                                        const Eigen::Matrix<double, 6, 6>& basis, int dims,
                                                        double rms_radius_m, double sigma_m);

/// Information of a right perturbation of pose b (base frame at b, (translation, rotation))
/// expressed in the residual of a relative-pose edge a -> b (translation in frame a, rotation
/// in b): the translation block is rotated by R_a_b.
Eigen::Matrix<double, 6, 6> informationInEdgeFrame(const Eigen::Matrix<double, 6, 6>& information_b,
                                                   const Eigen::Matrix3d& R_a_b);

}  // namespace slamnav::slam3d
