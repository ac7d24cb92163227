#include "slamnav/slam/Slam2DConfig.h"

#include "slamnav/config/Loader.h"

namespace slamnav::slam {

Slam2DConfig loadSlam2DConfig(config::Loader& loader) {
  Slam2DConfig c;
  c.preprocess = loader.load<odometry::PreprocessParams>("preprocess");
  // Coarse-to-fine pairing in the odometry (FineStageMatcher.h), measured on the six
  // ground-truth logs (docs/benchmarks.md): CARMEN Seattle 0.119 -> 0.038 m ATE,
  // radish/aces 0.150 -> 0.127, four others better, freiburg-101 0.062 -> 0.068.
  odometry::MatcherParams matcher_defaults;
  matcher_defaults.fine_correspondence_m = 0.3;
  c.matcher = loader.load<odometry::MatcherParams>("matcher", matcher_defaults);
  // Local-map insertion every 0.6 m instead of 0.2: each insertion fixes the new
  // scan's along-track error into the map, and in ACES' featureless corridor
  // that error is biased short (northbound traversal, front end: 15.99 m at 0.2,
  // 16.46 at 0.6, ground truth 16.77). Measured on the six ground-truth logs
  // (docs/benchmarks.md): radish/aces 0.127 -> 0.105 m, none worse by > 0.001.
  odometry::OdometryParams odometry_defaults;
  odometry_defaults.map_update_distance_m = 0.6;
  // Standing scans are not matched (motion gating, LidarOdometry.h): 2419 of
  // ACES' 7374 scans, 656 of radish Intel's; ATE no worse on any log (radish/aces
  // 0.105 -> 0.103, 6 of 6 one-key perturbations better or equal), ~10 % less CPU.
  odometry_defaults.gate_distance_m = 0.02;
  odometry_defaults.gate_angle_deg = 1.0;
  c.odometry = loader.load<odometry::OdometryParams>("odometry", odometry_defaults);
  c.keyframes = loader.load<odometry::KeyframeParams>("keyframes");
  c.loop_candidates = loader.load<LoopCandidateParams>("loop_candidates");
  c.loop_closure = loader.load<LoopClosureParams>("loop_closure");
  odometry::MatcherParams loop_defaults;
  loop_defaults.max_iterations = 50;
  loop_defaults.max_correction_m = 3.0;
  c.loop_matcher = loader.load<odometry::MatcherParams>("loop_matcher", loop_defaults);
  // A 10 cm likelihood grid: the ICP refinement restores the precision, and a
  // 5 cm pyramid per cached submap cost ~10 MB each (peak RSS 955 MiB on ACES).
  odometry::WideSearchParams search_defaults;
  search_defaults.resolution_m = 0.1;
  c.loop_search = loader.load<odometry::WideSearchParams>("loop_search", search_defaults);
  c.graph = loader.load<GraphParams>("graph");
  c.optimizer = loader.load<backend::OptimizerParams>("optimizer");
  c.refinement = loader.load<RefinementParams>("refinement");
  return c;
}

}  // namespace slamnav::slam
