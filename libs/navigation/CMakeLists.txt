# The navigator: costmap + A* + DWA + recoveries as a state machine (pure core),
# driven through mrpt::nav::CRobot2NavInterface, plus the adapter the scenario
# runner uses.
slamnav_add_library(navigation
  SOURCES src/NavigatorConfig.cpp src/PseudoScan.cpp src/NavigatorCore.cpp src/Navigator.cpp
          src/SlamnavNavigator.cpp src/LocalizationMap.cpp src/MatchConfidence.cpp
          src/GlobalRelocalizer.cpp src/Localizer.cpp src/SimLocalizer.cpp src/ShippedConfig.cpp
  PUBLIC_DEPS slamnav::odometry slamnav::planning slamnav::control slamnav::common slamnav::config slamnav::sim
  PRIVATE_DEPS mrpt::nav mrpt::maps mrpt::kinematics mrpt::obs)

# ini/navigate.ini compiled in (ShippedConfig.h): `slamnav navigate` without --config runs it.
set(_shipped_ini ${PROJECT_SOURCE_DIR}/ini/navigate.ini)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_shipped_ini})
file(READ ${_shipped_ini} _shipped_ini_text)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/ShippedNavigateIni.inc.tmp
     "R\"slamnav_ini(${_shipped_ini_text})slamnav_ini\"\n")
file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/generated/ShippedNavigateIni.inc.tmp
     ${CMAKE_CURRENT_BINARY_DIR}/generated/ShippedNavigateIni.inc ONLY_IF_DIFFERENT)
target_include_directories(slamnav_navigation PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
