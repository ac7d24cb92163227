// TUM RGB-D trajectory files: one pose per line, "stamp x y z qx qy qz qw",
// '#' comments. The reader is strict (errors name file and line); the writer
// is atomic and keeps microsecond stamps.
#pragma once

#include <string>

#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

/// Plain or gzipped. Throws common::InputError naming the file and line for a
/// malformed line, a non-unit quaternion or a stamp that does not increase.
Trajectory readTum(const std::string& path);

/// Parse TUM text; `name` is used in error messages.
Trajectory parseTum(const std::string& text, const std::string& name);

/// "%.6f" stamps, metres to 1e-6, quaternions to 1e-9; written atomically.
void writeTum(const std::string& path, const Trajectory& trajectory);

/// The TUM text of `trajectory` (what writeTum writes).
std::string formatTum(const Trajectory& trajectory);

}  // namespace slamnav::eval
