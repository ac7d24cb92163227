#include "slamnav/odometry3d/GuessSearch3D.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace slamnav::odometry3d {

GuessSearch3DResult searchGuess3D(const Cloud3& cloud, const Target3D& target, const Eigen::Isometry3d& guess,
                                  const GuessSearch3DParams& p) {
  GuessSearch3DResult out;
  out.T_target_source = guess;
  if ((p.yaw_window_deg <= 0 && p.translation_window_m <= 0) || cloud.empty() || target.empty()) return out;
  // 1. Above-ground points, evenly subsampled.
  std::vector<float> z(cloud.xyz.row(2).data(), cloud.xyz.row(2).data() + cloud.size());
  const std::size_t k5 = z.size() / 20;
  std::nth_element(z.begin(), z.begin() + long(k5), z.end());
  const float z_min = z[k5] + float(p.min_height_m);
  std::vector<int> idx;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.xyz(2, Eigen::Index(i)) > z_min) idx.push_back(int(i));
  if (idx.size() < 20) return out;
  const std::size_t stride = std::max<std::size_t>(1, idx.size() / std::size_t(p.max_points));
  Eigen::Matrix3Xf pts(3, Eigen::Index((idx.size() + stride - 1) / stride));
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < idx.size(); i += stride) pts.col(n++) = cloud.xyz.col(idx[i]);
  pts.conservativeResize(3, n);
  // 2. Score = points with a map point within score_distance_m.
  const float d = float(p.score_distance_m);
  auto score = [&](const Eigen::Isometry3d& T) {
    const Eigen::Matrix3f R = T.rotation().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    int s = 0;
    for (Eigen::Index i = 0; i < pts.cols(); ++i)
      if (target.nearest(R * pts.col(i) + t, d)) ++s;
    return s;
  };
  out.guess_score = score(guess);
  out.score = out.guess_score;
  out.hypotheses = 1;
  // 3. Yaw about the base z axis and translation along base x / y, applied on the right of the guess.
  const int ny = p.yaw_window_deg > 0 ? int(std::floor(p.yaw_window_deg / p.yaw_step_deg)) : 0;
  const int nt = p.translation_window_m > 0 ? int(std::floor(p.translation_window_m / p.translation_step_m)) : 0;
  Eigen::Isometry3d best = guess;
  for (int a = -ny; a <= ny; ++a)
    for (int ix = -nt; ix <= nt; ++ix)
      for (int iy = -nt; iy <= nt; ++iy) {
        if (a == 0 && ix == 0 && iy == 0) continue;
        Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
        D.linear() = Eigen::AngleAxisd(a * p.yaw_step_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        D.translation() = Eigen::Vector3d(ix * p.translation_step_m, iy * p.translation_step_m, 0);
        const Eigen::Isometry3d T = guess * D;
        const int s = score(T);
        ++out.hypotheses;
        if (s > out.score) {
          out.score = s;
          best = T;
        }
      }
  if (out.score >= p.min_gain * std::max(1, out.guess_score) && out.score > out.guess_score) {
    out.T_target_source = best;
    out.moved = true;
  } else {
    out.score = out.guess_score;
  }
  return out;
}

}  // namespace slamnav::odometry3d
