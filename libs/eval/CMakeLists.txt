# Trajectory evaluation: TUM trajectories, ATE, RPE, the Kümmerle relations
# metric and a PNG plot (the only file that uses OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ZLIB REQUIRED)
slamnav_add_library(eval
  SOURCES src/Trajectory.cpp src/NumericLines.cpp src/TumFile.cpp src/PlanarTextFile.cpp src/Association.cpp
          src/PlanarAlignment.cpp src/SpatialAlignment.cpp src/ErrorStats.cpp src/AbsoluteTrajectoryError.cpp
          src/RelativePoseError.cpp src/Relations.cpp src/EvalParams.cpp src/Evaluation.cpp
          src/TrajectoryPlot.cpp src/KittiRelativeError.cpp
  PUBLIC_DEPS slamnav::common slamnav::config Eigen3::Eigen
  PRIVATE_DEPS ${OpenCV_LIBS} ZLIB::ZLIB)
target_include_directories(slamnav_eval PRIVATE ${OpenCV_INCLUDE_DIRS})
