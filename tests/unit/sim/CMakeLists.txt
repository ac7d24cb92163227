slamnav_add_test(unit_sim
  SOURCES test_shape2.cpp test_diff_drive_robot.cpp test_moving_obstacle.cpp test_lidar.cpp test_simulator.cpp
          test_optimal_path.cpp test_scenario.cpp test_runner.cpp test_mrpt_navigator.cpp
  DEPS slamnav::sim
  LABELS unit)
