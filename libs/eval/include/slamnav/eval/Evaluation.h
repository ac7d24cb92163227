// One evaluation run: ATE and RPE against a ground-truth trajectory and/or the
// relations metric, and its text / JSON reports.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/EvalParams.h"
#include "slamnav/eval/Relations.h"
#include "slamnav/eval/RelativePoseError.h"

namespace slamnav::eval {

struct EvalReport {
  std::optional<AteResult> ate;       ///< when a ground truth was given
  std::vector<RpeResult> rpe;         ///< when the ATE succeeded
  std::optional<RelationsResult> relations;
};

EvalReport evaluate(const Trajectory& est, const std::optional<Trajectory>& gt,
                    const std::optional<std::vector<Relation>>& relations, const EvalParams& params);

/// Human-readable summary, one metric per line.
std::string formatText(const EvalReport& report);
/// The same as one JSON object.
std::string formatJson(const EvalReport& report);
/// One line per associated pose: ground-truth stamp and its errors.
std::string formatAteErrors(const AteResult& ate, const Trajectory& gt);

}  // namespace slamnav::eval
