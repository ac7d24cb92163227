slamnav_add_test(unit_backend
  SOURCES test_factors.cpp test_optimizer.cpp test_batch_paths.cpp test_graph_io.cpp test_incremental.cpp test_incremental_cholesky.cpp test_cli.cpp
  DEPS slamnav::backend slamnav::config LABELS unit)
