slamnav_add_test(integration_slam SOURCES test_map_command.cpp DEPS slamnav::eval slamnav::common LABELS integration)
