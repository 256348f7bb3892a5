find_package(GTest REQUIRED)
include(GoogleTest)

set(AUTOSCAN_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference" CACHE PATH
    "Third-party reference inputs (Husky URDF, meshes, worlds); their tests skip without them")

# One GoogleTest executable per module, linked with that module alone (and GoogleTest), so that a
# test cannot lean on a dependency its module does not have:
# autoscan_add_test_suite(NAME SOURCES file... LIBRARIES lib...), discovered into ctest.
function(autoscan_add_test_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBRARIES")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${arg_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AUTOSCAN_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUTOSCAN_TEST_REFERENCE_DIR="${AUTOSCAN_REFERENCE_DIR}")
  autoscan_set_compile_options(${name})
  # The tests' own code only drives the libraries, which keep the preset's optimisation: at -O1
  # it compiles in two thirds of the time. GoogleTest and Eigen are parsed once per executable.
  target_compile_options(${name} PRIVATE -O1)
  autoscan_precompile(${name} <gtest/gtest.h> <Eigen/Geometry> <string> <vector> <filesystem>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

autoscan_add_test_suite(core_tests
  SOURCES core/atomic_file_test.cpp core/params_test.cpp core/paths_test.cpp
          core/statistics_test.cpp core/thread_pool_test.cpp core/voxel_key_test.cpp
  LIBRARIES autoscan::core)

# The ray caster's internals are tested against Bullet's own BVH walk: sim/src and Bullet too.
autoscan_add_test_suite(sim_tests
  SOURCES sim/ground_truth_test.cpp sim/heightfield_test.cpp sim/heightmap_test.cpp
          sim/lidar_test.cpp sim/mesh_test.cpp
          sim/point_cloud_io_test.cpp
  sim/field_cloud_test.cpp sim/ray_cells_test.cpp sim/ray_convex_test.cpp sim/ray_grid_test.cpp
          sim/robot_model_test.cpp sim/skid_steer_test.cpp sim/triangle_bvh_test.cpp sim/tyre_contact_test.cpp
          sim/vehicle_behaviour_test.cpp
          sim/world_import_test.cpp sim/world_spec_test.cpp sim/world_test.cpp
  LIBRARIES autoscan::sim PkgConfig::BULLET GDAL::GDAL)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)

autoscan_add_test_suite(planner_tests
  SOURCES planner/fractal_test.cpp planner/frontier_test.cpp planner/geodesic_test.cpp
          planner/ground_test.cpp planner/guidance_test.cpp planner/horizontal_test.cpp
          planner/point_index_test.cpp
          planner/refine_test.cpp planner/scan_planner_test.cpp planner/split_cells_test.cpp
          planner/steps_test.cpp planner/support_grid_test.cpp planner/tour_test.cpp
          planner/baselines_test.cpp planner/fermat_spiral_test.cpp
          planner/stanley_test.cpp planner/tracker_test.cpp planner/visibility_test.cpp
  LIBRARIES autoscan::planner)
# The support grid and the horizontal radius test are private to planner/: planner/src too.
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

autoscan_add_test_suite(render_tests
  SOURCES render/display_cloud_test.cpp render/overlay_test.cpp render/renderer_test.cpp
          render/video_writer_test.cpp
  LIBRARIES autoscan::render PkgConfig::LIBAV)

# The map worker is private to trial/: trial/src too.
autoscan_add_test_suite(trial_tests
  SOURCES trial/course_test.cpp trial/map_worker_test.cpp trial/metrics_test.cpp
          trial/registry_test.cpp trial/scene_test.cpp trial/snapshot_test.cpp trial/spawn_test.cpp
          trial/supervisor_test.cpp trial/baselines_trial_test.cpp
          trial/tracking_test.cpp trial/trial_test.cpp trial/localization_test.cpp
          trial/scan_registration_test.cpp trial/experiment_test.cpp trial/tuning_test.cpp
          trial/suite_compare_test.cpp
  LIBRARIES autoscan::trial nlohmann_json::nlohmann_json)
target_include_directories(trial_tests PRIVATE ${PROJECT_SOURCE_DIR}/trial/src)

# The fuzz corpora through the fuzz targets' parsers (fuzz/fuzz_targets.cpp).
autoscan_add_test_suite(fuzz_tests
  SOURCES fuzz/replay_test.cpp
  LIBRARIES autoscan_fuzz_targets)

# The command line, through the program itself.
autoscan_add_test_suite(cli_tests
  SOURCES app/cli_test.cpp app/bench_compare_cli_test.cpp app/experiment_cli_test.cpp
          app/experiment_slurm_test.cpp
          app/signals_test.cpp app/soak_cli_test.cpp
  LIBRARIES autoscan::trial nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE AUTOSCAN_TEST_BINARY="$<TARGET_FILE:autoscan>")
add_dependencies(cli_tests autoscan)

# Installs into a scratch prefix and builds a tiny find_package(autoscan) consumer against it.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
