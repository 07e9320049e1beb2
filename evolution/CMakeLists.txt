# evolution: the search, in pagmo2's split: the problem (task + fitness), the
# algorithm (the GNP generation and its operators), the population, the batch evaluator.
add_library(gnplab_evolution
  gnp_evaluator.cpp evaluation_cache.cpp
  hill_climbing.cpp
  gnp_evolution.cpp
  gnp_operators.cpp node_operators.cpp pareto.cpp
)
gnplab_layer(gnplab_evolution evolution)
target_link_libraries(gnplab_evolution PUBLIC gnplab_controllers gnplab_distributed OpenMP::OpenMP_CXX)
