# render: OSMesa off-screen pictures of traces and plots (DESIGN.md).
add_library(gnplab_render INTERFACE)
target_link_libraries(gnplab_render INTERFACE gnplab_sim)
