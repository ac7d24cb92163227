// Every parameter of the 2D SLAM pipeline, one struct per component, each read
// strictly from its own INI section (ini/slam-2d.ini ships them all).
#pragma once

#include "slamnav/backend/OptimizerParams.h"
#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/odometry/KeyframeSelector.h"
#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/odometry/MatcherParams.h"
#include "slamnav/odometry/ScanPreprocessor.h"
#include "slamnav/slam/KeyframeGraph2D.h"
#include "slamnav/slam/LoopCandidates.h"
#include "slamnav/slam/LoopClosure.h"
#include "slamnav/slam/ScanRefinement.h"

namespace slamnav::config {
class Loader;
}

namespace slamnav::slam {

struct Slam2DConfig {
  odometry::PreprocessParams preprocess;  ///< [preprocess]
  odometry::MatcherParams matcher;        ///< [matcher] scan-to-local-map
  odometry::OdometryParams odometry;      ///< [odometry]
  odometry::KeyframeParams keyframes;     ///< [keyframes]
  LoopCandidateParams loop_candidates;    ///< [loop_candidates]
  LoopClosureParams loop_closure;         ///< [loop_closure]
  odometry::MatcherParams loop_matcher;   ///< [loop_matcher] verification against submaps
  odometry::WideSearchParams loop_search; ///< [loop_search] branch-and-bound window
  GraphParams graph;                      ///< [graph]
  backend::OptimizerParams optimizer;     ///< [optimizer]
  RefinementParams refinement;            ///< [refinement]
};

/// Read every section of the pipeline (defaults for absent ones).
Slam2DConfig loadSlam2DConfig(config::Loader& loader);

}  // namespace slamnav::slam
