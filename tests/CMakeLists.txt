# Tests: unit/<lib>/ (one binary per library), integration/ (pipelines on real
# data), config/ (every shipped INI loads). Benchmarks live in bench/ and are
# not part of ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# slamnav_add_test(<name> SOURCES ... DEPS ... [LABELS ...])
function(slamnav_add_test name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES} ${CMAKE_SOURCE_DIR}/tests/TestMain.cpp)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    SLAMNAV_MRPT_DATASETS="${SLAMNAV_MRPT_DATASETS}"
    SLAMNAV_SHARED_DATASETS="${SLAMNAV_SHARED_DATASETS}"
    SLAMNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SLAMNAV_EXE="$<TARGET_FILE:slamnav>")
  add_dependencies(${name} slamnav)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${A_LABELS}" TIMEOUT 900)
endfunction()

# Every area owns its folders: unit/<lib>/, integration/<area>/, bench/<area>/.
set(_globs ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/integration/*
           ${CMAKE_CURRENT_SOURCE_DIR}/config)
if(SLAMNAV_BUILD_BENCHMARKS)
  list(APPEND _globs ${CMAKE_CURRENT_SOURCE_DIR}/bench/*)
endif()
file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${_globs})
foreach(_d ${_test_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
