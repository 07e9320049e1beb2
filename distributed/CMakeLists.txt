# distributed: the ranks of an MPI job and the jobs handed out among them (farm.hpp). Below
# every other layer: it moves bytes and knows nothing of worlds or individuals.
add_library(gnplab_distributed cluster.cpp farm.cpp)
gnplab_layer(gnplab_distributed distributed)
target_compile_definitions(gnplab_distributed PRIVATE GNPLAB_WITH_MPI=$<BOOL:${GNPLAB_WITH_MPI}>)
if(GNPLAB_WITH_MPI)
  target_link_libraries(gnplab_distributed PRIVATE MPI::MPI_CXX)
endif()
find_package(Threads REQUIRED)
target_link_libraries(gnplab_distributed PUBLIC Threads::Threads)
