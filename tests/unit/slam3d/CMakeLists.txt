slamnav_add_test(unit_slam3d
  SOURCES test_keyframe_graph3d.cpp test_edge_information.cpp test_imu_buffer.cpp test_keyframe_selector3d.cpp test_kitti_error.cpp test_degenerate_directions.cpp test_keyframe_cloud_store.cpp test_imu_velocity_filter.cpp
  DEPS slamnav::slam3d slamnav::imu slamnav::backend slamnav::eval
  LABELS unit)
