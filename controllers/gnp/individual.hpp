#pragma once
/// A GNP individual: the connections of every (node, sub-node, branch) of the shared node list,
/// and with GNP-RL the learned value of every (node, sub-node).
#include <vector>

#include "controllers/gnp/node_library.hpp"
#include "sim/random.hpp"

namespace gnplab::gnp {

struct Individual {
  std::vector<int> connections;  ///< NodeLibrary::connectionOffset(node, sub) + branch → target node (never 0)
  std::vector<double> q;         ///< GNP-RL: Q(node, sub) at node·S + sub

  bool operator==(const Individual&) const = default;
};

/// Every connection to a uniformly drawn node other than the start node; Q all zero.
Individual randomIndividual(const NodeLibrary& library, Rng& rng);

/// Throws std::invalid_argument unless the individual fits the library (sizes, targets).
void checkIndividual(const Individual& individual, const NodeLibrary& library);

}  // namespace gnplab::gnp
