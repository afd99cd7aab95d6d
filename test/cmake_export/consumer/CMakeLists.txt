# An outside project that uses baseplan only through find_package (test/cmake_export).
cmake_minimum_required(VERSION 3.20)
project(baseplan_consumer C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(baseplan REQUIRED)
add_executable(baseplan_consumer main.cpp)
target_link_libraries(baseplan_consumer PRIVATE baseplan::pipeline baseplan::perception)
