# 2D SLAM benchmark: slamnav map vs MRPT icp-slam vs odometry, same logs, one run.
add_executable(bench_slam2d bench_slam2d.cpp ChildProcess.cpp)
target_compile_options(bench_slam2d PRIVATE -Wall -Wextra)
target_link_libraries(bench_slam2d PRIVATE slamnav::io slamnav::eval slamnav::common mrpt::obs)
target_compile_definitions(bench_slam2d PRIVATE
  SLAMNAV_SHARED_DATASETS="${SLAMNAV_SHARED_DATASETS}" SLAMNAV_MRPT_DATASETS="${SLAMNAV_MRPT_DATASETS}"
  SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SLAMNAV_EXE="$<TARGET_FILE:slamnav>")
add_dependencies(bench_slam2d slamnav)
