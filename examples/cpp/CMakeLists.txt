# A tiny C++ program that uses an installed actmap through find_package only (embedded use).
cmake_minimum_required(VERSION 3.20)
project(actmap_consumer LANGUAGES CXX)
find_package(actmap 0.1 REQUIRED)
add_executable(actmap_consumer main.cpp)
target_link_libraries(actmap_consumer PRIVATE actmap::core)
