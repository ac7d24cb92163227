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
  std::vector<Eigen::Isometry3d> est, gt;
  std::vector<double> gt_distance_m;  ///< cumulative path length along gt
};

Eigen::Isometry3d isometry(const StampedPose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = p.q_world_body.toRotationMatrix();
  T.translation() = p.t_world_body;
  return T;
}

PoseSequences sequences(const Trajectory& est, const Trajectory& gt, const std::vector<AssociatedPair>& pairs) {
  PoseSequences s;
  for (const auto& p : pairs) {
    s.est.push_back(isometry(est[p.est]));
    s.gt.push_back(isometry(gt[p.gt]));
    const std::size_t n = s.gt.size();
    const double d = n < 2 ? 0.0 : (s.gt[n - 1].translation() - s.gt[n - 2].translation()).norm();
    s.gt_distance_m.push_back(n < 2 ? 0.0 : s.gt_distance_m.back() + d);
  }
  return s;
}

// Accumulates the error of the motion i -> j, inv(gt_i^-1 gt_j) * est_i^-1 est_j, into t and r.
void addPair(const PoseSequences& s, std::size_t i, std::size_t j, std::vector<double>& t, std::vector<double>& r) {
  const Eigen::Isometry3d E = (s.gt[i].inverse() * s.gt[j]).inverse() * (s.est[i].inverse() * s.est[j]);
  t.push_back(E.translation().norm());
  r.push_back(Eigen::AngleAxisd(E.linear()).angle() * 180.0 / M_PI);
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
    std::vector<double> t, r, pct;
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (j < i) j = i;
      while (j < n && s.gt_distance_m[j] - s.gt_distance_m[i] < d) ++j;
      if (j >= n) break;
      addPair(s, i, j, t, r);
      pct.push_back(100.0 * t.back() / (s.gt_distance_m[j] - s.gt_distance_m[i]));
    }
    out.push_back(finish(RpeResult::Unit::Metres, d, std::move(t), std::move(r)));
    out.back().translation_pct = errorStats(std::move(pct));
  }
  return out;
}

}  // namespace slamnav::eval
