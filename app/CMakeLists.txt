# Command logic lives in a static library so that tests can call it directly.
add_library(autoscan_app STATIC
  src/bench_command.cpp
  src/bench_lidar_command.cpp
  src/bench_planner_command.cpp
  src/bench_render_command.cpp
  src/scan_command.cpp
  src/cloud_command.cpp
  src/cloud_files.cpp
  src/command_script.cpp
  src/drive_command.cpp
  src/husky_meshes.cpp
  src/mesh_command.cpp
  src/plan_files.cpp
  src/render_command.cpp
  src/scene_builder.cpp
  src/track_command.cpp
  src/map_worker.cpp
  src/trial.cpp
  src/trial_budget.cpp
  src/trial_log.cpp
  src/trial_metrics.cpp
  src/trial_outputs.cpp
  src/trial_params.cpp
  src/trial_setup.cpp
  src/bench_trials_command.cpp
  src/trial_recorder.cpp
  src/version.cpp
  src/world_check_command.cpp
)
target_include_directories(autoscan_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(autoscan_app PUBLIC autoscan::sim autoscan::render autoscan::planner nlohmann_json::nlohmann_json)
target_compile_definitions(autoscan_app PRIVATE AUTOSCAN_VERSION="${PROJECT_VERSION}")
autoscan_set_compile_options(autoscan_app)

add_executable(autoscan src/main.cpp src/run_cli.cpp)
target_link_libraries(autoscan PRIVATE autoscan_app CLI11::CLI11)
autoscan_set_compile_options(autoscan)
install(TARGETS autoscan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
