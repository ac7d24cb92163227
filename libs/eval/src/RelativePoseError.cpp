#include "slamnav/eval/RelativePoseError.h"

#include <cmath>
#include <cstdio>

namespace slamnav::eval {

std::string RpeResult::label() const {
  char buf[64];
  if (unit == Unit::Steps)
    std::snprintf(buf, sizeof buf, "%g step%s", delta, delta == 1 ? "" : "s");
  else
    std::snprintf(buf, sizeof buf, "%g m", delta);
  return buf;
}

namespace {
struct PoseSequences {
  std::vector<common::Pose2> est, gt;
  std::vector<double> gt_distance_m;  ///< cumulative path length along gt
};

PoseSequences sequences(const Trajectory& est, const Trajectory& gt, const std::vector<AssociatedPair>& pairs) {
  PoseSequences s;
  for (const auto& p : pairs) {
    s.est.push_back(est[p.est].planar());
    s.gt.push_back(gt[p.gt].planar());
    const double d = s.gt.size() < 2 ? 0.0 : (s.gt.back().translation() - s.gt[s.gt.size() - 2].translation()).norm();
    s.gt_distance_m.push_back(s.gt_distance_m.empty() ? 0.0 : s.gt_distance_m.back() + d);
  }
  return s;
}

// Accumulates the error of the motion i -> j into t and r.
void addPair(const PoseSequences& s, std::size_t i, std::size_t j, std::vector<double>& t, std::vector<double>& r) {
  const common::Pose2 E = common::between(s.gt[i], s.gt[j]).inverse() * common::between(s.est[i], s.est[j]);
  t.push_back(E.translation().norm());
  r.push_back(std::abs(E.yaw) * 180.0 / M_PI);
}

RpeResult finish(RpeResult::Unit unit, double delta, std::vector<double> t, std::vector<double> r) {
  RpeResult res;
  res.unit = unit;
  res.delta = delta;
  res.translation_m = errorStats(std::move(t));
  res.rotation_deg = errorStats(std::move(r));
  return res;
}
}  // namespace

std::vector<RpeResult> computeRpe(const Trajectory& est, const Trajectory& gt,
                                  const std::vector<AssociatedPair>& pairs, const RpeParams& params) {
  const PoseSequences s = sequences(est, gt, pairs);
  const std::size_t n = s.gt.size();
  std::vector<RpeResult> out;
  for (int k : params.steps) {
    std::vector<double> t, r;
    for (std::size_t i = 0; i + std::size_t(k) < n; ++i) addPair(s, i, i + std::size_t(k), t, r);
    out.push_back(finish(RpeResult::Unit::Steps, k, std::move(t), std::move(r)));
  }
  for (double d : params.distances_m) {
    std::vector<double> t, r;
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (j < i) j = i;
      while (j < n && s.gt_distance_m[j] - s.gt_distance_m[i] < d) ++j;
      if (j >= n) break;
      addPair(s, i, j, t, r);
    }
    out.push_back(finish(RpeResult::Unit::Metres, d, std::move(t), std::move(r)));
  }
  return out;
}

}  // namespace slamnav::eval
