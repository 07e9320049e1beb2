#pragma once
/// The genetic operators of GNP (thesis §2.3, §3.4, Mabu 2007) and tournament selection.
#include <span>

#include "controllers/gnp/individual.hpp"
#include "sim/random.hpp"

namespace gnplab::evolution {

/// Each connection (the start node's too) changes with probability pm to a uniformly drawn
/// node other than the start node.
void mutate(gnp::Individual& individual, const gnp::NodeLibrary& library, double pm, Rng& rng);

/// Each node is chosen with probability pc and the two individuals swap that node's genes:
/// the connections of all its sub-nodes, and its sub-node values (individuals with their own
/// node lists: crossoverNodes, which swaps the nodes themselves).
void crossover(gnp::Individual& a, gnp::Individual& b, const gnp::NodeLibrary& library, double pc, Rng& rng);

/// The index of the fittest of `size` individuals drawn uniformly with replacement (ties:
/// the one drawn first).
std::size_t tournament(std::span<const double> fitness, int size, Rng& rng);

}  // namespace gnplab::evolution
