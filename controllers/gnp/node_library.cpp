#include "controllers/gnp/node_library.hpp"

#include <stdexcept>

namespace gnplab::gnp {

NodeLibrary::NodeLibrary(std::vector<JudgmentFunction> judgments, std::vector<int> judgmentCounts,
                         std::vector<ProcessingFunction> processing, std::vector<int> processingCounts, int subNodes,
                         TimeConfig time)
    : m_judgments(std::move(judgments)), m_processing(std::move(processing)), m_subNodes(subNodes), m_time(time) {
  if (judgmentCounts.size() != m_judgments.size() || processingCounts.size() != m_processing.size()) {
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
      for (int k = 0; k < counts[f]; ++k) {
        NodeGene gene{kind, {}};
        for (int s = 0; s < subNodes; ++s) gene.functions.push_back(static_cast<int>((f + static_cast<std::size_t>(s)) % functionCount));
        m_nodes.push_back(std::move(gene));
      }
    }
  };
  m_nodes.push_back(NodeGene{NodeKind::Start, std::vector<int>(static_cast<std::size_t>(subNodes), 0)});
  addNodes(NodeKind::Judgment, judgmentCounts, m_judgments.size());
  const std::size_t beforeProcessing = m_nodes.size();
  addNodes(NodeKind::Processing, processingCounts, m_processing.size());
  if (m_nodes.size() == beforeProcessing) throw std::invalid_argument("a GNP needs at least one processing node");
  if (time.model == TimeModel::Budget && time.budget < std::max(time.judgmentCost, time.processingCost)) {
    throw std::invalid_argument("the budget per step must cover the cost of any one node");
  }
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
  return m_judgments[function(node, sub)].branches();
}

const std::string& NodeLibrary::functionName(int node, int sub) const {
  static const std::string kStart = "start";
  const NodeGene& g = m_nodes[static_cast<std::size_t>(node)];
  const std::size_t f = function(node, sub);
  switch (g.kind) {
    case NodeKind::Start: return kStart;
    case NodeKind::Judgment: return m_judgments[f].name;
    case NodeKind::Processing: return m_processing[f].name;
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
