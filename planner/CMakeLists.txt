# The scanning planner and tracker: pure geometry on point clouds and poses. No Bullet, no GL and
# nothing from sim/, so it runs on a real robot's scans unchanged.
autoscan_add_module(planner
  src/tour.cpp
)
target_link_libraries(autoscan_planner PUBLIC Eigen3::Eigen)
