# render: OSMesa off-screen pictures of traces and plots, PNG via libpng.
# It reads a Trace or a series; it never touches a world.
add_library(gnplab_render
  canvas.cpp
  contact_sheet.cpp
  graph_image.cpp
  heat_map.cpp
  offscreen_context.cpp
  plot.cpp
  png.cpp
  trace_image.cpp
)
gnplab_layer(gnplab_render render)
target_link_libraries(gnplab_render PUBLIC gnplab_sim PRIVATE PkgConfig::OSMESA PkgConfig::GVC PNG::PNG)
target_include_directories(gnplab_render SYSTEM PRIVATE ${STB_INCLUDE_DIR})
