# controllers: everything that turns an Observation into a WheelCommand (DESIGN.md).
add_library(gnplab_controllers
  chase_controller.cpp
)
target_link_libraries(gnplab_controllers PUBLIC gnplab_sim PRIVATE gnplab_warnings)
