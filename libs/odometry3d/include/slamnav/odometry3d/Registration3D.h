// The 3D registration strategy: align a source cloud to a Target3D from an
// initial guess. One factory picks NDT, point-to-plane ICP or the hybrid
// (NDT coarse -> ICP fine) from [matcher3d] method.
//
// Tangent convention (information, degenerate directions, prior): a right
// perturbation in the source (base) frame, order (translation, rotation):
// T * (Exp(phi), rho), i.e. t' = t + R rho, R' = R Exp(phi).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "slamnav/odometry3d/Cloud3.h"
#include "slamnav/odometry3d/Matcher3DParams.h"
#include "slamnav/odometry3d/Target3D.h"

namespace slamnav::odometry3d {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Why a registration stopped. "converged" and "max_iterations" are usable poses.
namespace termination {
inline constexpr const char* kConverged = "converged";
inline constexpr const char* kMaxIterations = "max_iterations";
inline constexpr const char* kTooFewPoints = "too_few_points";
inline constexpr const char* kTooFewCorrespondences = "too_few_correspondences";
inline constexpr const char* kDiverged = "diverged";
inline constexpr const char* kLowOverlap = "low_overlap";
inline constexpr const char* kPoorFitness = "poor_fitness";
inline constexpr const char* kRotationWindowExceeded = "rotation_window_exceeded";
inline constexpr const char* kFirstFrame = "first_frame";  ///< LidarOdometry3D: map started, pose = prediction
}  // namespace termination

struct Registration3DResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  /// Point-to-plane Hessian at the optimum / residual variance, tangent (translation, rotation).
  Matrix6d information = Matrix6d::Zero();
  double fitness_m = 0;  ///< RMS residual of the inliers (point-to-plane where the target has a normal)
  double overlap = 0;    ///< fraction of source points with a target point within inlier_distance_m
  int iterations = 0;
  bool converged = false;   ///< the pose is usable (converged or max_iterations, every gate passed)
  bool degenerate = false;  ///< some direction was unconstrained and kept at the guess / prior
  int degenerate_dims = 0;
  /// Columns 0..dims-1: those directions, orthonormal in the scaled tangent (translation in metres,
  /// rotation times scale_radius_m), base (source) frame. With localizability (the default) each is
  /// a pure translation axis (rotation part 0) or a pure rotation axis (translation part 0).
  Matrix6d degenerate_basis = Matrix6d::Zero();
  double scale_radius_m = 1.0;  ///< RMS radius of the source: the scale of the rotation part above
  /// `information` with the degenerate directions projected out (zero information along them, the
  /// rest unchanged): what the scan measured. Same tangent as `information`.
  Matrix6d information_observable = Matrix6d::Zero();
  /// Localizability: pairs supporting each principal direction, translation axes (0..2) then rotation
  /// axes (3..5), the axes in localizability_axes (unit, base frame; columns 0..2 translation, 3..5 rotation).
  Vector6d localizability = Vector6d::Zero();
  Eigen::Matrix<double, 3, 6> localizability_axes = Eigen::Matrix<double, 3, 6>::Zero();
  std::string termination;  ///< one of termination::k*
};

/// Optional inputs of one alignment.
struct AlignOptions {
  /// Information of the guess (e.g. the IMU prediction), same tangent; zero = no prior.
  Matrix6d prior_information = Matrix6d::Zero();
  /// > 0 overrides [matcher3d] max_correspondence_m (the odometry's adaptive threshold).
  double max_correspondence_m = 0;
};

class Registration3D {
 public:
  virtual ~Registration3D() = default;
  /// `source` in its own frame; `guess_T_target_source` is where to start.
  virtual Registration3DResult align(const Cloud3& source, const Target3D& target,
                                     const Eigen::Isometry3d& guess_T_target_source,
                                     const AlignOptions& options = {}) const = 0;
  virtual std::string name() const = 0;
};

/// Throws std::invalid_argument for an unknown method (the config layer already restricts it).
std::unique_ptr<Registration3D> makeRegistration3D(const Matcher3DParams& p);

/// Quality of an alignment measured the same way for every matcher:
/// fitness, overlap, point-to-plane information and degenerate directions.
Registration3DResult evaluateAlignment3D(const Cloud3& source, const Target3D& target,
                                         const Eigen::Isometry3d& T_target_source, const Matcher3DParams& p);

}  // namespace slamnav::odometry3d
