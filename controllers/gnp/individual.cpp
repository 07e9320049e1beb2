#include "controllers/gnp/individual.hpp"

#include <stdexcept>
#include <string>

namespace gnplab::gnp {

Individual randomIndividual(const NodeLibrary& library, Rng& rng) {
  Individual ind;
  ind.connections.resize(static_cast<std::size_t>(library.connectionCount()));
  for (int& c : ind.connections) c = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(library.size() - 1)));
  ind.q.assign(static_cast<std::size_t>(library.size() * library.subNodes()), 0.0);
  return ind;
}

void checkIndividual(const Individual& ind, const NodeLibrary& library) {
  if (ind.connections.size() != static_cast<std::size_t>(library.connectionCount())) {
    throw std::invalid_argument("the individual has " + std::to_string(ind.connections.size()) + " connections, the node list needs " +
                                std::to_string(library.connectionCount()));
  }
  if (ind.q.size() != static_cast<std::size_t>(library.size() * library.subNodes())) {
    throw std::invalid_argument("the individual has " + std::to_string(ind.q.size()) + " sub-node values, the node list needs " +
                                std::to_string(library.size() * library.subNodes()));
  }
  for (std::size_t i = 0; i < ind.connections.size(); ++i) {
    const int c = ind.connections[i];
    if (c < 1 || c >= library.size()) {
      throw std::invalid_argument("connection " + std::to_string(i) + " points at node " + std::to_string(c) +
                                  " (expected 1 to " + std::to_string(library.size() - 1) + ", never the start node)");
    }
  }
}

}  // namespace gnplab::gnp
