# The scanning planner and tracker: pure geometry on point clouds and poses. No Bullet, no GL and
# nothing from sim/, so it runs on a real robot's scans unchanged.
autoscan_add_module(planner
  src/clearance_map.cpp
  src/closed_polyline.cpp
  src/fermat_spiral.cpp
  src/fractal.cpp
  src/frontier.cpp
  src/geodesic.cpp
  src/ground.cpp
  src/guidance.cpp
  src/next_best_view.cpp
  src/octree_frontier.cpp
  src/offset_contours.cpp
  src/point_index.cpp
  src/refine.cpp
  src/route_legs.cpp
  src/scan_planner.cpp
  src/scan_map.cpp
  src/steps.cpp
  src/tour.cpp
  src/stanley.cpp
  src/tracker.cpp
  src/visibility.cpp
  src/visibility_depth.cpp
  src/visibility_ghpr.cpp
  src/visibility_rays.cpp
  src/param_tables.cpp
)
# nanoflann (header-only kd-tree) stays private: it does not appear in the public headers.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
target_include_directories(autoscan_planner PRIVATE ${NANOFLANN_INCLUDE_DIR})
find_package(Qhull REQUIRED)
# OctoMap (Debian liboctomap-dev), the octree of the frontier explorer, also stays private.
find_package(octomap 1.9 REQUIRED)
# Clipper (Debian libpolyclipping-dev), the Fermat spiral's polygon offsets, also stays private.
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
target_link_libraries(autoscan_planner PUBLIC autoscan::core Eigen3::Eigen
                      PRIVATE Qhull::qhull_r ${OCTOMAP_LIBRARIES} PkgConfig::POLYCLIPPING)
target_include_directories(autoscan_planner SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
