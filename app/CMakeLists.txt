# The autoscan command line: one file per subcommand. Everything another program could want lives
# in the libraries (trial/, sim/, planner/, render/, core/).
add_executable(autoscan
  src/main.cpp
  src/interrupts.cpp
  src/cli_args.cpp
  src/flags.cpp
  src/run_command.cpp
  src/drive_command.cpp
  src/track_command.cpp
  src/tune_command.cpp
  src/report_script.cpp
  src/world_command.cpp
  src/world_import_command.cpp
  src/scan_command.cpp
  src/cloud_command.cpp
  src/render_command.cpp
  src/params_command.cpp
  src/calibrate_command.cpp
  src/mesh_command.cpp
  src/bench_command.cpp
  src/bench_compare_command.cpp
  src/bench_physics_command.cpp
  src/bench_planner_command.cpp
  src/bench_trials_command.cpp
  src/bench_soak_command.cpp
  src/process_memory.cpp
  src/experiment_command.cpp
  src/experiment_folder.cpp
  src/experiment_slurm.cpp
  src/subprocess.cpp
  src/trial_workers.cpp
  src/bench_lidar_command.cpp
  src/bench_lidar_scenes.cpp
  src/embree_reference.cpp
  src/bench_render_command.cpp
)
# Embree is bench lidar's yardstick only (embree_reference.h); the simulator casts through Bullet.
target_link_libraries(autoscan PRIVATE autoscan::trial autoscan::sim CLI11::CLI11
                                       nlohmann_json::nlohmann_json Threads::Threads embree)
autoscan_set_compile_options(autoscan)
# The command line's own code parses flags and calls the libraries, which keep the preset's
# optimisation; at -O1 its CLI11 code compiles in a fraction of the time.
target_compile_options(autoscan PRIVATE -O1)
install(TARGETS autoscan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
