#include "slamnav/eval/PlanarTextFile.h"

#include "NumericLines.h"
#include "slamnav/common/Error.h"
#include "slamnav/eval/TumFile.h"

namespace slamnav::eval {

using common::InputError;

Trajectory parsePlanarText(const std::string& text, const std::string& name) {
  Trajectory t;
  for (const auto& l : detail::numericLines(text, name)) {
    detail::expectCount(l, 4, name, "stamp x y yaw");
    if (!t.empty() && l.values[0] <= t.poses().back().stamp_s)
      throw InputError(name, InputError::kNoRecord,
                       "line " + std::to_string(l.line) + ": stamp " + std::to_string(l.values[0]) + " does not increase");
    t.appendPlanar(l.values[0], common::Pose2(l.values[1], l.values[2], l.values[3]));
  }
  return t;
}

Trajectory readPlanarText(const std::string& path) { return parsePlanarText(detail::readWholeFile(path), path); }

Trajectory readTrajectory(const std::string& path, const std::string& format) {
  if (format == "tum") return readTum(path);
  if (format == "xyyaw") return readPlanarText(path);
  throw common::UsageError("unknown trajectory format '" + format + "' (tum or xyyaw)");
}

}  // namespace slamnav::eval
