// Planar trajectory text: one pose per line, "stamp x y yaw" (yaw in radians),
// '#' comments — what many 2D SLAM tools print. Strict like the TUM reader.
#pragma once

#include <string>

#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

Trajectory readPlanarText(const std::string& path);
Trajectory parsePlanarText(const std::string& text, const std::string& name);

/// Read `path` as "tum" (stamp x y z qx qy qz qw) or "xyyaw" (stamp x y yaw).
Trajectory readTrajectory(const std::string& path, const std::string& format);

}  // namespace slamnav::eval
