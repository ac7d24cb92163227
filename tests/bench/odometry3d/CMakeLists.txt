# Benchmark (not a ctest test): our 3D lidar odometry (scan-to-map) and
# frame-to-frame matchers vs PCL's NDT / ICP / GICP frame-to-frame, one run,
# same inputs; writes the odometry3d section of docs/benchmarks.md.
# PCL only in PclOdometry.cpp. Debian 12's VTK wants MPI::MPI_C (MRPT-NOTES).
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.10 QUIET COMPONENTS common registration)
if(NOT PCL_FOUND)
  message(STATUS "bench_odometry3d: PCL not found, benchmark skipped")
  return()
endif()
add_executable(bench_odometry3d bench_odometry3d.cpp Sequence3D.cpp PclOdometry.cpp
               ${CMAKE_SOURCE_DIR}/tests/unit/odometry3d/VelodyneLog.cpp)
target_compile_options(bench_odometry3d PRIVATE -Wall -Wextra)
target_include_directories(bench_odometry3d PRIVATE ${PCL_INCLUDE_DIRS} ${CMAKE_SOURCE_DIR}/tests/unit/odometry3d)
target_link_libraries(bench_odometry3d PRIVATE slamnav::odometry3d slamnav::io slamnav::common ${PCL_LIBRARIES}
                      mrpt::obs mrpt::io mrpt::serialization)
target_compile_definitions(bench_odometry3d PRIVATE
  SLAMNAV_MRPT_DATASETS="${SLAMNAV_MRPT_DATASETS}" SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
