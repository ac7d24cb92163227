slamnav_add_test(unit_odometry
  SOURCES test_preprocess.cpp test_matchers.cpp test_keyframes.cpp test_real_scans.cpp test_lidar_odometry.cpp test_correlative.cpp test_params.cpp test_scan_conversion.cpp test_match_target.cpp test_localizability.cpp test_fine_stage.cpp test_nearest_memo.cpp test_motion_gating.cpp
  DEPS slamnav::odometry slamnav::config mrpt::obs mrpt::io mrpt::serialization z
  LABELS unit)
