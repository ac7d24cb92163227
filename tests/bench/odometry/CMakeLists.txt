# Benchmark (not a ctest test): our 2D matchers and lidar odometry vs MRPT's
# CICP / CMetricMapBuilderICP on the same data, one run; writes its section of
# docs/benchmarks.md.
add_executable(bench_odometry2d bench_odometry2d.cpp bench_odometry_sequence.cpp MrptIcp.cpp MrptIcpSlam.cpp)
target_compile_options(bench_odometry2d PRIVATE -Wall -Wextra)
target_link_libraries(bench_odometry2d PRIVATE slamnav::odometry slamnav::common mrpt::slam mrpt::maps mrpt::obs z)
target_compile_definitions(bench_odometry2d PRIVATE
  SLAMNAV_SHARED_DATASETS="${SLAMNAV_SHARED_DATASETS}" SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
