#include "slamnav/eval/Trajectory.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace slamnav::eval {

common::Pose2 StampedPose::planar() const {
  const Eigen::Vector3d x_axis = q_world_body * Eigen::Vector3d::UnitX();
  return common::Pose2(t_world_body.x(), t_world_body.y(), std::atan2(x_axis.y(), x_axis.x()));
}

StampedPose StampedPose::fromPlanar(double stamp_s, const common::Pose2& T_world_body) {
  StampedPose p;
  p.stamp_s = stamp_s;
  p.t_world_body = {T_world_body.x, T_world_body.y, 0.0};
  p.q_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(T_world_body.yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

Trajectory::Trajectory(std::vector<StampedPose> poses) : poses_(std::move(poses)) {
  for (std::size_t i = 1; i < poses_.size(); ++i) assert(poses_[i].stamp_s > poses_[i - 1].stamp_s);
}

void Trajectory::append(const StampedPose& p) {
  assert(poses_.empty() || p.stamp_s > poses_.back().stamp_s);
  poses_.push_back(p);
}

void Trajectory::appendPlanar(double stamp_s, const common::Pose2& T_world_body) {
  append(StampedPose::fromPlanar(stamp_s, T_world_body));
}

namespace {
// First index whose stamp is >= t.
std::size_t lowerIndex(const std::vector<StampedPose>& v, double t) {
  return std::lower_bound(v.begin(), v.end(), t,
                          [](const StampedPose& p, double s) { return p.stamp_s < s; }) -
         v.begin();
}
}  // namespace

std::optional<std::size_t> Trajectory::nearest(double stamp_s, double max_dt_s) const {
  if (poses_.empty()) return std::nullopt;
  const std::size_t hi = lowerIndex(poses_, stamp_s);
  std::size_t best = hi < poses_.size() ? hi : poses_.size() - 1;
  if (hi > 0 && std::abs(poses_[hi - 1].stamp_s - stamp_s) < std::abs(poses_[best].stamp_s - stamp_s))
    best = hi - 1;
  if (std::abs(poses_[best].stamp_s - stamp_s) > max_dt_s) return std::nullopt;
  return best;
}

std::optional<common::Pose2> Trajectory::planarAt(double stamp_s, const LookupTolerance& tol) const {
  if (const auto i = nearest(stamp_s, tol.exact_s)) return poses_[*i].planar();
  const std::size_t hi = lowerIndex(poses_, stamp_s);
  if (hi == 0 || hi >= poses_.size()) return std::nullopt;
  const StampedPose& a = poses_[hi - 1];
  const StampedPose& b = poses_[hi];
  if (b.stamp_s - a.stamp_s > tol.max_interpolation_gap_s) return std::nullopt;
  const double s = (stamp_s - a.stamp_s) / (b.stamp_s - a.stamp_s);
  return common::interpolate(a.planar(), b.planar(), s);
}

double Trajectory::planarLength() const {
  double len = 0;
  for (std::size_t i = 1; i < poses_.size(); ++i)
    len += (poses_[i].t_world_body - poses_[i - 1].t_world_body).head<2>().norm();
  return len;
}

}  // namespace slamnav::eval
