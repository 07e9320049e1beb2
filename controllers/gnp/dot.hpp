#pragma once
/// An individual as a Graphviz DOT graph: the start node (circle), judgment nodes (diamonds)
/// and processing nodes (boxes) reachable from the start, with each branch labelled by its
/// region ("< -10", "NL") and, with sub-nodes, by the sub-node ("s2: NL").
#include <string>

#include "controllers/gnp/individual.hpp"

namespace gnplab::gnp {

/// `title` is drawn above the graph. Nodes no path from the start reaches are left out
/// (they never run), and counted in the title.
std::string toDot(const Individual& individual, const NodeLibrary& library, const std::string& title);

}  // namespace gnplab::gnp
