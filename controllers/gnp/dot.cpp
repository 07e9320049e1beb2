#include "controllers/gnp/dot.hpp"

#include <vector>

namespace gnplab::gnp {

namespace {

/// A DOT string literal.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// "n7" (built in steps: GCC 12 warns falsely on "literal" + std::string&&).
std::string nodeId(int n) {
  std::string id = "n";
  id += std::to_string(n);
  return id;
}

}  // namespace

std::string toDot(const Individual& ind, const NodeLibrary& run, const std::string& title) {
  const NodeLibrary& library = nodesOf(ind, run);
  const int subs = library.subNodes();
  const auto target = [&](int n, int s, int b) { return ind.connections[static_cast<std::size_t>(library.connectionOffset(n, s) + b)]; };
  const std::vector<bool> reached = reachableNodes(ind, run);
  int unused = 0;
  for (bool r : reached) unused += r ? 0 : 1;
  std::string dot = "digraph gnp {\n  graph [rankdir=TB, fontname=\"Helvetica\", labelloc=t, label=" +
                    quoted(title + " (" + std::to_string(unused) + " of " + std::to_string(library.size()) +
                           " nodes unreachable, not drawn)") +
                    "];\n  node [fontname=\"Helvetica\", fontsize=11];\n  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (int n = 0; n < library.size(); ++n) {
    if (!reached[static_cast<std::size_t>(n)]) continue;
    const NodeKind kind = library.nodes()[static_cast<std::size_t>(n)].kind;
    std::string label = library.nodeLabel(n);
    for (int s = 1; s < subs && kind != NodeKind::Start; ++s) {
      label += "\n| ";
      label += library.functionName(n, s);
    }
    const char* shape = kind == NodeKind::Start ? "circle" : kind == NodeKind::Judgment ? "diamond" : "box";
    const char* fill = kind == NodeKind::Start ? "#dddddd" : kind == NodeKind::Judgment ? "#ffe9b3" : "#cfe3ff";
    dot += "  " + nodeId(n) + " [shape=" + std::string(shape) + ", style=filled, fillcolor=\"" + fill + "\", label=" + quoted(label) + "];\n";
  }
  for (int n = 0; n < library.size(); ++n) {
    if (!reached[static_cast<std::size_t>(n)]) continue;
    const NodeGene& gene = library.nodes()[static_cast<std::size_t>(n)];
    for (int s = 0; s < (n == 0 ? 1 : subs); ++s) {
      for (int b = 0; b < library.branches(n, s); ++b) {
        std::string label;
        if (gene.kind == NodeKind::Judgment) {
          label = library.judgments()[library.function(n, s)].branchNames[static_cast<std::size_t>(b)];
        }
        if (subs > 1 && n != 0) {
          std::string sub = "s";
          sub += std::to_string(s + 1);
          label = label.empty() ? sub : sub + ": " + label;
        }
        dot += "  " + nodeId(n) + " -> " + nodeId(target(n, s, b));
        if (!label.empty()) dot += " [label=" + quoted(label) + "]";
        dot += ";\n";
      }
    }
  }
  return dot + "}\n";
}

}  // namespace gnplab::gnp
