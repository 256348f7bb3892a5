cmake_minimum_required(VERSION 3.25)
project(autoscan_consumer LANGUAGES CXX)
find_package(autoscan REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE autoscan::core autoscan::sim autoscan::planner
                                       autoscan::render autoscan::trial)
