slamnav_add_test(unit_navigation
  SOURCES test_navigator_core.cpp test_navigator_scenarios.cpp test_navigator_config.cpp test_localizer.cpp
  DEPS slamnav::navigation slamnav::sim slamnav::config slamnav::odometry slamnav::planning mrpt::obs
  LABELS unit)
