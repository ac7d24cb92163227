# Graph-SLAM back end: factor graph, robust kernels, sparse LM/GN, incremental
# updates, initialisation, marginals, g2o/TORO files. Pure Eigen; CHOLMOD
# (libsuitesparse-dev) is used when found.
file(GLOB _backend_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slamnav_add_library(backend
  SOURCES ${_backend_sources}
  PUBLIC_DEPS slamnav::common slamnav::config Eigen3::Eigen
  PRIVATE_DEPS mrpt::io)

find_path(SLAMNAV_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(SLAMNAV_CHOLMOD_LIBRARY cholmod)
if(SLAMNAV_CHOLMOD_INCLUDE_DIR AND SLAMNAV_CHOLMOD_LIBRARY)
  target_include_directories(slamnav_backend PRIVATE ${SLAMNAV_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(slamnav_backend PRIVATE ${SLAMNAV_CHOLMOD_LIBRARY})
  target_compile_definitions(slamnav_backend PRIVATE SLAMNAV_HAVE_CHOLMOD)
  message(STATUS "backend: CHOLMOD found (${SLAMNAV_CHOLMOD_LIBRARY})")
else()
  message(STATUS "backend: CHOLMOD not found, Eigen simplicial LDLT only")
endif()

# CAMD (SuiteSparse) orders the re-eliminated part of the incremental factor with
# the newest variables last; without it Eigen's AMD followed by a stable partition.
find_library(SLAMNAV_CAMD_LIBRARY camd)
if(SLAMNAV_CHOLMOD_INCLUDE_DIR AND SLAMNAV_CAMD_LIBRARY)
  target_link_libraries(slamnav_backend PRIVATE ${SLAMNAV_CAMD_LIBRARY})
  target_compile_definitions(slamnav_backend PRIVATE SLAMNAV_HAVE_CAMD)
endif()
