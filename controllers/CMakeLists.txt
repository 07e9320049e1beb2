# controllers: everything that turns an Observation into a WheelCommand.
add_library(gnplab_controllers
  chase_controller.cpp
  fuzzy/fll_export.cpp
  fuzzy/fuzzy_system.cpp
  fuzzy/linguistic_variable.cpp
  fuzzy/membership.cpp
  fuzzy_controller.cpp
  fuzzy_rl_controller.cpp
  gnp/dot.cpp
  gnp/gnp_controller.cpp
  gnp/individual.cpp
  gnp/node_library.cpp
  rl/eligibility_traces.cpp
  rl/fuzzy_state_space.cpp
  rl/policy.cpp
  rl/td_learner.cpp
)
gnplab_layer(gnplab_controllers controllers)
target_link_libraries(gnplab_controllers PUBLIC gnplab_sim)
