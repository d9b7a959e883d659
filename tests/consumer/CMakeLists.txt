# A tiny project that uses an installed ompl_ip the way a user's project would.
cmake_minimum_required(VERSION 3.22)
project(ompl_ip_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_ip REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_ip::ompl_ip ompl_ip::ompl_ip_viz)
