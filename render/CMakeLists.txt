pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

add_library(moonpool_render
  camera.cpp
  gl_context.cpp
  gl_functions.cpp
  image.cpp
  gnuplot.cpp
  plots.cpp
  renderer.cpp
  report.cpp
  report_overview.cpp
  shaders.cpp
  text.cpp
  run_video.cpp
  shapes.cpp
  video_writer.cpp)
target_link_libraries(moonpool_render PUBLIC moonpool_engine moonpool_hydro PRIVATE nlohmann_json::nlohmann_json PkgConfig::OSMESA PkgConfig::EGL PkgConfig::FREETYPE PkgConfig::PNG)
moonpool_warnings(moonpool_render)
