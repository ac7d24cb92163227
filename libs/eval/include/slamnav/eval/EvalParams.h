// Parameters of trajectory evaluation, INI section [eval].
#pragma once

#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/RelativePoseError.h"
#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

struct EvalParams {
  double max_stamp_diff_s = 0.02;
  int min_associations = 3;
  std::string alignment = "planar";
  std::vector<double> rpe_steps = {1, 10};
  std::vector<double> rpe_distances_m = {1, 5, 10};
  double relation_exact_stamp_s = 1e-4;
  double relation_max_interpolation_gap_s = 1.0;

  template <class V>
  void visit(V& v) {
    v.field("max_stamp_diff_s", max_stamp_diff_s, "ATE/RPE association: largest |stamp difference|",
            config::positive());
    v.field("min_associations", min_associations, "fewer associated poses fails the ATE", config::atLeast(3));
    v.field("alignment", alignment, "ATE alignment: planar (SE2), se3, sim3 (with scale) or none",
            config::Choices{{"planar", "se3", "sim3", "none"}});
    v.field("rpe_steps", rpe_steps, "RPE over these numbers of associated poses", config::atLeast(1));
    v.field("rpe_distances_m", rpe_distances_m, "RPE over these ground-truth path lengths",
            config::positive());
    v.field("relation_exact_stamp_s", relation_exact_stamp_s,
            "relations: a pose this close in time is used without interpolation", config::positive());
    v.field("relation_max_interpolation_gap_s", relation_max_interpolation_gap_s,
            "relations: interpolate only between poses at most this far apart, else the relation is missed",
            config::positive());
  }
  void validate() const;

  AteParams ate() const;
  RpeParams rpe() const;
  LookupTolerance relationLookup() const;
};

}  // namespace slamnav::eval
