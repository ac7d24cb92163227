# One library per concept; dependencies point one way: io/config -> common.
add_subdirectory(common)
add_subdirectory(config)
foreach(_lib io backend imu odometry odometry3d mapping planning control navigation sim sim3d eval slam slam3d live)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_lib}/CMakeLists.txt)
    add_subdirectory(${_lib})
  endif()
endforeach()
