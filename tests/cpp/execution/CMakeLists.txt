# Tests of the execution part.
actmap_add_test(test_execution schedule_planner_test.cpp)
