# Tests of the planning part: actmap_add_test(test_planning <sources>)
