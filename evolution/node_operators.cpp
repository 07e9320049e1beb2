#include "evolution/node_operators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnplab::evolution {

namespace {

using gnp::ActionKind;
using gnp::Individual;
using gnp::NodeGene;
using gnp::NodeKind;
using gnp::NodeLibrary;

/// One node of an individual, with everything that is its own: an editable form.
struct EditNode {
  NodeGene gene;
  std::vector<int> next;  ///< its connections, all sub-nodes in order
  std::vector<double> q;  ///< its sub-node values
};

std::vector<EditNode> split(const Individual& ind, const NodeLibrary& run) {
  const NodeLibrary& nodes = gnp::nodesOf(ind, run);
  const auto subs = static_cast<std::size_t>(nodes.subNodes());
  std::vector<EditNode> out;
  for (int n = 0; n < nodes.size(); ++n) {
    const int first = nodes.connectionOffset(n, 0);
    const int last = n + 1 < nodes.size() ? nodes.connectionOffset(n + 1, 0) : nodes.connectionCount();
    out.push_back({nodes.nodes()[static_cast<std::size_t>(n)],
                   std::vector<int>(ind.connections.begin() + first, ind.connections.begin() + last),
                   std::vector<double>(ind.q.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(n) * subs),
                                       ind.q.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(n + 1) * subs))});
  }
  return out;
}

void join(Individual& ind, std::vector<EditNode> nodes, const NodeLibrary& run) {
  std::vector<NodeGene> genes;
  ind.connections.clear();
  ind.q.clear();
  for (EditNode& n : nodes) {
    ind.connections.insert(ind.connections.end(), n.next.begin(), n.next.end());
    ind.q.insert(ind.q.end(), n.q.begin(), n.q.end());
    genes.push_back(std::move(n.gene));
  }
  // Back to the run's list where the edits undid themselves: the evaluation cache, which knows
  // only that list, answers for such an individual again.
  ind.nodes = genes == run.nodes() ? nullptr : run.withNodes(std::move(genes));
}

/// The number of connections a gene has.
int branchesOf(const NodeGene& g, const NodeLibrary& run) {
  int total = 0;
  for (int f : g.functions) total += g.kind == NodeKind::Judgment ? run.judgments()[static_cast<std::size_t>(f)].branches() : 1;
  return total;
}

int randomTarget(int size, Rng& rng) { return 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(size - 1))); }

/// A random node of a uniformly drawn function of either kind, with its function's attributes.
NodeGene randomGene(const NodeLibrary& run, Rng& rng) {
  const std::size_t judgments = run.judgments().size();
  const std::uint64_t f = rng.below(judgments + run.processing().size());
  return f < judgments ? run.gene(NodeKind::Judgment, static_cast<int>(f)) : run.gene(NodeKind::Processing, static_cast<int>(f - judgments));
}

/// An approximately normal step of standard deviation sd: the centred sum of four uniforms
/// (variance 1/3), scaled. Plain arithmetic, so exactly the same on every platform, which a
/// libm-based normal (log, cos) does not promise.
double normalStep(double sd, Rng& rng) {
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += rng.uniform01();
  return (sum - 2.0) * std::sqrt(3.0) * sd;
}

struct ValueRange {
  double lo, hi, sd;
};

/// Where value i of gene g may be (AttributeBounds), always including its function's own value.
ValueRange valueRange(const NodeGene& g, const NodeLibrary& run, std::size_t i, const AttributeBounds& b) {
  const auto around = [](double own, double lo, double hi, double sd) { return ValueRange{std::min(lo, own), std::max(hi, own), sd}; };
  if (g.kind == NodeKind::Judgment) {
    const gnp::JudgmentFunction& j = run.judgments()[static_cast<std::size_t>(g.functions[0])];
    const double own = j.nearWallCm ? *j.nearWallCm : j.thresholds[i];
    return around(own, j.nearWallCm ? std::max(1.0, own - b.thresholdRange) : own - b.thresholdRange, own + b.thresholdRange, b.thresholdSd);
  }
  const gnp::ProcessingFunction& p = run.processing()[static_cast<std::size_t>(g.functions[0])];
  switch (p.kind) {
    case ActionKind::Turn: return around(p.turnDeg, -b.maxTurnDeg, b.maxTurnDeg, b.turnSd);
    case ActionKind::AvoidWall: return around(p.maxTurnDeg, 1.0, b.maxTurnDeg, b.turnSd);
    case ActionKind::SetSpeed: return around(p.speed, -b.maxSpeed, b.maxSpeed, b.speedSd);
    case ActionKind::SpeedTable:
    case ActionKind::Controller: break;
  }
  throw std::logic_error("a function without attribute values");
}

