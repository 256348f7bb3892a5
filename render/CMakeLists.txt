find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)

autoscan_add_module(render
  src/bitmap_font.cpp
  src/camera.cpp
  src/colormap.cpp
  src/display_cloud.cpp
  src/overlay.cpp
  src/png.cpp
  src/renderer.cpp
  src/video_writer.cpp
)
target_link_libraries(autoscan_render
  PUBLIC autoscan::core Eigen3::Eigen
  PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG PkgConfig::LIBAV)
