slamnav_add_library(slam
  SOURCES src/TrajectoryAssembler.cpp src/LoopCandidates.cpp
  PUBLIC_DEPS slamnav::common slamnav::config)
