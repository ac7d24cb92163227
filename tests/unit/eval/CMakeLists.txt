find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(ZLIB REQUIRED)
slamnav_add_test(unit_eval
  SOURCES test_trajectory.cpp test_ate.cpp test_rpe.cpp test_relations.cpp test_real_data.cpp test_cli.cpp
  DEPS slamnav::eval ${OpenCV_LIBS} ZLIB::ZLIB
  LABELS unit)
target_include_directories(unit_eval PRIVATE ${OpenCV_INCLUDE_DIRS})
