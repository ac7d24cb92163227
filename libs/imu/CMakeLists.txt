# IMU preintegration on the manifold (Forster et al., T-RO 2017): pure cores
# over Eigen, no MRPT; ImuFactor.cpp adapts the residual to the back end.
slamnav_add_library(imu
  SOURCES
    src/So3.cpp src/PreintegratedImu.cpp src/ImuPreintegrator.cpp src/StaticInitializer.cpp
    src/ImuResidual.cpp src/ImuFactor.cpp
  PUBLIC_DEPS slamnav::common slamnav::config slamnav::backend Eigen3::Eigen)
