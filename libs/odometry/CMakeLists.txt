# 2D scan matching and lidar odometry: pure cores over Eigen; ScanConversion.cpp
# is the only file that sees MRPT.
slamnav_add_library(odometry
  SOURCES
    src/ScanPreprocessor.cpp src/ScanConversion.cpp src/NdtGrid.cpp src/MatchTarget.cpp
    src/GaussNewton.cpp src/IcpMatcher.cpp src/NdtMatcher.cpp src/HybridMatcher.cpp
    src/ScanMatcherFactory.cpp src/KeyframeSelector.cpp src/AdaptiveThreshold.cpp
    src/LocalMap.cpp src/LidarOdometry.cpp src/Localizability2D.cpp src/LikelihoodGrid.cpp src/CorrelativeMatcher.cpp
    src/FineStageMatcher.cpp
  PUBLIC_DEPS slamnav::common slamnav::config Eigen3::Eigen
  PRIVATE_DEPS mrpt::obs)
