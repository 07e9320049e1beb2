# tools: the gnplab command, scenario loading and outputs; the only layer that knows every other.
add_library(gnplab_tools
  gnplab/atomic_file.cpp
  gnplab/config_node.cpp
  gnplab/fuzzy_config.cpp
  gnplab/pictures.cpp
  gnplab/q_table_file.cpp
  gnplab/run_scenario.cpp
  gnplab/scenario.cpp
  gnplab/sweep.cpp
)
target_link_libraries(gnplab_tools PUBLIC gnplab_evolution gnplab_render gnplab_controllers gnplab_sim yaml-cpp OpenMP::OpenMP_CXX
                                   PRIVATE gnplab_warnings)

add_executable(gnplab gnplab/main.cpp)
target_link_libraries(gnplab PRIVATE gnplab_tools gnplab_warnings)
