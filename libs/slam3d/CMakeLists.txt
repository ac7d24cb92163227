# 3D lidar-inertial SLAM (LIO-SAM shape): IMU buffer with the time-alignment
# policy, keyframes, SE(3) graph with odometry / IMU / GNSS / loop factors, the
# Lio3D core (pure), and its MapSession with the outputs (MRPT only in
# Lio3DSession.cpp and Lio3DOutputs.cpp). Also the map factory that sees both
# pipelines (slam::loadMapConfig, slam::makeMapSession).
slamnav_add_library(slam3d
  SOURCES src/Lio3DConfig.cpp src/KeyframeSelector3D.cpp src/ImuBuffer.cpp src/WheelOdometryBuffer.cpp src/EuclideanFactors.cpp
          src/EdgeInformation.cpp src/KeyframeGraph3D.cpp src/GnssAlignment.cpp src/Lio3D.cpp src/Lio3DSession.cpp src/Lio3DOutputs.cpp
          src/MapFactory.cpp src/KeyframeCloudStore.cpp src/ImuVelocityFilter.cpp
  PUBLIC_DEPS slamnav::common slamnav::config slamnav::io slamnav::backend slamnav::imu slamnav::odometry3d
              slamnav::slam Eigen3::Eigen
  PRIVATE_DEPS slamnav::eval slamnav::mapping mrpt::obs mrpt::maps mrpt::opengl mrpt::poses)
