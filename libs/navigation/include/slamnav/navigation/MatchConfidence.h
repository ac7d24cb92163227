// How much a scan-to-map match can be trusted, in [0, 1]:
//   overlap                                  fraction of scan points within inlier_distance_m of the map
// * exp(-fitness^2 / (2 fitness_scale^2))     inlier RMS residual
// * exp(-sigma_xy^2 / (2 position_std_scale^2))  largest position std of the posterior: the
//                                            match information fused with the prior (the
//                                            odometry prediction's covariance when tracking)
// * degenerate_penalty ^ degenerate_dims     directions the scan does not constrain (corridors)
// A failed match has confidence 0. The first two factors alone are the fit
// quality: whether the scan agrees with the map at all (a poorly constrained
// but correct corridor match has a good fit and a lower confidence).
#pragma once

#include "slamnav/navigation/LocalizerParams.h"
#include "slamnav/odometry/MatchResult.h"

namespace slamnav::navigation {

double matchFitQuality(const odometry::MatchResult& match, const LocalizerParams& params);
/// The posterior covariance (prior^-1 + match information)^-1, prior invertible.
Eigen::Matrix3d posteriorCovariance(const odometry::MatchResult& match, const Eigen::Matrix3d& prior);
double matchConfidence(const odometry::MatchResult& match, const LocalizerParams& params,
                       const Eigen::Matrix3d& prior_covariance);

}  // namespace slamnav::navigation
