# Tests of the actuation part.
actmap_add_test(test_actuation morphology_test.cpp actuation_map_test.cpp waypoint_grid_test.cpp
                argument_range_test.cpp area_masks_test.cpp
  line_of_sight_test.cpp robot_model_test.cpp stop_test.cpp)
