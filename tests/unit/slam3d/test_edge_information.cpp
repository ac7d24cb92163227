// Lidar edge information: the registration Hessian plus a per-edge covariance
// floor (EdgeInformation.h), and what it does in the keyframe graph: a
// verified loop under DCS pulls a drifting loop back when the odometry edges
// carry a realistic sigma, and is down-weighted to nothing when they carry
// the scan-to-map Hessian's millimetre sigma (the campus symptom).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "slamnav/backend/RobustKernel.h"
#include "slamnav/slam3d/EdgeInformation.h"
#include "slamnav/slam3d/KeyframeGraph3D.h"

using namespace slamnav;
using namespace slamnav::slam3d;

TEST(EdgeInformation, ConfidentHessianGivesTheFloor) {
  const Matrix6d H = Matrix6d::Identity() * 1e9;
  const Matrix6d I = edgeInformation(H, 1.0, 0.01, 0.001);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(I(i, i), 1e4, 1e4 * 1e-3);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(I(i, i), 1e6, 1e6 * 2e-3);
  EXPECT_LT((I - I.transpose()).norm(), 1e-6 * I.norm());
}

TEST(EdgeInformation, DegenerateDirectionStaysWeak) {
  // A corridor: translation along x unobserved by the scan (eigenvalue 0), everything else sharp.
  Matrix6d H = Matrix6d::Identity() * 1e9;
  H(0, 0) = 0.0;
  const Matrix6d I = edgeInformation(H, 1.0, 0.01, 0.001, 1.0);
  EXPECT_LT(I(0, 0), 1.01);  // 1 / (1 + 1e-4): the min_information floor, not the 1e4 of the floor sigma
  EXPECT_GT(I(0, 0), 0.99);
  EXPECT_NEAR(I(1, 1), 1e4, 10.0);
  // A weak but observed direction: the variances add.
  H(0, 0) = 2500.0;  // 2 cm from the scan
  const Matrix6d J = edgeInformation(H, 1.0, 0.01, 0.001, 1.0);
  EXPECT_NEAR(J(0, 0), 1.0 / (4e-4 + 1e-4), 1.0);
  // The scale applies to the Hessian only.
  const Matrix6d K = edgeInformation(H, 0.25, 0.01, 0.001, 1.0);
  EXPECT_NEAR(K(0, 0), 1.0 / (16e-4 + 1e-4), 1.0);
}

TEST(EdgeInformation, NonFiniteHessianFallsBackToTheFloors) {
  Matrix6d H = Matrix6d::Identity();
  H(2, 2) = NAN;
  const Matrix6d I = edgeInformation(H, 1.0, 0.01, 0.001, 1.0);
  ASSERT_TRUE(I.allFinite());
  EXPECT_NEAR(I(0, 0), 1.0 / (1.0 + 1e-4), 1e-6);
}

namespace {
constexpr const char* KERNEL = "huber";  // [loop3d] kernel as shipped

// A 40 m x 20 m rectangle driven once (1 m keyframes); the odometry turns 1 mrad too far per step.
std::vector<Eigen::Isometry3d> rectangle() {
  std::vector<Eigen::Isometry3d> T;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  const int sides[4] = {40, 20, 40, 20};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < sides[s]; ++i) {
      T.push_back(p);
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.translation() = Eigen::Vector3d(1, 0, 0);
      if (i == sides[s] - 1) step.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      p = p * step;
    }
  T.push_back(p);  // back at the start
  return T;
}

/// Largest position error after closing the loop (last keyframe to the first, true relative pose).
double closedLoopError(const Matrix6d& odo_info, const Matrix6d& loop_info, const std::string& kernel) {
  const auto truth = rectangle();
  KeyframeGraph3D g{KeyframeGraph3DParams{}};
  Eigen::Isometry3d guess = truth[0];
  for (std::size_t k = 0; k < truth.size(); ++k) {
    Eigen::Isometry3d step = k == 0 ? Eigen::Isometry3d::Identity() : truth[k - 1].inverse() * truth[k];
    if (k > 0) step.linear() = step.linear() * Eigen::AngleAxisd(1e-3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    guess = k == 0 ? guess : guess * step;
    g.addKeyframe(double(k), guess, step, odo_info, std::nullopt, Eigen::Vector3d::Zero());
    g.update();
  }
  const std::size_t last = truth.size() - 1;
  g.addLoop(0, last, truth[0].inverse() * truth[last], loop_info, backend::makeRobustKernel(kernel, 5.0));
  g.update();
  g.finalSolve(backend::OptimizerParams{});
  double e = 0;
  for (std::size_t k = 0; k < truth.size(); ++k)
    e = std::max(e, (g.pose(k).translation() - truth[k].translation()).norm());
  return e;
}
}  // namespace

TEST(EdgeInformation, LoopPullsTheDriftBackOnlyWithRealisticOdometrySigma) {
  const Matrix6d scan_hessian = Matrix6d::Identity() * 1e8;  // what a scan-to-map match reports
  const Matrix6d capped = Matrix6d::Identity() * 1e6;        // the old clamp: 1 mm, 1 mrad
  const double before = closedLoopError(capped, capped, "dcs");
  const double after = closedLoopError(edgeInformation(scan_hessian, 1.0, 0.01, 0.001),
                                       edgeInformation(scan_hessian, 1.0, 0.05, 0.002), KERNEL);
  std::printf("max error after the loop: capped information + dcs %.3f m, realistic sigmas + %s %.3f m\n", before,
              KERNEL, after);
  EXPECT_GT(before, 1.0);  // 1 mrad x 120 steps of heading drift, kept by DCS
  EXPECT_LT(after, 0.25 * before);
}
