# Ingestion: MRPT rawlog and CARMEN readers behind one time-ordered
# MeasurementStream, rawlog writing and log conversion.
find_package(ZLIB REQUIRED)
file(GLOB _io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slamnav_add_library(io
  SOURCES ${_io_sources}
  PUBLIC_DEPS slamnav::common slamnav::config Eigen3::Eigen
  PRIVATE_DEPS mrpt::obs mrpt::maps mrpt::io mrpt::serialization mrpt::poses mrpt::topography ZLIB::ZLIB)
