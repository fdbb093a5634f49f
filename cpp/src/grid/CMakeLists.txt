# Sources of the grid part of actmap_core (listed explicitly).
target_sources(actmap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/occupancy_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image_header.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image_occupancy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ros_yaml.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/map_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/moving_ai_map.cpp)
