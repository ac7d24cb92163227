# Map building from optimised poses + 2D scans (MRPT occupancy grid and point
# map) and the map files: .gridmap.gz, ROS png+yaml, .simplemap, .3Dscene,
# .ply; and reading prior maps back for navigation. OpenCV only in RosMapFile.cpp.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ZLIB REQUIRED)
slamnav_add_library(mapping
  SOURCES src/GridMapBuilder.cpp src/GridMapStats.cpp src/PointMapBuilder.cpp src/GridMapFile.cpp
          src/RosMapYaml.cpp src/RosMapFile.cpp src/SimpleMapFile.cpp src/SceneFile.cpp
          src/PointCloudFile.cpp src/PriorMap.cpp src/MapOutputs.cpp src/ScanAgreement.cpp src/PcdFile.cpp src/GzFile.cpp
  PUBLIC_DEPS slamnav::common slamnav::config Eigen3::Eigen
  PRIVATE_DEPS mrpt::maps mrpt::obs mrpt::opengl mrpt::poses mrpt::io mrpt::serialization ${OpenCV_LIBS} ZLIB::ZLIB)
target_include_directories(slamnav_mapping PRIVATE ${OpenCV_INCLUDE_DIRS})