/// The most execution steps node g may take: the bound, or its function's own if more.
int maxExecutionSteps(const NodeGene& g, const NodeLibrary& run, const AttributeBounds& b) {
  return std::max(b.maxExecutionSteps, run.processing()[static_cast<std::size_t>(g.functions[0])].executionSteps);
}

/// Set value i of g to v if that keeps the thresholds ascending; whether it changed.
bool setValue(NodeGene& g, std::size_t i, double v) {
  if (v == g.values[i]) return false;
  if (g.kind == NodeKind::Judgment) {
    if ((i > 0 && !(v > g.values[i - 1])) || (i + 1 < g.values.size() && !(v < g.values[i + 1]))) return false;
  }
  g.values[i] = v;
  return true;
}

/// Give node n another function of its kind (attributes the new function's, branches resized);
/// whether there was another.
bool changeFunction(EditNode& n, const NodeLibrary& run, int size, Rng& rng) {
  const std::size_t count = n.gene.kind == NodeKind::Judgment ? run.judgments().size() : run.processing().size();
  if (count < 2) return false;
  int f = static_cast<int>(rng.below(count - 1));
  if (f >= n.gene.functions[0]) ++f;  // another one
  n.gene = run.gene(n.gene.kind, f);
  const auto branches = static_cast<std::size_t>(branchesOf(n.gene, run));
  while (n.next.size() < branches) n.next.push_back(randomTarget(size, rng));
  n.next.resize(branches);
  return true;
}

}  // namespace

bool addNode(Individual& ind, const NodeLibrary& run, int maxNodes, Rng& rng) {
  std::vector<EditNode> nodes = split(ind, run);
  if (static_cast<int>(nodes.size()) >= maxNodes) return false;
  const int size = static_cast<int>(nodes.size()) + 1, added = size - 1;
  EditNode n{randomGene(run, rng), {}, std::vector<double>(static_cast<std::size_t>(run.subNodes()), 0.0)};
  n.next.resize(static_cast<std::size_t>(branchesOf(n.gene, run)));
  for (int& c : n.next) c = randomTarget(size, rng);
  // Redirect one connection of the old nodes (the start node's too) to it.
  const std::uint64_t pick = rng.below(ind.connections.size());
  std::uint64_t k = 0;
  for (EditNode& e : nodes) {
    for (int& c : e.next) {
      if (k++ == pick) c = added;
    }
  }
  nodes.push_back(std::move(n));
  join(ind, std::move(nodes), run);
  return true;
}

bool deleteNode(Individual& ind, const NodeLibrary& run, int minNodes, Rng& rng) {
  std::vector<EditNode> nodes = split(ind, run);
  const int size = static_cast<int>(nodes.size());
  if (size <= std::max(2, minNodes)) return false;
  const int d = randomTarget(size, rng);
  const auto isProcessing = [](const EditNode& e) { return e.gene.kind == NodeKind::Processing; };
  if (isProcessing(nodes[static_cast<std::size_t>(d)]) && std::count_if(nodes.begin(), nodes.end(), isProcessing) == 1) return false;
  int onward = nodes[static_cast<std::size_t>(d)].next[0];
  if (onward == d) {  // it led to itself: somewhere else, never the start node or itself
    onward = randomTarget(size - 1, rng);
    if (onward >= d) ++onward;
  }
  nodes.erase(nodes.begin() + d);
  for (EditNode& e : nodes) {
    for (int& c : e.next) {
      if (c == d) c = onward;
      if (c > d) --c;  // the nodes after it move down
    }
  }
  join(ind, std::move(nodes), run);
  return true;
}

