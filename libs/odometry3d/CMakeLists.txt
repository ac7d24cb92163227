# 3D registration front end: preprocessing, deskew, NDT / point-to-plane ICP /
# hybrid, bounded voxel-hash local map, scan-to-map lidar odometry. Pure Eigen
# cores; no PCL or MRPT here (the PCL baseline lives in tests/bench/odometry3d).
slamnav_add_library(odometry3d
  SOURCES
    src/Cloud3.cpp src/Deskew.cpp src/VoxelFilter.cpp src/GroundSegmentation.cpp src/LoamFeatures.cpp
    src/Preprocess3D.cpp src/Target3D.cpp src/GaussNewton3D.cpp src/IcpPointToPlane3D.cpp
    src/NdtMatcher3D.cpp src/HybridMatcher3D.cpp src/Registration3DFactory.cpp src/LocalMap3D.cpp
    src/LidarOdometry3D.cpp src/GuessSearch3D.cpp src/VoxelSlotTable.cpp
  PUBLIC_DEPS slamnav::common slamnav::config Eigen3::Eigen
  PRIVATE_DEPS slamnav::odometry)
