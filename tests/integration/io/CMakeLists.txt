slamnav_add_test(integration_io
  SOURCES test_real_logs.cpp test_truncated.cpp test_convert.cpp test_cli.cpp test_carmen_convention.cpp
  DEPS slamnav::io slamnav::config mrpt::obs mrpt::maps mrpt::poses
  LABELS integration)
