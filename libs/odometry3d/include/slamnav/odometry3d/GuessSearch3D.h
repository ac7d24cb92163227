// A wide-basin start for scan-to-map registration: a small correlative search
// over yaw and horizontal translation around the prediction, scored by how many
// above-ground points of the sweep have a map point within score_distance_m.
// Why: in a sparse scene the ground holds most pairs (z, roll, pitch only) and
// the few objects that fix x, y and yaw fall outside the pairing distance as
// soon as a fast turn makes the constant-velocity guess a few degrees wrong; ICP
// then stays at the guess and the motion model keeps it there (3d-aggressive:
// the estimate froze at zero motion, docs/benchmarks.md section odometry3d).
#pragma once

#include <Eigen/Geometry>

#include "slamnav/config/Field.h"
#include "slamnav/odometry3d/Cloud3.h"
#include "slamnav/odometry3d/Target3D.h"

namespace slamnav::odometry3d {

struct GuessSearch3DParams {
  double yaw_window_deg = 0;        ///< +- this around the guess (0 = no search)
  double yaw_step_deg = 1.5;
  double translation_window_m = 0;  ///< +- this along base x and y
  double translation_step_m = 0.25;
  double score_distance_m = 0.3;    ///< a point scores when a map point is this close
  double min_height_m = 0.5;        ///< points this far above the sweep's 5th-percentile height are used
  int max_points = 400;             ///< evenly subsampled above-ground points
  double min_gain = 1.15;           ///< the best hypothesis must score this many times the guess's

  template <class V>
  void visit(V& v) {
    v.field("yaw_window_deg", yaw_window_deg, "yaw search half-width around the guess (0 = off)",
            config::nonNegative());
    v.field("yaw_step_deg", yaw_step_deg, "yaw step", config::positive());
    v.field("translation_window_m", translation_window_m, "x / y search half-width", config::nonNegative());
    v.field("translation_step_m", translation_step_m, "x / y step", config::positive());
    v.field("score_distance_m", score_distance_m, "distance of a scoring point", config::positive());
    v.field("min_height_m", min_height_m, "height above the sweep's low points of a used point",
            config::nonNegative());
    v.field("max_points", max_points, "points scored per hypothesis", config::between(10, 100000));
    v.field("min_gain", min_gain, "score ratio over the guess to move it", config::atLeast(1.0));
  }
  void validate() const {}
};

struct GuessSearch3DResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  int score = 0;        ///< points within score_distance_m at the chosen pose
  int guess_score = 0;  ///< the same at the guess
  int hypotheses = 0;
  bool moved = false;   ///< the chosen pose is not the guess
};

/// cloud in the base frame; guess = T_target_base. Returns the guess when the search is off.
GuessSearch3DResult searchGuess3D(const Cloud3& cloud, const Target3D& target, const Eigen::Isometry3d& guess,
                                  const GuessSearch3DParams& p);

}  // namespace slamnav::odometry3d
