# The pybind11 module actmap._core: conversion only, no logic; links the core, compiles none of it.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_core MODULE
  module.cpp
  bind_grid.cpp
  bind_actuation.cpp
  bind_planning.cpp
  bind_coverage.cpp
  bind_execution.cpp)
target_link_libraries(_core PRIVATE actmap::core)
actmap_warnings(_core)

install(TARGETS _core LIBRARY DESTINATION actmap COMPONENT python)
if(ACTMAP_TOOLS AND DEFINED SKBUILD_SCRIPTS_DIR)
  # The wheel carries the C++ planner as the `actmap-plan` command itself: scikit-build-core
  # puts what is installed into SKBUILD_SCRIPTS_DIR into the environment's bin/ (Scripts\ on
  # Windows), so the command starts without a Python interpreter in front of it.
  install(TARGETS actmap-plan RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR} COMPONENT python)
endif()

# Domains, scenarios and maps travel with the package (actmap/data), found at run time.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION actmap/data COMPONENT python)
