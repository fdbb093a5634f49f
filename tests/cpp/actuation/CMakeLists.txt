# Tests of the actuation part: actmap_add_test(test_actuation <sources>)
