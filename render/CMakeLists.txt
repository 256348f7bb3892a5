find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)

add_library(autoscan_render SHARED
  src/camera.cpp
  src/png.cpp
  src/renderer.cpp
  src/video_writer.cpp
)
add_library(autoscan::render ALIAS autoscan_render)
set_target_properties(autoscan_render PROPERTIES EXPORT_NAME render OUTPUT_NAME autoscan_render
                                                 VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(autoscan_render PUBLIC cxx_std_20)
target_include_directories(autoscan_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(autoscan_render PUBLIC Eigen3::Eigen PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG PkgConfig::LIBAV)
autoscan_set_warnings(autoscan_render)

install(TARGETS autoscan_render EXPORT autoscanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
