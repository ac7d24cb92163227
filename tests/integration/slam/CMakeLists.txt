slamnav_add_test(integration_slam SOURCES test_map_command.cpp test_loop_consistency.cpp test_seattle_accuracy.cpp test_motion_gating.cpp
                 DEPS slamnav::eval slamnav::common slamnav::slam slamnav::io slamnav::odometry mrpt::obs LABELS integration)
