find_package(GTest REQUIRED)
include(GoogleTest)

set(AUTOSCAN_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference" CACHE PATH
    "Third-party reference inputs (Husky URDF, meshes, worlds) used by the loader tests")

# One GoogleTest executable per test file, discovered into ctest:
# autoscan_add_test(NAME SOURCE [LIBRARY ...]), linked with GoogleTest, autoscan::sim and the
# libraries given.
function(autoscan_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main autoscan::sim ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AUTOSCAN_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUTOSCAN_TEST_REFERENCE_DIR="${AUTOSCAN_REFERENCE_DIR}"
    AUTOSCAN_TEST_BINARY="$<TARGET_FILE:autoscan>")
  autoscan_set_compile_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

autoscan_add_test(sim_mesh_test sim/mesh_test.cpp)
autoscan_add_test(sim_heightfield_test sim/heightfield_test.cpp)
autoscan_add_test(sim_world_spec_test sim/world_spec_test.cpp)
autoscan_add_test(sim_world_test sim/world_test.cpp)
autoscan_add_test(sim_robot_model_test sim/robot_model_test.cpp)
autoscan_add_test(sim_skid_steer_test sim/skid_steer_test.cpp)
autoscan_add_test(sim_vehicle_behaviour_test sim/vehicle_behaviour_test.cpp)
autoscan_add_test(sim_lidar_test sim/lidar_test.cpp)
# The ray caster's internals, against Bullet's own BVH walk.
autoscan_add_test(sim_ray_grid_test sim/ray_grid_test.cpp PkgConfig::BULLET)
target_include_directories(sim_ray_grid_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
autoscan_add_test(sim_ray_convex_test sim/ray_convex_test.cpp PkgConfig::BULLET)
target_include_directories(sim_ray_convex_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
autoscan_add_test(sim_point_cloud_io_test sim/point_cloud_io_test.cpp)
autoscan_add_test(sim_ground_truth_test sim/ground_truth_test.cpp)
autoscan_add_test(render_renderer_test render/renderer_test.cpp autoscan::render)
autoscan_add_test(render_overlay_test render/overlay_test.cpp autoscan::render)
autoscan_add_test(render_display_cloud_test render/display_cloud_test.cpp autoscan::render)
autoscan_add_test(render_video_writer_test render/video_writer_test.cpp autoscan::render PkgConfig::LIBAV)
autoscan_add_test(planner_tour_test planner/tour_test.cpp autoscan::planner)
autoscan_add_test(planner_fractal_test planner/fractal_test.cpp autoscan::planner)
autoscan_add_test(planner_ground_test planner/ground_test.cpp autoscan::planner)
autoscan_add_test(planner_visibility_test planner/visibility_test.cpp autoscan::planner)
autoscan_add_test(planner_guidance_test planner/guidance_test.cpp autoscan::planner)
autoscan_add_test(planner_frontier_test planner/frontier_test.cpp autoscan::planner)
autoscan_add_test(planner_point_index_test planner/point_index_test.cpp autoscan::planner)
autoscan_add_test(planner_geodesic_test planner/geodesic_test.cpp autoscan::planner)
autoscan_add_test(planner_refine_test planner/refine_test.cpp autoscan::planner)
autoscan_add_test(planner_scan_planner_test planner/scan_planner_test.cpp autoscan::planner)
autoscan_add_test(planner_tracker_test planner/tracker_test.cpp autoscan::planner)
autoscan_add_test(core_thread_pool_test core/thread_pool_test.cpp)
autoscan_add_test(app_command_script_test app/command_script_test.cpp autoscan_app)
autoscan_add_test(app_scene_test app/scene_test.cpp autoscan_app)
autoscan_add_test(app_trial_metrics_test app/trial_metrics_test.cpp autoscan_app)
autoscan_add_test(app_trial_test app/trial_test.cpp autoscan_app)
autoscan_add_test(app_map_worker_test app/map_worker_test.cpp autoscan_app)
autoscan_add_test(app_tracking_test app/tracking_test.cpp autoscan::planner)
autoscan_add_test(app_cli_test app/cli_test.cpp nlohmann_json::nlohmann_json autoscan::render)
add_dependencies(app_cli_test autoscan)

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
