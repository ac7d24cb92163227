slamnav_add_test(unit_live
  SOURCES test_clock_guard.cpp test_recorder.cpp test_base_adapter.cpp test_device_config.cpp test_live_source.cpp
          test_status_line.cpp test_goals.cpp test_sim_devices.cpp test_live_localization.cpp
  DEPS slamnav::live slamnav::io slamnav::config slamnav::navigation mrpt::obs mrpt::hwdrivers mrpt::nav
  LABELS unit)
