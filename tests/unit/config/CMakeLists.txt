slamnav_add_test(unit_config SOURCES test_loader.cpp test_ini_file.cpp DEPS slamnav::config LABELS unit)
