# The closed loop: a trial spec in, a typed result out; the supervisor's rules; the planner and
# tracker interfaces with their registries; the trial folder; scripted drives and path tracking;
# the drawing of simulator state. The one place that wires sim, planner and render together.
autoscan_add_module(trial
  src/budget.cpp
  src/course.cpp
  src/drive.cpp
  src/experiment.cpp
  src/file_hash.cpp
  src/known_area.cpp
  src/localization.cpp
  src/scan_registration.cpp
  src/map_worker.cpp
  src/metrics.cpp
  src/paper_planner.cpp
  src/plan_files.cpp
  src/pure_pursuit_tracker.cpp
  src/stanley_tracker.cpp
  src/suite_compare.cpp
  src/recorder.cpp
  src/registry.cpp
  src/resolved_params.cpp
  src/scene.cpp
  src/snapshot.cpp
  src/spawn.cpp
  src/supervisor.cpp
  src/timeline.cpp
  src/tracker_settings.cpp
  src/tracking.cpp
  src/tune_folder.cpp
  src/tuning.cpp
  src/trial.cpp
  src/trial_folder.cpp
)
target_link_libraries(autoscan_trial
  PUBLIC autoscan::core autoscan::sim autoscan::planner autoscan::render
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::LIBAV Threads::Threads autoscan_pcl_registration
          NLopt::nlopt
          yaml-cpp)
# PCL's registration templates are instantiated here, and GCC 12 warns inside them (Eigen's SVD,
# an SSE load) at -O3; our own code keeps every warning.
set_source_files_properties(src/scan_registration.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-array-bounds")
