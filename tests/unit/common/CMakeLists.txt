slamnav_add_test(unit_common SOURCES test_pose2.cpp test_atomic_file.cpp test_progress.cpp DEPS slamnav::common LABELS unit)
