cmake_minimum_required(VERSION 3.25)
project(autoscan VERSION 0.1.0 DESCRIPTION "Testbed for autonomous outdoor LiDAR scanning" LANGUAGES CXX)

include(GNUInstallDirs)
include(cmake/CompileOptions.cmake)
include(cmake/Module.cmake)

option(AUTOSCAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AUTOSCAN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(AUTOSCAN_BUILD_FUZZ "Build the libFuzzer executable (clang; the fuzz preset)" OFF)

find_program(AUTOSCAN_CCACHE ccache)
if(AUTOSCAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${AUTOSCAN_CCACHE}")
endif()

# Libraries are shared so that an installed autoscan::sim carries its private dependencies
# (Bullet, urdfdom, assimp) itself; consumers only see Eigen through the public headers.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Elevation models and height images for heightmap terrains (sim/src/heightmap.cpp).
find_package(GDAL 3 REQUIRED)
# Gazebo worlds for `autoscan world import` (sim/src/sdf_import.cpp).
find_package(sdformat12 REQUIRED)
# The yardstick column of `autoscan bench lidar` (app/src/embree_reference.cpp).
find_package(embree 3 REQUIRED)
# NLopt: the derivative-free optimisers of `autoscan tune`.
find_package(NLopt 2.7 REQUIRED)
# PCD and PLY files (sim/src/pcl_files.cpp) and LiDAR odometry (trial/src/scan_registration.cpp):
# the two files that include PCL.
include(cmake/Pcl.cmake)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

# Where the shipped data (worlds, robots) lives; the CLI resolves default paths against it.
set(AUTOSCAN_SOURCE_DATA_DIR "${PROJECT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(planner)
add_subdirectory(trial)
add_subdirectory(app)
add_subdirectory(fuzz)

if(AUTOSCAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUTOSCAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
