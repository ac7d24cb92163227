slamnav_add_test(integration_slam3d
  SOURCES test_lio3d_sim.cpp
  DEPS slamnav::eval slamnav::common
  LABELS integration)
