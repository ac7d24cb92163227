// Small synthetic graphs with known optima for the back-end tests.
#pragma once

#include <random>

#include "slamnav/backend/PoseGraph.h"
#include "slamnav/backend/PriorFactor.h"
#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::backend::testing {

inline Eigen::Vector3d between2(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d t = rot2(a.z()).transpose() * (b.head<2>() - a.head<2>());
  return {t.x(), t.y(), std::remainder(b.z() - a.z(), 2 * M_PI)};
}

/// Ground truth of a planar loop: n poses on a circle of radius r.
inline std::vector<Eigen::Vector3d> circle2(int n, double r) {
  std::vector<Eigen::Vector3d> gt;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    gt.push_back({r * std::cos(a), r * std::sin(a), a + M_PI / 2});
  }
  return gt;
}

/// A loop graph with exact measurements (odometry + the closing edge) and
/// initial values perturbed by `noise`; pose 0 fixed.
inline PoseGraph loopGraph2(const std::vector<Eigen::Vector3d>& gt, double noise, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  PoseGraph g;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const double s = i == 0 ? 0.0 : noise;
    g.addVariable(Variable::makeSe2(Key(i), gt[i].x() + s * n01(rng), gt[i].y() + s * n01(rng),
                                    gt[i].z() + s * n01(rng), i == 0));
  }
  const Eigen::Matrix3d info = Eigen::Vector3d(100, 100, 400).asDiagonal();
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const std::size_t j = (i + 1) % gt.size();
    g.addFactor(std::make_shared<RelativePoseFactor2>(Key(i), Key(j), between2(gt[i], gt[j]), info,
                                                      j == i + 1 ? FactorRole::Odometry : FactorRole::LoopClosure));
  }
  return g;
}

struct Pose3 {
  Eigen::Vector3d t;
  Eigen::Quaterniond q;
};

inline Pose3 randomPose3(std::mt19937& rng, double t_scale = 2.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return {t_scale * Eigen::Vector3d(u(rng), u(rng), u(rng)),
          Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())};
}

/// A 3D helix loop with extra chords, exact measurements, perturbed guess.
inline PoseGraph helixGraph3(int n, double noise, std::vector<Pose3>* truth = nullptr, unsigned seed = 2) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Pose3> gt;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    gt.push_back({Eigen::Vector3d(3 * std::cos(a), 3 * std::sin(a), 0.1 * i),
                  Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(0.3 * std::sin(a), Eigen::Vector3d::UnitX()))});
  }
  PoseGraph g;
  for (int i = 0; i < n; ++i) {
    const double s = i == 0 ? 0.0 : noise;
    const Eigen::Quaterniond dq = expSo3(s * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)));
    g.addVariable(Variable::makeSe3(Key(i), gt[i].t + s * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)),
                                    gt[i].q * dq, i == 0));
  }
  Eigen::Matrix<double, 6, 6> info = Eigen::Matrix<double, 6, 6>::Identity() * 100;
  auto edge = [&](int i, int j, FactorRole role) {
    g.addFactor(std::make_shared<RelativePoseFactor3>(Key(i), Key(j), gt[i].q.conjugate() * (gt[j].t - gt[i].t),
                                                      gt[i].q.conjugate() * gt[j].q, info, role));
  };
  for (int i = 0; i + 1 < n; ++i) edge(i, i + 1, FactorRole::Odometry);
  edge(n - 1, 0, FactorRole::LoopClosure);
  for (int i = 0; i + n / 2 < n; i += 3) edge(i, i + n / 2, FactorRole::LoopClosure);
  if (truth) *truth = gt;
  return g;
}

}  // namespace slamnav::backend::testing
