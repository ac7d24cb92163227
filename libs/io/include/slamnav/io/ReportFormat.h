// A StreamReport as a human-readable summary (slamnav info) or as JSON (info.json).
#pragma once

#include <string>

#include "slamnav/io/StreamReport.h"

namespace slamnav::io {

/// Sensor pose as x y z (m) and yaw pitch roll (deg, ZYX).
struct PoseXyzYpr {
  double x_m, y_m, z_m, yaw_deg, pitch_deg, roll_deg;
};
PoseXyzYpr toXyzYpr(const Eigen::Isometry3d& T);

std::string reportToText(const StreamReport& report);
std::string reportToJson(const StreamReport& report);

}  // namespace slamnav::io
