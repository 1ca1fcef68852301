# renderer: OSMesa context, 2D primitives and text, charts, PNG and video sinks.
# Knows no model and no LibTorch.
modescope_add_library(modescope_renderer
  image_sink.cpp
)
target_link_libraries(modescope_renderer PUBLIC ${OpenCV_LIBS} PRIVATE PkgConfig::OSMESA PkgConfig::FREETYPE)
target_compile_definitions(modescope_renderer PRIVATE GL_GLEXT_PROTOTYPES)
