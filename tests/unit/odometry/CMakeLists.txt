slamnav_add_test(unit_odometry
  SOURCES test_preprocess.cpp test_matchers.cpp test_keyframes.cpp
  DEPS slamnav::odometry
  LABELS unit)