void mutateAttributes(Individual& ind, const NodeLibrary& run, const StructureConfig& config, Rng& rng) {
  if (!(config.attributeProbability > 0) && !(config.functionProbability > 0)) return;  // draws nothing either way
  std::vector<EditNode> nodes = split(ind, run);
  const int size = static_cast<int>(nodes.size());
  bool changed = false;
  for (std::size_t n = 1; n < nodes.size(); ++n) {
    EditNode& e = nodes[n];
    if (config.functionProbability > 0 && rng.uniform01() < config.functionProbability) {
      changed = changeFunction(e, run, size, rng) || changed;
    }
    if (!(config.attributeProbability > 0)) continue;
    if (e.gene.kind == NodeKind::Processing && rng.uniform01() < config.attributeProbability) {
      const int steps = std::clamp(e.gene.executionSteps + (rng.below(2) == 0 ? -1 : 1), 1, maxExecutionSteps(e.gene, run, config.bounds));
      changed = changed || steps != e.gene.executionSteps;
      e.gene.executionSteps = steps;
    }
    for (std::size_t i = 0; i < e.gene.values.size(); ++i) {
      if (!(rng.uniform01() < config.attributeProbability)) continue;
      const ValueRange r = valueRange(e.gene, run, i, config.bounds);
      changed = setValue(e.gene, i, std::clamp(e.gene.values[i] + normalStep(r.sd, rng), r.lo, r.hi)) || changed;
    }
  }
  if (changed) join(ind, std::move(nodes), run);
}

void crossoverNodes(Individual& a, Individual& b, const NodeLibrary& run, double pc, Rng& rng) {
  std::vector<EditNode> na = split(a, run), nb = split(b, run);
  const std::size_t common = std::min(na.size(), nb.size());
  bool swapped = false;
  const auto hasProcessing = [](const std::vector<EditNode>& nodes) {
    return std::any_of(nodes.begin(), nodes.end(), [](const EditNode& e) { return e.gene.kind == NodeKind::Processing; });
  };
  for (std::size_t n = 1; n < common; ++n) {
    if (!(rng.uniform01() < pc)) continue;
    std::swap(na[n], nb[n]);
    if (!hasProcessing(na) || !hasProcessing(nb)) {
      std::swap(na[n], nb[n]);  // it would leave one without a processing node: not this node
      continue;
    }
    swapped = true;
  }
  if (!swapped) return;
  for (std::vector<EditNode>* nodes : {&na, &nb}) {
    const int size = static_cast<int>(nodes->size());
    for (EditNode& e : *nodes) {
      for (int& c : e.next) {
        if (c >= size) c = randomTarget(size, rng);
      }
    }
  }
  join(a, std::move(na), run);
  join(b, std::move(nb), run);
}

std::vector<Individual> attributeSteps(const Individual& ind, const NodeLibrary& run, int node, const AttributeBounds& bounds) {
  std::vector<Individual> out;
  const std::vector<EditNode> nodes = split(ind, run);
  const EditNode& e = nodes[static_cast<std::size_t>(node)];
  const auto variant = [&](NodeGene gene) {
    std::vector<EditNode> copy = nodes;
    copy[static_cast<std::size_t>(node)].gene = std::move(gene);
    Individual k = ind;
    join(k, std::move(copy), run);
    out.push_back(std::move(k));
  };
  if (e.gene.kind == NodeKind::Processing) {
    for (int step : {-1, 1}) {
      const int steps = e.gene.executionSteps + step;
      if (steps < 1 || steps > maxExecutionSteps(e.gene, run, bounds)) continue;
      NodeGene g = e.gene;
      g.executionSteps = steps;
      variant(std::move(g));
    }
  }
  for (std::size_t i = 0; i < e.gene.values.size(); ++i) {
    const ValueRange r = valueRange(e.gene, run, i, bounds);
    for (double sign : {-1.0, 1.0}) {
      const double v = std::clamp(e.gene.values[i] + sign * r.sd, r.lo, r.hi);
      NodeGene g = e.gene;
      if (!setValue(g, i, v)) continue;
      variant(std::move(g));
    }
  }
  return out;
}

}  // namespace gnplab::evolution
