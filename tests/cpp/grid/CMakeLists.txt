# Tests of the grid part.
actmap_add_test(test_grid occupancy_map_test.cpp map_loader_test.cpp hostile_input_test.cpp)
