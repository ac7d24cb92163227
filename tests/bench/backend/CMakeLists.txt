# Pose-graph benchmark: our optimiser vs Ceres 2.1 and MRPT levmarq (not a ctest).
find_package(Ceres QUIET)
if(NOT Ceres_FOUND)
  message(STATUS "bench/backend: Ceres not found, benchmark skipped")
  return()
endif()
add_executable(bench_backend bench_backend.cpp CeresReference.cpp MrptReference.cpp IncrementalReplay.cpp)
target_link_libraries(bench_backend PRIVATE slamnav::backend Ceres::ceres mrpt::graphslam mrpt::graphs mrpt::poses)
target_compile_definitions(bench_backend PRIVATE
  SLAMNAV_SHARED_DATASETS="${SLAMNAV_SHARED_DATASETS}" SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
