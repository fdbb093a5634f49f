# Tests of the planning part: reader errors, grounding counts, heuristics, search and limits.
actmap_add_test(test_planning
  pddl_reader_test.cpp
  grounder_test.cpp
  task_builder_test.cpp
  relaxed_costs_test.cpp
  ff_heuristic_test.cpp
  landmark_test.cpp
  landmark_orderings_test.cpp
  mutexes_test.cpp
  search_test.cpp
  negated_facts_test.cpp
  hostile_input_test.cpp
  stop_test.cpp
  impossible_operators_test.cpp)
