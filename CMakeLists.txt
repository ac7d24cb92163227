# slamnav: SLAM and navigation for wheeled robots and cars, built on MRPT 2.5.8.
cmake_minimum_required(VERSION 3.16)
project(slamnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SLAMNAV_BUILD_TESTS "Build the unit and integration tests" ON)
option(SLAMNAV_BUILD_BENCHMARKS "Build the benchmarks (needs Ceres and Google Benchmark)" ON)

# Where real data lives: MRPT's own datasets (package mrpt-common) and the
# read-only shared datasets beside the project root.
set(SLAMNAV_MRPT_DATASETS "/usr/share/mrpt/datasets" CACHE PATH "MRPT datasets folder")
get_filename_component(_shared "${CMAKE_SOURCE_DIR}/../shared/datasets" ABSOLUTE)
set(SLAMNAV_SHARED_DATASETS "${_shared}" CACHE PATH "shared datasets folder")

# ---- Dependencies (Debian 12 packages only) --------------------------------
find_package(Eigen3 REQUIRED NO_MODULE)
foreach(_m config io serialization system poses math obs maps slam nav graphs graphslam opengl hwdrivers topography tfest)
  find_package(mrpt-${_m} REQUIRED)
endforeach()
find_package(Threads REQUIRED)

# ---- Helpers -----------------------------------------------------------------
# slamnav_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# makes target slamnav_<name> (alias slamnav::<name>) with headers in
# libs/<name>/include/slamnav/<name>/.
function(slamnav_add_library name)
  cmake_parse_arguments(A "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(slamnav_${name} STATIC ${A_SOURCES})
  add_library(slamnav::${name} ALIAS slamnav_${name})
  target_include_directories(slamnav_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(slamnav_${name} PUBLIC ${A_PUBLIC_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  target_compile_options(slamnav_${name} PRIVATE -Wall -Wextra)
endfunction()

add_subdirectory(libs)
add_subdirectory(apps)

if(SLAMNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
