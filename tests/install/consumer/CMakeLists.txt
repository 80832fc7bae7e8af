# A project outside gdch's tree that uses the installed package: find_package(gdch) and the
# gdch::core and gdch::render targets, nothing else.
cmake_minimum_required(VERSION 3.18)
project(gdch_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(gdch 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gdch::core gdch::render)
