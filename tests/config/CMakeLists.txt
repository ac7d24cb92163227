# Every shipped configuration (ini/*.ini, scenarios/*.ini) loads strictly.
slamnav_add_test(config_shipped SOURCES test_shipped_configs.cpp
  DEPS slamnav::slam slamnav::slam3d slamnav::io slamnav::eval slamnav::backend slamnav::sim slamnav::sim3d slamnav::navigation slamnav::live LABELS unit)
