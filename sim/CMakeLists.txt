# sim: the world and nothing above it. The only layer that includes Box2D.
add_library(gnplab_sim
  box2d_world.cpp
  calibration.cpp
  environment.cpp
  kinematic_world.cpp
  message_text.cpp
  metrics.cpp
  physics_guard.cpp
  sensors.cpp
  trace.cpp
  trace_deviation.cpp
  world.cpp
  world_factory.cpp
)
gnplab_layer(gnplab_sim sim)
target_link_libraries(gnplab_sim PUBLIC Eigen3::Eigen PRIVATE box2d::box2d)
