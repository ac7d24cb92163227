#include "slamnav/eval/TumFile.h"

#include <cmath>
#include <cstdio>

#include "NumericLines.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::eval {

using common::InputError;

Trajectory parseTum(const std::string& text, const std::string& name) {
  std::vector<StampedPose> poses;
  for (const auto& l : detail::numericLines(text, name)) {
    detail::expectCount(l, 8, name, "stamp x y z qx qy qz qw");
    const auto& v = l.values;
    const std::string where = "line " + std::to_string(l.line) + ": ";
    StampedPose p;
    p.stamp_s = v[0];
    p.t_world_body = {v[1], v[2], v[3]};
    p.q_world_body = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);  // w, x, y, z
    const double n = p.q_world_body.norm();
    if (std::abs(n - 1.0) > 1e-3)
      throw InputError(name, InputError::kNoRecord, where + "quaternion norm is " + std::to_string(n) + ", not 1");
    p.q_world_body.normalize();
    if (!poses.empty() && p.stamp_s <= poses.back().stamp_s)
      throw InputError(name, InputError::kNoRecord,
                       where + "stamp " + std::to_string(p.stamp_s) + " does not increase (previous " +
                           std::to_string(poses.back().stamp_s) + ")");
    poses.push_back(p);
  }
  return Trajectory(std::move(poses));
}

Trajectory readTum(const std::string& path) { return parseTum(detail::readWholeFile(path), path); }

std::string formatTum(const Trajectory& trajectory) {
  std::string out = "# stamp x y z qx qy qz qw\n";
  char buf[256];
  for (const auto& p : trajectory.poses()) {
    const auto& t = p.t_world_body;
    const auto& q = p.q_world_body;
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.stamp_s, t.x(), t.y(), t.z(),
                  q.x(), q.y(), q.z(), q.w());
    out += buf;
  }
  return out;
}

void writeTum(const std::string& path, const Trajectory& trajectory) {
  common::writeFileAtomically(path, formatTum(trajectory));
}

}  // namespace slamnav::eval
