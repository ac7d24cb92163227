// PNG plot of an evaluation: ground truth in grey, the aligned estimate as a
// line coloured by its position error (blue = 0, red = the largest error).
#pragma once

#include <string>

#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

struct PlotOptions {
  int size_px = 1000;  ///< the longer side of the drawing area
  int margin_px = 40;
};

/// Needs a successful `ate`; written atomically. Throws common::Error when the
/// image cannot be encoded or written.
void writeTrajectoryPlot(const std::string& png_path, const Trajectory& est, const Trajectory& gt,
                         const AteResult& ate, const PlotOptions& options = {});

}  // namespace slamnav::eval
