#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/sim/MovingObstacle.h"

using namespace slamnav::sim;

TEST(MovingObstacle, PedestrianWalksBouncesLoopsAndStops) {
  MovingObstacleParams p;
  p.waypoints = {0, 0, 4, 0};
  p.speed_mps = 2.0;
  p.start_s = 1.0;
  MovingObstacle bounce("p", p);
  EXPECT_NEAR(bounce.shapeAt(0.5)->center().x(), 0.0, 1e-12);  // not started
  EXPECT_NEAR(bounce.shapeAt(2.0)->center().x(), 2.0, 1e-12);
  EXPECT_NEAR(bounce.shapeAt(4.0)->center().x(), 2.0, 1e-12);  // on its way back
  p.at_end = "stop";
  EXPECT_NEAR(MovingObstacle("p", p).shapeAt(10.0)->center().x(), 4.0, 1e-12);
  p.at_end = "loop";  // closed path: (0,0) (4,0) (4,4) and back to (0,0)
  p.waypoints = {0, 0, 4, 0, 4, 4};
  const MovingObstacle loop("p", p);
  const auto on_diagonal = loop.shapeAt(1.0 + 10.0 / 2.0)->center();  // 2 m down the closing diagonal
  EXPECT_NEAR(on_diagonal.x(), 4 - std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(on_diagonal.y(), 4 - std::sqrt(2.0), 1e-9);
  const double lap = 8 + 4 * std::sqrt(2.0);
  EXPECT_NEAR(loop.shapeAt(1.0 + (lap + 2.0) / 2.0)->center().x(), 2.0, 1e-9);  // second lap
}

TEST(MovingObstacle, DoorAppearsAtItsTime) {
  MovingObstacleParams p;
  p.type = "door";
  p.waypoints.clear();
  p.rect = {1, 2, 3, 4};
  p.appear_s = 5;
  MovingObstacle door("d", p);
  EXPECT_FALSE(door.shapeAt(4.9));
  ASSERT_TRUE(door.shapeAt(5.0));
  EXPECT_LT(door.shapeAt(5.0)->signedDistance({2, 3}), 0);
}

TEST(MovingObstacle, ValidateRejectsMismatchedFields) {
  MovingObstacleParams p;
  p.waypoints = {1, 2, 3};
  EXPECT_THROW(p.validate(), slamnav::config::InvalidParam);
  p.type = "door";
  p.waypoints.clear();
  p.rect = {0, 0, -1, 1};
  EXPECT_THROW(p.validate(), slamnav::config::InvalidParam);
}
