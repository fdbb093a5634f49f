# The native core: one static, position-independent library with no Python in it.
add_library(actmap_core STATIC)
add_library(actmap::core ALIAS actmap_core)
set_target_properties(actmap_core PROPERTIES EXPORT_NAME core OUTPUT_NAME actmap_core)

target_sources(actmap_core PRIVATE src/version.cpp src/worker_threads.cpp)
# Each part of the core lists its own sources (explicitly, no GLOB).
add_subdirectory(src/grid)
add_subdirectory(src/actuation)
add_subdirectory(src/planning)
add_subdirectory(src/coverage)
add_subdirectory(src/execution)

target_include_directories(actmap_core
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(actmap_core PUBLIC cxx_std_17)
# OpenCV and yaml-cpp stay behind src/: public headers never include them, so they link
# PRIVATE. Eigen is PUBLIC: occupancy_map.hpp holds the map -> world transform as an
# Eigen::Isometry2d (header-only, so a consumer needs its headers and nothing to link).
target_link_libraries(actmap_core
  PRIVATE opencv_core opencv_imgcodecs ${ACTMAP_YAML_CPP_TARGET}
  PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_definitions(actmap_core PRIVATE ACTMAP_VERSION="${PROJECT_VERSION}")
actmap_warnings(actmap_core)

if(ACTMAP_TOOLS)
  add_executable(actmap-plan tools/actmap_plan.cpp)
  target_link_libraries(actmap-plan PRIVATE actmap::core)
  actmap_warnings(actmap-plan)
endif()

# ---- install: headers, library, CMake package config (embedded C++ use) -------------------
include(CMakePackageConfigHelpers)
install(TARGETS actmap_core EXPORT actmapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/actmap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
install(EXPORT actmapTargets NAMESPACE actmap::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/actmap COMPONENT dev)
configure_package_config_file(cmake/actmapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/actmapConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/actmap)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/actmapConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/actmapConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/actmapConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/actmap COMPONENT dev)
if(ACTMAP_TOOLS)
  install(TARGETS actmap-plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
endif()
