# Planner/controller benchmark (not a ctest test): writes docs/benchmarks.md.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_executable(bench_planning bench_planning.cpp PlannerBench.cpp DwaBench.cpp OfficeMap.cpp MapExport.cpp)
target_link_libraries(bench_planning PRIVATE slamnav::navigation slamnav::config slamnav::control slamnav::planning mrpt::nav mrpt::maps mrpt::io mrpt::serialization
  opencv_core opencv_imgcodecs)
target_compile_definitions(bench_planning PRIVATE SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SLAMNAV_MRPT_DATASETS="${SLAMNAV_MRPT_DATASETS}")
target_compile_options(bench_planning PRIVATE -Wall -Wextra)
