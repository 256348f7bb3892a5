# What every module shares: errors, the thread pool, poses and angles, atomic files, did-you-mean,
# voxel keys, statistics and the parameter tables. Depends on Eigen only.
autoscan_add_module(core
  src/atomic_file.cpp
  src/did_you_mean.cpp
  src/params.cpp
  src/paths.cpp
  src/pose.cpp
  src/thread_pool.cpp
  src/version.cpp
)
target_link_libraries(autoscan_core PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)
target_compile_definitions(autoscan_core PRIVATE AUTOSCAN_VERSION="${PROJECT_VERSION}")
