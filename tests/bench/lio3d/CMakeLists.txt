# 3D lidar-inertial benchmark: slamnav map (ini/lio-3d.ini) in several sensor configurations on the
# simulated 3D sequences (generated with slamnav simulate when missing) beside the peer, frame-to-frame
# PCL NDT / ICP odometry (tests/bench/odometry3d/PclOdometry.cpp, PCL only there), one run.
# Debian 12's VTK wants MPI::MPI_C (MRPT-NOTES).
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.10 QUIET COMPONENTS common registration)
if(NOT PCL_FOUND)
  message(STATUS "bench_lio3d: PCL not found, benchmark skipped")
  return()
endif()
add_executable(bench_lio3d bench_lio3d.cpp PclBaseline.cpp ${CMAKE_SOURCE_DIR}/tests/bench/odometry3d/PclOdometry.cpp)
target_compile_options(bench_lio3d PRIVATE -Wall -Wextra)
target_include_directories(bench_lio3d PRIVATE ${PCL_INCLUDE_DIRS} ${CMAKE_SOURCE_DIR}/tests/bench/odometry3d)
target_link_libraries(bench_lio3d PRIVATE slamnav::eval slamnav::common slamnav::io slamnav::odometry3d ${PCL_LIBRARIES})
target_compile_definitions(bench_lio3d PRIVATE SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SLAMNAV_EXE="$<TARGET_FILE:slamnav>")
add_dependencies(bench_lio3d slamnav)
