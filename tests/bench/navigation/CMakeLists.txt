# The navigation benchmark: every scenario in scenarios/ run by MRPT's reactive
# navigator (alone, and following PlannerSimple2D waypoints) through our
# simulator; writes the <!-- navigation --> section of docs/benchmarks.md.
add_executable(bench_navigation bench_navigation.cpp)
target_compile_options(bench_navigation PRIVATE -Wall -Wextra)
target_link_libraries(bench_navigation PRIVATE slamnav::sim slamnav::navigation slamnav::common)
target_compile_definitions(bench_navigation PRIVATE SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Global relocalization: one candidate per tile vs the shipped multi-candidate
# search on the same scans; writes the <!-- relocalization --> section.
add_executable(bench_relocalization bench_relocalization.cpp)
target_compile_options(bench_relocalization PRIVATE -Wall -Wextra)
target_link_libraries(bench_relocalization PRIVATE slamnav::sim slamnav::navigation slamnav::odometry slamnav::common
                      mrpt::maps mrpt::obs)
target_compile_definitions(bench_relocalization PRIVATE SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
