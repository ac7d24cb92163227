slamnav_add_test(unit_slam SOURCES test_trajectory_assembler.cpp DEPS slamnav::slam LABELS unit)
