# render: OSMesa off-screen pictures of traces and plots, PNG via libpng.
# It reads a Trace or a series; it never touches a world.
add_library(gnplab_render
  canvas.cpp
  font.cpp
  graph_image.cpp
  heat_map.cpp
  offscreen_context.cpp
  plot.cpp
  png.cpp
  replay_page.cpp
  svg.cpp
  trace_image.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp
)
# The replay page's template, script and styles, compiled in (the page is one self-contained file).
set(GNPLAB_REPLAY_ASSETS page.html replay.js replay.css)
list(TRANSFORM GNPLAB_REPLAY_ASSETS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/replay/)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp -DNAMESPACE=gnplab::replay_assets
          "-DENTRIES=kPageHtml=${CMAKE_CURRENT_SOURCE_DIR}/replay/page.html|kScript=${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.js|kStyle=${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.css"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${GNPLAB_REPLAY_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the replay page's assets"
  VERBATIM)
gnplab_layer(gnplab_render render)
target_link_libraries(gnplab_render PUBLIC gnplab_sim PRIVATE PkgConfig::OSMESA PkgConfig::GVC PkgConfig::FREETYPE PkgConfig::FONTCONFIG PNG::PNG $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
