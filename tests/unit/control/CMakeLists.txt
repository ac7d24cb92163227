slamnav_add_test(unit_control
  SOURCES test_dwa.cpp test_goal_checker.cpp test_oscillation.cpp test_recovery.cpp test_control_params.cpp
          test_goal_distance_critic.cpp
  DEPS slamnav::control slamnav::planning slamnav::config
  LABELS unit)
