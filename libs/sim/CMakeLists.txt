# 2D navigation simulator, scenarios and the scenario runner; MRPT's reactive
# navigator as the first client (the benchmark peer).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
slamnav_add_library(sim
  SOURCES src/Shape2.cpp src/DiffDriveRobot.cpp src/MovingObstacle.cpp src/WorldMap.cpp src/RosMapReader.cpp
          src/Lidar.cpp src/Simulator.cpp src/SimRobotInterface.cpp src/MrptReactiveNavigator.cpp
          src/Scenario.cpp src/OptimalPath.cpp src/RunRecorder.cpp src/PathImage.cpp src/ScenarioRunner.cpp
  PUBLIC_DEPS slamnav::common slamnav::config mrpt::nav mrpt::maps mrpt::obs mrpt::kinematics Eigen3::Eigen
  PRIVATE_DEPS mrpt::io mrpt::serialization ${OpenCV_LIBS})
target_include_directories(slamnav_sim PRIVATE ${OpenCV_INCLUDE_DIRS})

# Deterministic generator of the scenario worlds in maps/worlds/.
add_executable(slamnav_make_worlds tools/make_worlds.cpp)
target_link_libraries(slamnav_make_worlds PRIVATE slamnav::sim slamnav::common ${OpenCV_LIBS})
target_include_directories(slamnav_make_worlds PRIVATE ${OpenCV_INCLUDE_DIRS})
