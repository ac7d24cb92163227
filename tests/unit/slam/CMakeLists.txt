slamnav_add_test(unit_slam SOURCES test_trajectory_assembler.cpp test_loop_candidates.cpp test_scan_refinement.cpp test_submap.cpp test_loop_projection.cpp DEPS slamnav::slam LABELS unit)
