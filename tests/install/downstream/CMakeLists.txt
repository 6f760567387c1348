# A downstream project that uses an installed discern through its CMake package.
cmake_minimum_required(VERSION 3.25)
project(discern_downstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(discern 0.1 REQUIRED COMPONENTS core lp)

add_executable(downstream_lp main.cpp)
target_link_libraries(downstream_lp PRIVATE discern::lp)
