// The goal critic with the travel-distance field: a rollout towards an
// obstacle between robot and goal is not progress (the straight-line metric
// says it is); the way round the wall's end scores better.
#include <gtest/gtest.h>

#include "Scene.h"
#include "slamnav/control/critics/GoalDistanceCritic.h"
#include "slamnav/planning/GridDistanceField.h"

using namespace slamnav;
using namespace slamnav::control;
using common::Pose2;

namespace {
Trajectory endingAt(const Pose2& T) {
  Trajectory t;
  t.poses = {T};
  return t;
}
}  // namespace

TEST(GoalDistanceCritic, GridMetricPrefersTheWayRoundAWall) {
  // 6 m x 6 m, wall at x = 3 m from y = 0 to 4 m; robot at (1.5, 1) facing east, goal (4.5, 1).
  const auto grid = scene::boxes(6, 6, {{2.9, 0.0, 3.1, 4.0}});
  const planning::Costmap cm = scene::costmapOf(grid, 0.25);
  const Eigen::Vector2d goal(4.5, 1.0);
  const auto field = planning::distanceFromGoal(cm, goal, false, {-1, -1}, {7, 7});
  const Pose2 robot(1.5, 1.0, 0.0);
  const Velocity2 v{0, 0};
  const auto path = scene::line(robot.translation(), goal);  // straight through the wall: only the carrot uses it
  const DwaParams dwa;
  const CriticContext ctx{robot, v, path, cm, dwa, 0, &field};
  const Trajectory towards_wall = endingAt(Pose2(2.3, 1.0, 0.0));
  const Trajectory round_the_end = endingAt(Pose2(1.6, 2.0, M_PI / 2));

  GoalDistanceCritic grid_critic(1.0, 1.5, 0.3, /*grid_metric=*/true);
  grid_critic.prepare(ctx);
  EXPECT_LT(grid_critic.score(round_the_end), grid_critic.score(towards_wall));

  GoalDistanceCritic straight(1.0, 1.5, 0.3, /*grid_metric=*/false);
  straight.prepare(ctx);
  EXPECT_GT(straight.score(round_the_end), straight.score(towards_wall));  // the stall the grid metric avoids

  // Without a field the grid critic falls back to the straight line.
  const CriticContext no_field{robot, v, path, cm, dwa, 0, nullptr};
  grid_critic.prepare(no_field);
  EXPECT_DOUBLE_EQ(grid_critic.score(towards_wall), straight.score(towards_wall));
}
