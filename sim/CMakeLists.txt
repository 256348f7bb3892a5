add_library(autoscan_sim SHARED
  src/atomic_file.cpp
  src/heightfield.cpp
  src/lidar.cpp
  src/lidar_spec.cpp
  src/ray_caster.cpp
  src/thread_pool.cpp
  src/mesh.cpp
  src/point_cloud_io.cpp
  src/pose.cpp
  src/robot_model.cpp
  src/simulation.cpp
  src/vehicle.cpp
  src/vehicle_build.cpp
  src/world.cpp
  src/world_spec.cpp
  src/yaml_fields.cpp
)
add_library(autoscan::sim ALIAS autoscan_sim)
set_target_properties(autoscan_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME autoscan_sim
                                              VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(autoscan_sim PUBLIC cxx_std_20)
target_include_directories(autoscan_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(autoscan_sim
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM PkgConfig::TINYXML yaml-cpp assimp::assimp Threads::Threads)
target_compile_definitions(autoscan_sim PRIVATE
  AUTOSCAN_SOURCE_DATA_DIR="${AUTOSCAN_SOURCE_DATA_DIR}"
  AUTOSCAN_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/autoscan")
autoscan_set_warnings(autoscan_sim)

install(TARGETS autoscan_sim EXPORT autoscanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
