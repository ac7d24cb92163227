# Live SLAM from MRPT hardware drivers (CGenericSensor in threads) through the
# same MeasurementStream / MapSession path as replay; crash-safe recording;
# robot base adapter with watchdog and emergency stop; a replay sensor; localization
# and navigation on a prior map; simulated lidar and odometry drivers (closed loop).
find_package(ZLIB REQUIRED)
file(GLOB _live_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slamnav_add_library(live
  SOURCES ${_live_sources}
  PUBLIC_DEPS slamnav::common slamnav::config slamnav::io slamnav::slam slamnav::sim slamnav::navigation slamnav::eval
              Threads::Threads
  PRIVATE_DEPS mrpt::hwdrivers mrpt::obs mrpt::io mrpt::serialization mrpt::config mrpt::nav mrpt::kinematics mrpt::maps
               ZLIB::ZLIB)
# loadMapConfig / makeMapSession live in slam3d once the 3D pipeline is in (it sees both pipelines).
if(TARGET slamnav::slam3d)
  target_link_libraries(slamnav_live PUBLIC slamnav::slam3d)
endif()
