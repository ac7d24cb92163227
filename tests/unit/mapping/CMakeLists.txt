find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(ZLIB REQUIRED)
slamnav_add_test(unit_mapping
  SOURCES test_grid_synthetic.cpp test_grid_real.cpp test_prior_map.cpp test_mrpt_tools.cpp
  DEPS slamnav::mapping slamnav::eval mrpt::maps mrpt::obs mrpt::opengl ${OpenCV_LIBS} ZLIB::ZLIB
  LABELS unit)
target_include_directories(unit_mapping PRIVATE ${OpenCV_INCLUDE_DIRS})
