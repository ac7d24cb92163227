# 3D lidar-inertial benchmark: slamnav map (ini/lio-3d.ini) in several sensor configurations on the
# simulated 3D sequences (generated with slamnav simulate when missing), one run.
add_executable(bench_lio3d bench_lio3d.cpp)
target_compile_options(bench_lio3d PRIVATE -Wall -Wextra)
target_link_libraries(bench_lio3d PRIVATE slamnav::eval slamnav::common)
target_compile_definitions(bench_lio3d PRIVATE SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SLAMNAV_EXE="$<TARGET_FILE:slamnav>")
add_dependencies(bench_lio3d slamnav)
