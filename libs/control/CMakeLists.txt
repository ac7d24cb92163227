# DWA local controller with DWB-style critics, goal checker, oscillation
# detection, rotate / back-up recoveries.
slamnav_add_library(control
  SOURCES src/Trajectory.cpp src/DynamicWindow.cpp src/CollisionChecker.cpp src/CriticFactory.cpp
          src/DwaController.cpp src/RotateInPlace.cpp src/GoalChecker.cpp src/OscillationDetector.cpp
          src/Recovery.cpp src/ProgressChecker.cpp
          src/critics/GoalDistanceCritic.cpp src/critics/PathDistanceCritic.cpp src/critics/ClearanceCritic.cpp
          src/critics/SmoothnessCritic.cpp
  PUBLIC_DEPS slamnav::planning slamnav::common slamnav::config)
