slamnav_add_library(slam
  SOURCES src/TrajectoryAssembler.cpp
  PUBLIC_DEPS slamnav::common)
