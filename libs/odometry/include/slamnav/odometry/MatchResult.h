// What every scan matcher returns: the pose, how good it is, and why it stopped.
#pragma once

#include <Eigen/Core>
#include <string>

#include "slamnav/common/Pose2.h"

namespace slamnav::odometry {

enum class MatchStatus {
  Converged,               ///< update below the convergence thresholds, every gate passed
  MaxIterations,           ///< iteration budget spent; gates passed, pose usable
  TooFewPoints,            ///< source or target (nearly) empty
  TooFewCorrespondences,   ///< fewer pairs than min_correspondences within the distance
  Diverged,                ///< correction from the guess beyond max_correction_*
  LowOverlap,              ///< inlier fraction below min_overlap
  PoorFitness,             ///< inlier RMS residual above max_fitness_m
  RotationWindowExceeded,  ///< hybrid: fine stage left the coarse stage's rotation window
  NoCandidate,             ///< wide search: no pose scored above its minimum
};

std::string toString(MatchStatus s);

struct MatchResult {
  common::Pose2 T_target_source;  ///< pose of the source frame in the target frame
  /// Information of (x, y, yaw) for a right perturbation T * exp(d), i.e. in the
  /// source frame: the point-to-line Gauss-Newton Hessian at the optimum divided
  /// by the residual variance. Covariance is its inverse (pseudo-inverse if degenerate).
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double fitness_m = 0.0;   ///< RMS residual of the inliers
  double overlap = 0.0;     ///< fraction of source points with a target point within the inlier distance
  std::size_t inliers = 0;
  int iterations = 0;
  int degenerate_dims = 0;  ///< directions the scan could not constrain (kept at the guess)
  Eigen::Matrix3d degenerate_basis = Eigen::Matrix3d::Zero();  ///< columns: those directions (scaled)
  /// Localizability (when degeneracy_min_support > 0): pairs supporting the weakest
  /// translation axis, the strongest one and the rotation; the weakest axis (source frame).
  Eigen::Vector3d localizability = Eigen::Vector3d::Zero();
  Eigen::Vector2d weak_axis = Eigen::Vector2d::Zero();
  MatchStatus status = MatchStatus::TooFewPoints;

  /// True when the pose is usable (Converged or MaxIterations).
  bool success() const { return status == MatchStatus::Converged || status == MatchStatus::MaxIterations; }
};

}  // namespace slamnav::odometry
