cmake_minimum_required(VERSION 3.20)
# The version is written once, in pyproject.toml: scikit-build-core passes it in as
# SKBUILD_PROJECT_VERSION, and a plain CMake build reads it from the file.
if(DEFINED SKBUILD_PROJECT_VERSION)
  set(actmap_version "${SKBUILD_PROJECT_VERSION}")
else()
  file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" actmap_version
       REGEX "^version = \"[0-9]+\\.[0-9]+\\.[0-9]+\"$" LIMIT_COUNT 1)
  string(REGEX REPLACE "^version = \"([^\"]+)\"$" "\\1" actmap_version "${actmap_version}")
endif()
project(actmap VERSION ${actmap_version} LANGUAGES CXX)

# Options: the C++ core always builds; Python bindings, tests and tools are optional so that
# an embedded C++ user can build just the library (cmake -DACTMAP_PYTHON=OFF).
option(ACTMAP_PYTHON "Build the pybind11 module actmap._core" ON)
option(ACTMAP_TESTS "Build the GoogleTest suite (ctest)" ON)
option(ACTMAP_TOOLS "Build the command-line tools (actmap-plan)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)

# Compiler warnings, written once: every target of the project calls this.
function(actmap_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4)
  endif()
endfunction()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
# ROS map yaml files are read with yaml-cpp, as map_server reads them. 0.8 names its target
# yaml-cpp::yaml-cpp, 0.7 (Debian 12) plain yaml-cpp.
find_package(yaml-cpp REQUIRED)
if(TARGET yaml-cpp::yaml-cpp)
  set(ACTMAP_YAML_CPP_TARGET yaml-cpp::yaml-cpp)
else()
  set(ACTMAP_YAML_CPP_TARGET yaml-cpp)
endif()

add_subdirectory(cpp)

if(ACTMAP_PYTHON)
  add_subdirectory(bindings)
endif()

if(ACTMAP_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests/cpp)
endif()
