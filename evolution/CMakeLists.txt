# evolution: the search (DESIGN.md). GNP genome operators, selection and the parallel
# evaluator arrive with the GNP issue; the layer and its OpenMP link exist from the start.
add_library(gnplab_evolution INTERFACE)
target_link_libraries(gnplab_evolution INTERFACE gnplab_controllers OpenMP::OpenMP_CXX)
