# Sources of the coverage part of actmap_core: passes over one robot's waypoint graph that know
# neither the geometry nor the planner (listed explicitly).
target_sources(actmap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/tour_improvement.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/makespan_routing.cpp)
