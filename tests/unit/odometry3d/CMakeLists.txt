slamnav_add_test(unit_odometry3d
  SOURCES test_registration.cpp test_deskew.cpp test_preprocess3d.cpp test_lidar_odometry3d.cpp test_params3d.cpp
          test_real_velodyne.cpp test_guess_search3d.cpp test_voxel_slot_table.cpp VelodyneLog.cpp
  DEPS slamnav::odometry3d slamnav::io slamnav::config mrpt::obs mrpt::io mrpt::serialization
  LABELS unit)
