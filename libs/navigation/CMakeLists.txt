# The navigator: costmap + A* + DWA + recoveries as a state machine (pure core),
# driven through mrpt::nav::CRobot2NavInterface, plus the adapter the scenario
# runner uses.
slamnav_add_library(navigation
  SOURCES src/NavigatorConfig.cpp src/PseudoScan.cpp src/NavigatorCore.cpp src/Navigator.cpp
          src/SlamnavNavigator.cpp src/LocalizationMap.cpp src/MatchConfidence.cpp
          src/GlobalRelocalizer.cpp src/Localizer.cpp src/SimLocalizer.cpp
  PUBLIC_DEPS slamnav::odometry slamnav::planning slamnav::control slamnav::common slamnav::config slamnav::sim
  PRIVATE_DEPS mrpt::nav mrpt::maps mrpt::kinematics mrpt::obs)
