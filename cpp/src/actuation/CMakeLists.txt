# Sources of the actuation part of actmap_core (listed explicitly).
target_sources(actmap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/robot_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/morphology.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/line_of_sight.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/quadrant_min_filter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/actuation_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/known_masks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/waypoint_grid.cpp)
