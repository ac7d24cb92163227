slamnav_add_test(unit_navigation
  SOURCES test_navigator_core.cpp test_navigator_scenarios.cpp test_navigator_config.cpp
  DEPS slamnav::navigation slamnav::sim slamnav::config
  LABELS unit)
