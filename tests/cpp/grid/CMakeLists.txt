# Tests of the grid part: actmap_add_test(test_grid <sources>)
