slamnav_add_test(unit_sim3d
  SOURCES test_primitives.cpp test_trajectory.cpp test_vlp16.cpp test_imu_sim.cpp test_gps_sim.cpp
          test_scenario3d.cpp test_simulation.cpp test_mrpt_vlp16.cpp test_deskew_sim.cpp test_degeneracy_sim.cpp test_aggressive_lidar_only.cpp CastSweeps.cpp
  DEPS slamnav::sim3d slamnav::imu slamnav::io slamnav::odometry3d slamnav::config mrpt::obs mrpt::hwdrivers mrpt::topography mrpt::io mrpt::serialization
  LABELS unit)
