slamnav_add_library(common
  SOURCES src/Error.cpp src/AtomicFile.cpp src/Progress.cpp src/Pose2.cpp src/MarkedSection.cpp src/StopRequest.cpp src/PeakMemory.cpp src/Json.cpp
  PUBLIC_DEPS Eigen3::Eigen Threads::Threads)
