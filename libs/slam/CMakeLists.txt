slamnav_add_library(slam
  SOURCES src/TrajectoryAssembler.cpp src/LoopCandidates.cpp src/KeyframeGraph2D.cpp src/LoopClosure.cpp
          src/Slam2DConfig.cpp src/Slam2D.cpp src/WheelOdometryTracker.cpp src/Slam2DOutputs.cpp src/MapConfig.cpp src/SubmapCache.cpp src/ScanRefinement.cpp
          src/MapSession.cpp src/Slam2DSession.cpp src/LoopConsistency.cpp
  PUBLIC_DEPS slamnav::common slamnav::config slamnav::io slamnav::mapping slamnav::odometry slamnav::backend
  PRIVATE_DEPS slamnav::eval slamnav::mapping mrpt::obs)
