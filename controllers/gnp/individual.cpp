#include "controllers/gnp/individual.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gnplab::gnp {

bool Individual::operator==(const Individual& other) const {
  if (connections != other.connections || q != other.q || (nodes == nullptr) != (other.nodes == nullptr)) return false;
  return nodes == other.nodes || nodes->nodes() == other.nodes->nodes();
}

Individual randomIndividual(const NodeLibrary& library, Rng& rng) {
  Individual ind;
  ind.connections.resize(static_cast<std::size_t>(library.connectionCount()));
  for (int& c : ind.connections) c = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(library.size() - 1)));
  ind.q.assign(static_cast<std::size_t>(library.size() * library.subNodes()), 0.0);
  return ind;
}

Individual randomSizedIndividual(const NodeLibrary& library, int size, Rng& rng) {
  if (size < 2) throw std::invalid_argument("an individual needs a start node and at least one processing node");
  const auto judgments = library.judgments().size(), processing = library.processing().size();
  std::vector<NodeGene> nodes{library.gene(NodeKind::Start, 0)};
  // Every function of either kind equally likely; the last node is a processing one if none was.
  for (int n = 1; n < size; ++n) {
    const std::uint64_t f = rng.below(judgments + processing);
    const bool judgment = f < judgments && !(n == size - 1 && std::none_of(nodes.begin(), nodes.end(), [](const NodeGene& g) {
      return g.kind == NodeKind::Processing;
    }));
    nodes.push_back(judgment ? library.gene(NodeKind::Judgment, static_cast<int>(f))
                             : library.gene(NodeKind::Processing, static_cast<int>(f < judgments ? rng.below(processing) : f - judgments)));
  }
  Individual ind;
  ind.nodes = library.withNodes(std::move(nodes));
  ind.connections.resize(static_cast<std::size_t>(ind.nodes->connectionCount()));
  for (int& c : ind.connections) c = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(size - 1)));
  ind.q.assign(static_cast<std::size_t>(size * library.subNodes()), 0.0);
  return ind;
}

std::vector<bool> reachableNodes(const Individual& ind, const NodeLibrary& run) {
  const NodeLibrary& nodes = nodesOf(ind, run);
  std::vector<bool> reached(static_cast<std::size_t>(nodes.size()), false);
  std::vector<int> stack{0};
  reached[0] = true;
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    for (int s = 0; s < (n == 0 ? 1 : nodes.subNodes()); ++s) {
      for (int b = 0; b < nodes.branches(n, s); ++b) {
        const int t = ind.connections[static_cast<std::size_t>(nodes.connectionOffset(n, s) + b)];
        if (!reached[static_cast<std::size_t>(t)]) {
          reached[static_cast<std::size_t>(t)] = true;
          stack.push_back(t);
        }
      }
    }
  }
  return reached;
}

int reachableCount(const Individual& ind, const NodeLibrary& run) {
  const std::vector<bool> reached = reachableNodes(ind, run);
  return static_cast<int>(std::count(reached.begin(), reached.end(), true));
}

void checkIndividual(const Individual& ind, const NodeLibrary& run) {
  if (ind.nodes && !ind.nodes->sharesFunctions(run)) throw std::invalid_argument("the individual's node list is of other functions");
  const NodeLibrary& library = nodesOf(ind, run);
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
