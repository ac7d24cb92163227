// The relations metric of Kümmerle et al. 2009 ("On measuring the accuracy of
// SLAM algorithms", Auton. Robots 27(4)): compare the estimated relative pose
// of hand-verified scan pairs with the reference one. Reported as absolute
// translational / rotational error mean ± std (as in Hess et al. 2016).
#pragma once

#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/eval/ErrorStats.h"
#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

/// Reference relative pose T_1_2 of the scan stamped stamp2 in the frame of the
/// scan stamped stamp1.
struct Relation {
  double stamp1_s = 0, stamp2_s = 0;
  common::Pose2 T_1_2;
  std::size_t line = 0;  ///< where it came from (1-based), 0 if built in code
};

/// Lines "stamp1 stamp2 x y z roll pitch yaw"; z, roll and pitch must be 0
/// (planar benchmark). Errors name file and line.
std::vector<Relation> readRelations(const std::string& path);
std::vector<Relation> parseRelations(const std::string& text, const std::string& name);

struct RelationsResult {
  std::size_t relations = 0;  ///< in the file
  std::size_t used = 0;       ///< both stamps found in the estimate
  std::size_t missed = 0;     ///< a stamp outside the estimate or over a gap
  ErrorStats translation_m;   ///< |t(inv(ref) * est)|
  ErrorStats rotation_deg;    ///< |yaw(inv(ref) * est)|, wrapped to [0, 180]
  double translation_sq_mean_m2 = 0;  ///< Kümmerle's epsilon, translational part
  double rotation_sq_mean_deg2 = 0;   ///< and rotational part
  std::vector<std::size_t> used_relations;   ///< index into the relations, per error below
  std::vector<double> translation_errors_m;  ///< per used relation
  std::vector<double> rotation_errors_deg;
};

/// One line per used relation: stamps, translational and rotational error.
std::string formatRelationErrors(const RelationsResult& result, const std::vector<Relation>& relations);

/// Estimated relation = inv(T_world_1) * T_world_2 at the two stamps, looked up
/// (interpolated when not exact) with `tol`.
RelationsResult computeRelationsError(const Trajectory& est, const std::vector<Relation>& relations,
                                      const LookupTolerance& tol);

}  // namespace slamnav::eval
