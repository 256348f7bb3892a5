autoscan_add_module(sim
  src/data_dir.cpp
  src/field_cloud.cpp
  src/heightfield.cpp
  src/heightmap.cpp
  src/import_classes.cpp
  src/husky_meshes.cpp
  src/lidar.cpp
  src/lidar_spec.cpp
  src/mesh.cpp
  src/ground_truth.cpp
  src/surface_distance.cpp
  src/pcd_header.cpp
  src/ply_header.cpp
  src/pcl_files.cpp
  src/point_cloud_io.cpp
  src/ray_caster.cpp
  src/ray_convex.cpp
  src/ray_cells.cpp
  src/ray_grid.cpp
  src/ray_tiles.cpp
  src/ray_triangles.cpp
  src/triangle_bvh.cpp
  src/resource_uri.cpp
  src/robot_model.cpp
  src/sample_meshes.cpp
  src/sdf_import.cpp
  src/simulation.cpp
  src/tyre_contact.cpp
  src/vehicle.cpp
  src/vehicle_build.cpp
  src/world.cpp
  src/world_spec.cpp
  src/world_writer.cpp
  src/yaml_fields.cpp
)
target_link_libraries(autoscan_sim
  PUBLIC autoscan::core Eigen3::Eigen
  PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM PkgConfig::TINYXML yaml-cpp assimp::assimp GDAL::GDAL sdformat12::sdformat12 Threads::Threads
          autoscan_pcl_io)
# The data folder is found from the library's own place (sim/src/data_dir.cpp): the installed
# share folder beside its lib folder, or the source tree for a library still in the build tree.
file(RELATIVE_PATH AUTOSCAN_LIB_TO_DATA_DIR "${CMAKE_INSTALL_FULL_LIBDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/autoscan")
target_compile_definitions(autoscan_sim PRIVATE
  AUTOSCAN_SOURCE_DATA_DIR="${AUTOSCAN_SOURCE_DATA_DIR}"
  AUTOSCAN_BUILD_DIR="${PROJECT_BINARY_DIR}"
  AUTOSCAN_LIB_TO_DATA_DIR="${AUTOSCAN_LIB_TO_DATA_DIR}")
target_link_libraries(autoscan_sim PRIVATE ${CMAKE_DL_LIBS})
