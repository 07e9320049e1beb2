#include "controllers/gnp/node_library.hpp"

#include <cmath>
#include <stdexcept>

namespace gnplab::gnp {

namespace {

/// A function's own attributes, as NodeGene::values holds them.
std::vector<double> ownValues(const JudgmentFunction& j) {
  if (j.nearWallCm) return {*j.nearWallCm};
  return j.thresholds;  // a fuzzy judgment has none
}

std::vector<double> ownValues(const ProcessingFunction& p) {
  switch (p.kind) {
    case ActionKind::Turn: return {p.turnDeg};
    case ActionKind::SetSpeed: return {p.speed};
    case ActionKind::AvoidWall: return {p.maxTurnDeg};
    case ActionKind::SpeedTable:
    case ActionKind::Controller: return {};
  }
  return {};
}

}  // namespace

NodeLibrary::NodeLibrary(std::vector<JudgmentFunction> judgments, std::vector<int> judgmentCounts,
                         std::vector<ProcessingFunction> processing, std::vector<int> processingCounts, int subNodes,
                         TimeConfig time)
    : m_functions(std::make_shared<const Functions>(Functions{std::move(judgments), std::move(processing)})),
      m_subNodes(subNodes), m_time(time) {
  if (judgmentCounts.size() != this->judgments().size() || processingCounts.size() != this->processing().size()) {
    throw std::invalid_argument("a node count is needed for every function");
  }
  if (subNodes < 1) throw std::invalid_argument("a node needs at least one sub-node");
  const auto addNodes = [&](NodeKind kind, const std::vector<int>& counts, std::size_t functionCount) {
    for (std::size_t f = 0; f < counts.size(); ++f) {
      if (counts[f] < 0) throw std::invalid_argument("a node count cannot be negative");
      if (counts[f] > 0 && static_cast<std::size_t>(subNodes) > functionCount) {
        throw std::invalid_argument("sub_nodes " + std::to_string(subNodes) + " is more than the " + std::to_string(functionCount) +
                                    " functions of a node's kind");
      }
      for (int k = 0; k < counts[f]; ++k) m_nodes.push_back(gene(kind, static_cast<int>(f)));
    }
  };
  m_nodes.push_back(gene(NodeKind::Start, 0));
  addNodes(NodeKind::Judgment, judgmentCounts, this->judgments().size());
  const std::size_t beforeProcessing = m_nodes.size();
  addNodes(NodeKind::Processing, processingCounts, this->processing().size());
  if (m_nodes.size() == beforeProcessing) throw std::invalid_argument("a GNP needs at least one processing node");
  if (time.model == TimeModel::Budget && time.budget < std::max(time.judgmentCost, time.processingCost)) {
    throw std::invalid_argument("the budget per step must cover the cost of any one node");
  }
  layOut();
}

NodeLibrary::NodeLibrary(std::shared_ptr<const Functions> functions, std::vector<NodeGene> nodes, int subNodes, TimeConfig time)
    : m_functions(std::move(functions)), m_nodes(std::move(nodes)), m_subNodes(subNodes), m_time(time) {
  check();
  layOut();
}

std::shared_ptr<const NodeLibrary> NodeLibrary::withNodes(std::vector<NodeGene> nodes) const {
  return std::shared_ptr<const NodeLibrary>(new NodeLibrary(m_functions, std::move(nodes), m_subNodes, m_time));
}

NodeGene NodeLibrary::gene(NodeKind kind, int function) const {
  NodeGene g{kind, std::vector<int>(static_cast<std::size_t>(m_subNodes), 0), 1, {}};
  if (kind == NodeKind::Start) return g;
  const std::size_t count = kind == NodeKind::Judgment ? judgments().size() : processing().size();
  for (int s = 0; s < m_subNodes; ++s) g.functions[static_cast<std::size_t>(s)] = static_cast<int>((static_cast<std::size_t>(function + s)) % count);
  if (kind == NodeKind::Judgment) {
    g.values = ownValues(judgments()[static_cast<std::size_t>(function)]);
  } else {
    const ProcessingFunction& p = processing()[static_cast<std::size_t>(function)];
    g.values = ownValues(p);
    g.executionSteps = p.executionSteps;
  }
  return g;
}

void NodeLibrary::check() const {
  const auto fail = [](std::size_t node, const std::string& why) {
    throw std::invalid_argument("node " + std::to_string(node) + ": " + why);
  };
  if (m_nodes.empty() || m_nodes[0].kind != NodeKind::Start) throw std::invalid_argument("a node list begins with its start node");
  bool processingNode = false;
  for (std::size_t n = 0; n < m_nodes.size(); ++n) {
    const NodeGene& g = m_nodes[n];
    if (g.functions.size() != static_cast<std::size_t>(m_subNodes)) fail(n, "expected " + std::to_string(m_subNodes) + " sub-node functions");
    if (g.kind != NodeKind::Start && g.kind != NodeKind::Judgment && g.kind != NodeKind::Processing) fail(n, "not a kind of node");
    if (n > 0 && g.kind == NodeKind::Start) fail(n, "only node 0 is a start node");
    if (g.kind == NodeKind::Start) continue;
    processingNode = processingNode || g.kind == NodeKind::Processing;
    const std::size_t count = g.kind == NodeKind::Judgment ? judgments().size() : processing().size();
    for (int f : g.functions) {
      if (f < 0 || static_cast<std::size_t>(f) >= count) fail(n, "function " + std::to_string(f) + " is not one of the " + std::to_string(count) + " of its kind");
    }
    const auto first = static_cast<std::size_t>(g.functions[0]);
    const std::vector<double> own = g.kind == NodeKind::Judgment ? ownValues(judgments()[first]) : ownValues(processing()[first]);
    if (g.values.size() != own.size()) fail(n, "expected " + std::to_string(own.size()) + " attribute values for its function");
    for (std::size_t i = 0; i < g.values.size(); ++i) {
      if (!std::isfinite(g.values[i])) fail(n, "an attribute value is not finite");
      if (g.kind == NodeKind::Judgment && i > 0 && !(g.values[i] > g.values[i - 1])) fail(n, "its thresholds are not ascending");
    }
    if (g.executionSteps < 1) fail(n, "a node is in charge for at least one step");
  }
  if (!processingNode) throw std::invalid_argument("a GNP needs at least one processing node");
}

void NodeLibrary::layOut() {
  m_offsets.clear();
  int offset = 0;
  for (int n = 0; n < size(); ++n) {
    for (int s = 0; s < m_subNodes; ++s) {
      m_offsets.push_back(offset);
      offset += branches(n, s);
    }
  }
  m_offsets.push_back(offset);
}

int NodeLibrary::branches(int node, int sub) const {
  const NodeGene& g = m_nodes[static_cast<std::size_t>(node)];
  if (g.kind != NodeKind::Judgment) return 1;
  return judgments()[function(node, sub)].branches();
}

const std::string& NodeLibrary::functionName(int node, int sub) const {
  static const std::string kStart = "start";
  const NodeGene& g = m_nodes[static_cast<std::size_t>(node)];
  const std::size_t f = function(node, sub);
  switch (g.kind) {
    case NodeKind::Start: return kStart;
    case NodeKind::Judgment: return judgments()[f].name;
    case NodeKind::Processing: return processing()[f].name;
  }
  return kStart;
}

std::string NodeLibrary::nodeLabel(int node) const {
  const NodeKind kind = m_nodes[static_cast<std::size_t>(node)].kind;
  std::string label(1, kind == NodeKind::Start ? 'S' : kind == NodeKind::Judgment ? 'J' : 'P');
  label += std::to_string(node);
  label += ' ';
  label += functionName(node, 0);
  return label;
}

}  // namespace gnplab::gnp
