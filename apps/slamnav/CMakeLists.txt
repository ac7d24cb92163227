# The CLI: main.cpp dispatches to one file per subcommand (cmd_*.cpp), each
# registering itself with SLAMNAV_COMMAND.
#
# Two executables. The commands that need MRPT's hardware-driver library
# (mrpt-hwdrivers pulls in ~330 shared libraries: the dynamic loader then
# costs ~0.1 s CPU at every start) are built into bin/slamnav-hw; bin/slamnav
# has every other command and forwards `live` and `simulate` there (exec, same
# process id, so signals and exit codes are the command's own).
set(_driver_cmds ${CMAKE_CURRENT_SOURCE_DIR}/cmd_live.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_simulate.cpp)
file(GLOB _cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(REMOVE_ITEM _cmd_sources ${_driver_cmds})

add_executable(slamnav main.cpp Args.cpp Command.cpp ${_cmd_sources})
add_executable(slamnav-hw main.cpp Args.cpp Command.cpp ${_driver_cmds})
add_dependencies(slamnav slamnav-hw)
foreach(_exe slamnav slamnav-hw)
  target_compile_options(${_exe} PRIVATE -Wall -Wextra)
  target_link_libraries(${_exe} PRIVATE slamnav::common slamnav::config)
endforeach()
foreach(_lib io backend imu odometry odometry3d mapping planning control navigation sim eval slam slam3d)
  if(TARGET slamnav::${_lib})
    target_link_libraries(slamnav PRIVATE slamnav::${_lib})
  endif()
endforeach()
# live brings its own dependencies (slam, slam3d, navigation, sim, eval, io).
target_link_libraries(slamnav-hw PRIVATE slamnav::live slamnav::sim3d)
