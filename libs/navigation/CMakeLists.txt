# The navigator: costmap + A* + DWA + recoveries as a state machine (pure core),
# driven through mrpt::nav::CRobot2NavInterface, plus the adapter the scenario
# runner uses.
slamnav_add_library(navigation
  SOURCES src/NavigatorConfig.cpp src/PseudoScan.cpp src/NavigatorCore.cpp src/Navigator.cpp
          src/SlamnavNavigator.cpp
  PUBLIC_DEPS slamnav::planning slamnav::control slamnav::common slamnav::config slamnav::sim
  PRIVATE_DEPS mrpt::nav mrpt::maps mrpt::kinematics)
