#include "evolution/gnp_operators.hpp"

#include <utility>

#include "evolution/node_operators.hpp"

namespace gnplab::evolution {

void mutate(gnp::Individual& ind, const gnp::NodeLibrary& run, double pm, Rng& rng) {
  const auto others = static_cast<std::uint64_t>(gnp::nodesOf(ind, run).size() - 1);
  for (int& c : ind.connections) {
    if (rng.uniform01() < pm) c = 1 + static_cast<int>(rng.below(others));
  }
}

void crossover(gnp::Individual& a, gnp::Individual& b, const gnp::NodeLibrary& library, double pc, Rng& rng) {
  if (a.nodes || b.nodes) {
    crossoverNodes(a, b, library, pc, rng);
    return;
  }
  const int subs = library.subNodes();
  for (int node = 1; node < library.size(); ++node) {
    if (!(rng.uniform01() < pc)) continue;
    const int first = library.connectionOffset(node, 0);
    const int last = node + 1 < library.size() ? library.connectionOffset(node + 1, 0) : library.connectionCount();
    for (int i = first; i < last; ++i) std::swap(a.connections[static_cast<std::size_t>(i)], b.connections[static_cast<std::size_t>(i)]);
    for (int s = 0; s < subs; ++s) std::swap(a.q[static_cast<std::size_t>(node * subs + s)], b.q[static_cast<std::size_t>(node * subs + s)]);
  }
}

std::size_t tournament(std::span<const double> fitness, int size, Rng& rng) {
  std::size_t best = rng.below(fitness.size());
  for (int k = 1; k < size; ++k) {
    const std::size_t i = rng.below(fitness.size());
    if (fitness[i] > fitness[best]) best = i;
  }
  return best;
}

}  // namespace gnplab::evolution
