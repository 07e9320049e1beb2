#pragma once
/// A GNP individual: the connections of every (node, sub-node, branch) of the shared node list,
/// and with GNP-RL the learned value of every (node, sub-node). Where evolution changes the
/// node list too (the thesis's future work: the number of nodes, their attributes and
/// functions), the individual carries its own.
#include <memory>
#include <vector>

#include "controllers/gnp/node_library.hpp"
#include "sim/random.hpp"

namespace gnplab::gnp {

struct Individual {
  std::vector<int> connections;  ///< NodeLibrary::connectionOffset(node, sub) + branch → target node (never 0)
  std::vector<double> q;         ///< GNP-RL: Q(node, sub) at node·S + sub
  /// Its own node list (made by the run's NodeLibrary::withNodes, immutable: copies share it);
  /// null: the run's.
  std::shared_ptr<const NodeLibrary> nodes;

  /// Equal connections, values and node lists (by content).
  bool operator==(const Individual& other) const;
};

/// The node list an individual runs: its own, or else the run's.
inline const NodeLibrary& nodesOf(const Individual& individual, const NodeLibrary& run) {
  return individual.nodes ? *individual.nodes : run;
}

/// Every connection to a uniformly drawn node other than the start node; Q all zero.
Individual randomIndividual(const NodeLibrary& library, Rng& rng);

/// `size` nodes (start node included, at least 2) of uniformly drawn functions, at least one of
/// them processing, each with its function's attributes; every connection random, Q zero.
Individual randomSizedIndividual(const NodeLibrary& library, int size, Rng& rng);

/// Per node: whether a path of connections from the start node reaches it (a node none reaches
/// can never run).
std::vector<bool> reachableNodes(const Individual& individual, const NodeLibrary& run);
/// The number of them, the start node included: the individual's size where size is an objective.
int reachableCount(const Individual& individual, const NodeLibrary& run);

/// Throws std::invalid_argument unless the individual fits the library (sizes, targets; its
/// own node list, if it has one, of the library's functions).
void checkIndividual(const Individual& individual, const NodeLibrary& library);

}  // namespace gnplab::gnp
