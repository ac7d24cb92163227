slamnav_add_test(unit_planning
  SOURCES test_costmap.cpp test_dynamic_layer.cpp test_astar.cpp test_smoother.cpp test_params.cpp
          test_grid_distance_field.cpp
  DEPS slamnav::planning slamnav::config mrpt::maps
  LABELS unit)
