# renderer: one drawing interface (canvas.h) with three backends (OSMesa raster,
# SVG, Cairo PDF), camera geometry in camera/ (the world-to-view mapping of a top
# view or a photo, the homography and its fit from point pairs), charts, PNG and
# video sinks. Knows no model and no LibTorch.
find_file(MODESCOPE_FONT DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED)
modescope_add_library(modescope_renderer
  gl_context.cpp
  canvas.cpp
  raster_canvas.cpp
  svg_canvas.cpp
  pdf_canvas.cpp
  font_metrics.cpp
  figure_file.cpp
  camera/homography.cpp
  camera/homography_fit.cpp
  camera/camera.cpp
  chart.cpp
  image_sink.cpp
  video_sink.cpp
)
target_link_libraries(modescope_renderer PUBLIC modescope_base Eigen3::Eigen ${OpenCV_LIBS} PRIVATE PkgConfig::OSMESA PkgConfig::FREETYPE PkgConfig::CAIRO)
target_compile_definitions(modescope_renderer PRIVATE GL_GLEXT_PROTOTYPES MODESCOPE_FONT_PATH="${MODESCOPE_FONT}")
# Its Impl holds types of its own anonymous namespace, which a unity batch would make a header's
# (gcc's -Wsubobject-linkage): built on its own.
set_source_files_properties(raster_canvas.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
