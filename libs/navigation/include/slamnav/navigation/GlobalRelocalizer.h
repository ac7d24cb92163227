// Global relocalization on a prior map when the pose is unknown (start-up) or
// lost (kidnapping): the map's free space is cut into tiles; in each tile a
// branch-and-bound correlative search over every heading (odometry's
// CorrelativeMatcher on the map's likelihood pyramid) gives its best pose;
// the best tiles' poses off free space are dropped, the others are refined by
// point-to-line ICP against the map and ranked by their fit quality (overlap
// and fitness at the inlier distance: sharper than the search score). The
// winner's fit must reach reloc_min_confidence and lead every distant rival
// by reloc_min_margin, otherwise the outcome says why it failed.
#pragma once

#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/navigation/LocalizationMap.h"
#include "slamnav/odometry/Scan.h"

namespace slamnav::navigation {

enum class RelocalizationStatus {
  Success,
  TooFewPoints,        ///< the scan has almost no returns
  NoCandidate,         ///< no tile scored reloc_min_score on free space
  VerificationFailed,  ///< ICP could not confirm any candidate to reloc_min_confidence
  Ambiguous,           ///< a distant rival is (almost) as good: symmetric places
};
std::string toString(RelocalizationStatus s);

struct RelocalizationHypothesis {
  common::Pose2 T_map_base;
  double search_score = 0;  ///< mean likelihood of the scan at the grid pose
  double fit_quality = 0;   ///< after ICP refinement: overlap and fitness (ranks the hypotheses)
  double confidence = 0;    ///< after ICP refinement, with a weak prior (see MatchConfidence.h)
};

struct RelocalizationResult {
  RelocalizationStatus status = RelocalizationStatus::NoCandidate;
  common::Pose2 T_map_base;  ///< the winner (meaningful on Success)
  double confidence = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  std::vector<RelocalizationHypothesis> hypotheses;  ///< verified, best first
  std::size_t tiles = 0, nodes = 0;                  ///< search effort
  bool ok() const { return status == RelocalizationStatus::Success; }
};

/// `scan_base`: decimated scan points in the base frame.
RelocalizationResult relocalize(const odometry::Points2& scan_base, const LocalizationMap& map,
                                const LocalizerParams& params);

}  // namespace slamnav::navigation
