slamnav_add_test(unit_imu
  SOURCES test_so3.cpp test_preintegration.cpp test_covariance.cpp test_static_init.cpp test_residual.cpp
          test_params.cpp test_imu_factor.cpp
  DEPS slamnav::imu slamnav::config slamnav::backend
  LABELS unit)
