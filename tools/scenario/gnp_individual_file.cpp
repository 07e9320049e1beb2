#include "tools/scenario/gnp_individual_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "sim/number_text.hpp"
#include "tools/scenario/config_node.hpp"

namespace gnplab {

namespace {

constexpr std::array<EnumName<gnp::NodeKind>, 3> kNodeKindNames{
    {{gnp::NodeKind::Start, "start"}, {gnp::NodeKind::Judgment, "judgment"}, {gnp::NodeKind::Processing, "processing"}}};

}  // namespace

std::string gnpIndividualYaml(const gnp::Individual& ind, const gnp::NodeLibrary& run, std::optional<double> fitness) {
  const gnp::NodeLibrary& library = gnp::nodesOf(ind, run);
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "gnplab-gnp-individual";
  out << YAML::Key << "version" << YAML::Value << kGnpIndividualFormatVersion;
  if (fitness) out << YAML::Key << "fitness" << YAML::Value << numberText(*fitness);
  out << YAML::Key << "sub_nodes" << YAML::Value << library.subNodes();
  if (ind.nodes) out << YAML::Key << "own_nodes" << YAML::Value << true << YAML::Comment("its node list evolved: each node's attributes follow");
  out << YAML::Key << "nodes" << YAML::Comment("connections: per sub-node, the target node of each branch") << YAML::Value
      << YAML::BeginSeq;
  const int subs = library.subNodes();
  for (int n = 0; n < library.size(); ++n) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << n;
    out << YAML::Key << "kind" << YAML::Value << std::string(enumName(kNodeKindNames, library.nodes()[static_cast<std::size_t>(n)].kind));
    out << YAML::Key << "functions" << YAML::Value << YAML::BeginSeq;
    for (int s = 0; s < subs; ++s) out << library.functionName(n, s);
    out << YAML::EndSeq;
    out << YAML::Key << "connections" << YAML::Value << YAML::BeginSeq;
    for (int s = 0; s < subs; ++s) {
      out << YAML::BeginSeq;
      for (int b = 0; b < library.branches(n, s); ++b) out << ind.connections[static_cast<std::size_t>(library.connectionOffset(n, s) + b)];
      out << YAML::EndSeq;
    }
    out << YAML::EndSeq;
    const gnp::NodeGene& gene = library.nodes()[static_cast<std::size_t>(n)];
    if (ind.nodes && gene.kind == gnp::NodeKind::Processing) out << YAML::Key << "execution_steps" << YAML::Value << gene.executionSteps;
    if (ind.nodes && !gene.values.empty()) {
      out << YAML::Key << "values" << YAML::Value << YAML::BeginSeq;
      for (double v : gene.values) out << numberText(v);
      out << YAML::EndSeq;
    }
    if (subs > 1) {
      out << YAML::Key << "q" << YAML::Value << YAML::BeginSeq;
      for (int s = 0; s < subs; ++s) out << numberText(ind.q[static_cast<std::size_t>(n * subs + s)]);
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace {

/// An evolved node list as the file gives it (own_nodes: true).
std::shared_ptr<const gnp::NodeLibrary> readOwnNodes(const ConfigNode& root, const std::vector<ConfigNode>& nodes, const gnp::NodeLibrary& run) {
  const auto functionIndex = [&](const ConfigNode& name, gnp::NodeKind kind) {
    const std::string text = name.asText();
    if (kind == gnp::NodeKind::Judgment) {
      for (std::size_t f = 0; f < run.judgments().size(); ++f) {
        if (run.judgments()[f].name == text) return static_cast<int>(f);
      }
    } else {
      for (std::size_t f = 0; f < run.processing().size(); ++f) {
        if (run.processing()[f].name == text) return static_cast<int>(f);
      }
    }
    name.failHere("the scenario has no " + std::string(kind == gnp::NodeKind::Judgment ? "judgment" : "processing") + " function '" + text + "'");
  };
  std::vector<gnp::NodeGene> genes;
  for (const ConfigNode& node : nodes) {
    if (!node.isMap()) node.failHere("expected a mapping {id, kind, functions, connections}");
    gnp::NodeGene g;
    g.kind = node.choice("kind", gnp::NodeKind::Start, kNodeKindNames);
    for (const ConfigNode& f : node.sequence("functions")) g.functions.push_back(g.kind == gnp::NodeKind::Start ? 0 : functionIndex(f, g.kind));
    g.executionSteps = static_cast<int>(node.integer("execution_steps", 1, 1, 1000000));
    for (const ConfigNode& v : node.sequence("values")) g.values.push_back(v.asNumber(-1e300, 1e300));
    genes.push_back(std::move(g));
  }
  try {
    return run.withNodes(std::move(genes));
  } catch (const std::invalid_argument& e) {
    root.fail("nodes", std::string("not a node list of this scenario's functions: ") + e.what());
  }
}

}  // namespace

gnp::Individual readGnpIndividual(const std::string& path, const gnp::NodeLibrary& run, InputFile* read) {
  const ConfigNode root = ConfigNode::loadFile(path, read);
  requireFileFormat(root, "gnplab-gnp-individual", kGnpIndividualFormatVersion, "GNP individual");
  (void)root.number("fitness", 0.0, -1e300, 1e300);
  const int subs = run.subNodes();
  root.require("sub_nodes");
  if (root.integer("sub_nodes", 0, 1, 1000) != subs) {
    root.fail("sub_nodes", "the node list of this scenario has " + std::to_string(subs) + " sub-nodes per node");
  }
  const std::vector<ConfigNode> nodes = root.sequence("nodes");
  gnp::Individual ind;
  if (root.flag("own_nodes", false)) ind.nodes = readOwnNodes(root, nodes, run);
  const gnp::NodeLibrary& library = gnp::nodesOf(ind, run);
  if (nodes.size() != static_cast<std::size_t>(library.size())) {
    root.fail("nodes", "the individual has " + std::to_string(nodes.size()) + " nodes, the node list of this scenario " +
                           std::to_string(library.size()) + " (it was evolved with another one)");
  }
  ind.connections.assign(static_cast<std::size_t>(library.connectionCount()), 1);
  ind.q.assign(static_cast<std::size_t>(library.size() * subs), 0.0);
  for (int n = 0; n < library.size(); ++n) {
    const ConfigNode& node = nodes[static_cast<std::size_t>(n)];
    if (!node.isMap()) node.failHere("expected a mapping {id, kind, functions, connections}");
    if (node.integer("id", n, n, n) != n) node.fail("id", "expected " + std::to_string(n));
    const gnp::NodeKind kind = node.choice("kind", gnp::NodeKind::Start, kNodeKindNames);
    if (kind != library.nodes()[static_cast<std::size_t>(n)].kind) node.fail("kind", "the node list has another kind of node here");
    const std::vector<ConfigNode> functions = node.sequence("functions");
    if (functions.size() != static_cast<std::size_t>(subs)) node.fail("functions", "expected " + std::to_string(subs) + " functions");
    for (int s = 0; s < subs; ++s) {
      if (functions[static_cast<std::size_t>(s)].asText() != library.functionName(n, s)) {
        functions[static_cast<std::size_t>(s)].failHere("the node list has '" + library.functionName(n, s) + "' here");
      }
    }
    const std::vector<ConfigNode> connections = node.sequence("connections");
    if (connections.size() != static_cast<std::size_t>(subs)) node.fail("connections", "expected one list per sub-node");
    for (int s = 0; s < subs; ++s) {
      const std::vector<ConfigNode> targets = connections[static_cast<std::size_t>(s)].items();
      if (targets.size() != static_cast<std::size_t>(library.branches(n, s))) {
        connections[static_cast<std::size_t>(s)].failHere("expected " + std::to_string(library.branches(n, s)) + " branches");
      }
      for (int b = 0; b < library.branches(n, s); ++b) {
        const ConfigNode& target = targets[static_cast<std::size_t>(b)];
        const double t = target.asNumber(1, library.size() - 1);
        if (t != std::floor(t)) target.failHere("expected a node number");
        ind.connections[static_cast<std::size_t>(library.connectionOffset(n, s) + b)] = static_cast<int>(t);
      }
    }
    if (subs > 1) {
      const std::vector<ConfigNode> q = node.sequence("q");
      if (q.size() != static_cast<std::size_t>(subs)) node.fail("q", "expected one value per sub-node");
      for (int s = 0; s < subs; ++s) ind.q[static_cast<std::size_t>(n * subs + s)] = q[static_cast<std::size_t>(s)].asNumber(-1e300, 1e300);
    }
    if (ind.nodes) {  // read by readOwnNodes
      (void)node.integer("execution_steps", 1, 1, 1000000);
      (void)node.sequence("values");
    }
    node.finish();
  }
  root.finish();
  return ind;
}

}  // namespace gnplab
