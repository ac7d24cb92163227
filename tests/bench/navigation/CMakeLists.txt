# The navigation benchmark: every scenario in scenarios/ run by MRPT's reactive
# navigator (alone, and following PlannerSimple2D waypoints) through our
# simulator; writes the <!-- navigation --> section of docs/benchmarks.md.
add_executable(bench_navigation bench_navigation.cpp)
target_compile_options(bench_navigation PRIVATE -Wall -Wextra)
target_link_libraries(bench_navigation PRIVATE slamnav::sim slamnav::navigation slamnav::common)
target_compile_definitions(bench_navigation PRIVATE SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
