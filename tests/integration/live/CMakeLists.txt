slamnav_add_test(integration_live SOURCES test_live_command.cpp
  DEPS slamnav::io slamnav::common mrpt::obs LABELS integration)
slamnav_add_test(integration_live_nav SOURCES test_live_navigation.cpp LABELS integration)
