# The single CLI: main.cpp dispatches to one file per subcommand (cmd_*.cpp),
# each registering itself with SLAMNAV_COMMAND.
file(GLOB _cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(slamnav main.cpp Args.cpp Command.cpp ${_cmd_sources})
target_compile_options(slamnav PRIVATE -Wall -Wextra)
target_link_libraries(slamnav PRIVATE slamnav::common slamnav::config)
foreach(_lib io backend imu odometry odometry3d mapping planning control navigation sim sim3d eval slam slam3d live)
  if(TARGET slamnav::${_lib})
    target_link_libraries(slamnav PRIVATE slamnav::${_lib})
  endif()
endforeach()
