// KeyframeGraph2D::removeLoop: the graph rebuilt without a loop solves to the
// same poses as a graph that never had it, and its loop ids stay valid.
#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/slam/KeyframeGraph2D.h"

using namespace slamnav;

namespace {
// A square of 4 x 5 keyframes, 1 m apart, turning 90 deg at each corner; odometry with a yaw bias.
void buildSquare(slam::KeyframeGraph2D& g, std::vector<common::Pose2>& truth) {
  common::Pose2 est, gt;
  for (int k = 0; k < 20; ++k) {
    const bool corner = k % 5 == 4;
    const common::Pose2 step(1.0, 0.0, corner ? M_PI / 2 : 0.0);
    const common::Pose2 meas(1.0, 0.0, (corner ? M_PI / 2 : 0.0) + 0.01);
    if (k == 0) {
      g.addKeyframe(est);
    } else {
      est = est * meas;
      g.addKeyframe(est);
      g.addOdometry(k - 1, k, meas);
      g.update();
    }
    truth.push_back(gt);
    gt = gt * step;
  }
}
}  // namespace

TEST(KeyframeGraph2D, RemovedLoopLeavesTheSolutionOfAGraphWithoutIt) {
  slam::GraphParams p;
  p.loop_information_scale = 1.0;
  const Eigen::Matrix3d info = Eigen::Vector3d(1e4, 1e4, 1e5).asDiagonal();
  std::vector<common::Pose2> truth;

  slam::KeyframeGraph2D with(p), without(p);
  buildSquare(with, truth);
  truth.clear();
  buildSquare(without, truth);
  const common::Pose2 good = common::between(truth[0], truth[19]);
  const std::size_t id_good = with.addLoop(0, 19, good, info);
  without.addLoop(0, 19, good, info);
  with.update();
  without.update();
  const std::vector<common::Pose2> before = with.poses();
  // A wrong loop (2 m, 10 deg off) pulls the square out of shape ...
  const std::size_t id_bad = with.addLoop(5, 15, common::between(truth[5], truth[15]) * common::Pose2(2.0, 0.0, 0.17), info);
  with.update();
  const double pulled = std::hypot(with.pose(15).x - before[15].x, with.pose(15).y - before[15].y);
  EXPECT_GT(pulled, 0.1);  // the wrong loop really bent the graph
  EXPECT_EQ(id_bad, id_good + 1);
  EXPECT_GT(with.loopChi2(id_bad), 100.0);
  EXPECT_EQ(with.loopCount(), 2u);
  // ... and removing it gives the poses of the graph that never had it.
  with.removeLoop(id_bad, before);
  EXPECT_FALSE(with.loopActive(id_bad));
  EXPECT_TRUE(with.loopActive(id_good));
  EXPECT_EQ(with.loopCount(), 1u);
  EXPECT_EQ(with.loopChi2(id_bad), -1.0);
  EXPECT_EQ(with.loopWeights().size(), 2u);
  EXPECT_EQ(with.loopWeights()[id_bad], -1.0);
  backend::OptimizerParams batch;
  with.optimize(batch);
  without.optimize(batch);
  for (std::size_t k = 0; k < with.size(); ++k) {
    EXPECT_NEAR(with.pose(k).x, without.pose(k).x, 1e-6) << k;
    EXPECT_NEAR(with.pose(k).y, without.pose(k).y, 1e-6) << k;
    EXPECT_NEAR(with.pose(k).yaw, without.pose(k).yaw, 1e-6) << k;
  }
}
