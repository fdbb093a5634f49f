# Sources of the planning part of actmap_core (listed explicitly).
target_sources(actmap_core PRIVATE
  task/strips_task.cpp
  task/task_builder.cpp
  task/negated_facts.cpp
  pddl/sexpr.cpp
  pddl/pddl_parser.cpp
  pddl/grounder.cpp
  pddl/pddl_source.cpp
  pddl/read_task.cpp
  heuristics/relaxed_exploration.cpp
  heuristics/ff_heuristic.cpp
  heuristics/relaxed_costs.cpp
  heuristics/goal_count_heuristic.cpp
  heuristics/mutexes.cpp
  heuristics/landmark_graph.cpp
  heuristics/landmark_count_heuristic.cpp
  search/search_result.cpp
  search/search_limits.cpp
  search/state_registry.cpp
  search/successor_generator.cpp
  search/alternation_open_list.cpp
  search/lazy_greedy_search.cpp
  search/impossible_operators.cpp
  search/solve.cpp)
