# Costmap layers (static + inflation, dynamic), cost-aware A*, path smoothing.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
slamnav_add_library(planning
  SOURCES src/Footprint.cpp src/DistanceTransform.cpp src/InflationLayer.cpp src/DynamicLayer.cpp
          src/AStarPlanner.cpp src/PathSmoother.cpp src/PathBlocked.cpp src/MrptGridAdapter.cpp
          src/CostmapWindow.cpp src/LaserScan2.cpp src/GridDistanceField.cpp
  PUBLIC_DEPS slamnav::common slamnav::config
  PRIVATE_DEPS opencv_core opencv_imgproc mrpt::maps)
