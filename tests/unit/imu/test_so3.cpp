#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "slamnav/imu/So3.h"

using namespace slamnav::imu;

TEST(So3, ExpLogRoundTripIncludingSmallAndNearPi) {
  const std::vector<Eigen::Vector3d> cases{{0.3, -0.5, 1.1}, {1e-9, -2e-9, 3e-10}, {1e-5, 0, 2e-5},
                                          {0, 0, M_PI - 1e-7}, {0, 0, 0}};
  for (const Eigen::Vector3d& phi : cases) {
    const Eigen::Matrix3d R = expSO3(phi);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((logSO3(R) - phi).norm(), 1e-9) << phi.transpose();
  }
}

TEST(So3, RightJacobianMatchesNumericDifference) {
  const std::vector<Eigen::Vector3d> cases{{0.4, -0.7, 0.9}, {1e-8, 0, -1e-8}};
  for (const Eigen::Vector3d& phi : cases) {
    const Eigen::Matrix3d Jr = rightJacobianSO3(phi);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k) * h;
      const Eigen::Vector3d num = logSO3(expSO3(phi).transpose() * expSO3(phi + e)) / h;
      EXPECT_LT((num - Jr.col(k)).norm(), 1e-5);
    }
    EXPECT_LT((rightJacobianInverseSO3(phi) * Jr - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  }
}
