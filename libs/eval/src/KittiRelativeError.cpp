#include "slamnav/eval/KittiRelativeError.h"

#include <cmath>

namespace slamnav::eval {
namespace {
Eigen::Isometry3d toIso(const StampedPose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = p.q_world_body.normalized().toRotationMatrix();
  T.translation() = p.t_world_body;
  return T;
}
}  // namespace

KittiResult computeKittiError(const Trajectory& est, const Trajectory& gt, const KittiParams& p) {
  std::vector<Eigen::Isometry3d> E, G;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const auto j = gt.nearest(est[i].stamp_s, p.max_dt_s);
    if (!j) continue;
    E.push_back(toIso(est[i]));
    G.push_back(toIso(gt[*j]));
  }
  KittiResult r;
  r.associated = E.size();
  if (E.size() < 2) return r;
  std::vector<double> dist(G.size(), 0.0);  // path length along the ground truth
  for (std::size_t i = 1; i < G.size(); ++i)
    dist[i] = dist[i - 1] + (G[i].translation() - G[i - 1].translation()).norm();
  double sum_t = 0, sum_r = 0;
  for (double L : p.lengths_m) {
    KittiSegmentError s;
    s.length_m = L;
    double st = 0, sr = 0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < G.size(); i += std::max<std::size_t>(1, p.step)) {
      if (j < i) j = i;
      while (j < G.size() && dist[j] < dist[i] + L) ++j;
      if (j >= G.size()) break;
      const Eigen::Isometry3d dG = G[i].inverse() * G[j], dE = E[i].inverse() * E[j];
      const Eigen::Isometry3d err = dE.inverse() * dG;
      st += err.translation().norm() / L;
      sr += Eigen::AngleAxisd(err.linear()).angle() * 180.0 / M_PI / L;
      ++s.segments;
    }
    if (s.segments == 0) continue;
    s.translation_pct = 100.0 * st / double(s.segments);
    s.rotation_deg_per_m = sr / double(s.segments);
    sum_t += st;
    sum_r += sr;
    r.segments += s.segments;
    r.per_length.push_back(s);
  }
  if (r.segments) {
    r.translation_pct = 100.0 * sum_t / double(r.segments);
    r.rotation_deg_per_m = sum_r / double(r.segments);
  }
  return r;
}

}  // namespace slamnav::eval
