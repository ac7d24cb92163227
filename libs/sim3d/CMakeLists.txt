# 3D simulator: worlds of boxes/planes/cylinders, car-like trajectories, VLP-16
# packets, IMU, GPS (NMEA) and wheel odometry into rawlogs with ground truth.
# MRPT stays inside src/ (Observations.cpp, Vlp16.cpp, Geodetic.cpp).
slamnav_add_library(sim3d
  SOURCES src/Primitives.cpp src/World.cpp src/WorldParams.cpp src/Path.cpp src/Trajectory.cpp src/Vlp16.cpp
          src/ImuSimulator.cpp src/Geodetic.cpp src/GpsSimulator.cpp src/OdometrySimulator.cpp src/Scenario3D.cpp
          src/Observations.cpp src/Simulation.cpp
  PUBLIC_DEPS slamnav::common slamnav::config slamnav::imu Eigen3::Eigen
  PRIVATE_DEPS slamnav::io mrpt::obs mrpt::hwdrivers mrpt::poses Threads::Threads)
