#include "tools/scenario/checkpoint_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "sim/number_text.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab {

namespace {

/// YAML's spelling of every double, the non-finite ones included (a skipped individual's
/// fitness is -.inf; a top-3 place beyond the population .nan).
std::string yamlNumber(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v < 0 ? "-.inf" : ".inf";
  return numberText(v);
}

double readNumber(const ConfigNode& node) {
  if (node.isScalar() && node.asText() == ".nan") return std::numeric_limits<double>::quiet_NaN();
  return node.asNumber(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
}

double readNumber(const ConfigNode& map, std::string_view key) {
  map.require(key);
  return readNumber(map.child(key));
}

long readCount(const ConfigNode& map, std::string_view key) {
  map.require(key);
  return static_cast<long>(map.integer(key, 0, 0, std::numeric_limits<long long>::max()));
}

}  // namespace

std::filesystem::path checkpointPathFor(const std::filesystem::path& outDir) {
  std::filesystem::path dir = std::filesystem::absolute(outDir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "out/" is the folder "out"
  return dir.parent_path() / (dir.filename().string() + ".checkpoint.yaml");
}

std::string checkpointYaml(const Checkpoint& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "gnplab-checkpoint";
  out << YAML::Key << "version" << YAML::Value << kCheckpointFormatVersion;
  out << YAML::Key << "gnplab" << YAML::Value << std::string(kGnplabVersion);
  out << YAML::Key << "scenario_source" << YAML::Value << c.scenarioSource;
  out << YAML::Key << "scenario" << YAML::Value << YAML::Literal << c.scenarioYaml;
  out << YAML::Key << "generations_done" << YAML::Value << c.state.generation;
  out << YAML::Key << "world_steps" << YAML::Value << c.worldSteps;
  out << YAML::Key << "wall_time_s" << YAML::Value << yamlNumber(c.wallTimeS);
  out << YAML::Key << "generations" << YAML::Value << YAML::BeginSeq;
  for (const evolution::GenerationStats& g : c.generations) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "generation" << YAML::Value << g.generation;
    const std::pair<const char*, double> numbers[] = {{"best", g.best},       {"mean", g.mean},
                                                      {"worst", g.worst},     {"top1", g.top[0]},
                                                      {"top2", g.top[1]},     {"top3", g.top[2]},
                                                      {"best_before_hill_climbing", g.bestBeforeHillClimbing},
                                                      {"wall_time_s", g.wallTimeS}};
    for (const auto& [key, v] : numbers) out << YAML::Key << key << YAML::Value << yamlNumber(v);
    out << YAML::Key << "hill_climbed" << YAML::Value << g.hillClimbed;
    out << YAML::Key << "hill_climb_evaluations" << YAML::Value << g.hillClimbEvaluations;
    out << YAML::Key << "hill_climb_skipped" << YAML::Value << g.hillClimbSkipped;
    out << YAML::Key << "skipped" << YAML::Value << g.skipped;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (const evolution::EvaluationFault& f : c.faults) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "generation" << YAML::Value << f.generation << YAML::Key << "index"
        << YAML::Value << f.index << YAML::Key << "hill_climbing" << YAML::Value << f.hillClimbing << YAML::Key << "message"
        << YAML::Value << YAML::DoubleQuoted << f.message << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "population" << YAML::Comment("bred from generation generations_done, to be evaluated next") << YAML::Value
      << YAML::BeginSeq;
  for (std::size_t i = 0; i < c.state.population.size(); ++i) {
    const gnp::Individual& ind = c.state.population[i];
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "known" << YAML::Value << static_cast<bool>(c.state.known[i]);
    if (c.state.known[i]) out << YAML::Key << "fitness" << YAML::Value << yamlNumber(c.state.knownFitness[i]);
    out << YAML::Key << "connections" << YAML::Value << YAML::Flow << ind.connections;
    out << YAML::Key << "q" << YAML::Value << YAML::BeginSeq;
    for (double v : ind.q) out << yamlNumber(v);
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  if (!out.good()) throw std::runtime_error("cannot write the checkpoint: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

Checkpoint readCheckpoint(const std::string& path) {
  const ConfigNode root = ConfigNode::loadFile(path);
  requireFileFormat(root, "gnplab-checkpoint", kCheckpointFormatVersion, "checkpoint");
  (void)root.text("gnplab", "");
  Checkpoint c;
  root.require("scenario");
  c.scenarioSource = root.text("scenario_source", "");
  c.scenarioYaml = root.text("scenario", "");
  root.require("generations_done");
  c.state.generation = static_cast<int>(root.integer("generations_done", 0, 1, std::numeric_limits<int>::max()));
  c.worldSteps = readCount(root, "world_steps");
  c.wallTimeS = root.number("wall_time_s", 0.0, 0.0, 1e12);
  root.require("generations");
  for (const ConfigNode& g : root.sequence("generations")) {
    if (!g.isMap()) g.failHere("expected a mapping of a generation's figures");
    evolution::GenerationStats s;
    g.require("generation");
    s.generation = static_cast<int>(g.integer("generation", 0, 1, std::numeric_limits<int>::max()));
    s.best = readNumber(g, "best");
    s.mean = readNumber(g, "mean");
    s.worst = readNumber(g, "worst");
    s.top = {readNumber(g, "top1"), readNumber(g, "top2"), readNumber(g, "top3")};
    s.bestBeforeHillClimbing = readNumber(g, "best_before_hill_climbing");
    s.wallTimeS = readNumber(g, "wall_time_s");
    s.hillClimbed = g.flag("hill_climbed", false);
    s.hillClimbEvaluations = readCount(g, "hill_climb_evaluations");
    s.hillClimbSkipped = readCount(g, "hill_climb_skipped");
    s.skipped = readCount(g, "skipped");
    g.finish();
    if (s.generation != static_cast<int>(c.generations.size()) + 1) g.fail("generation", "expected " + std::to_string(c.generations.size() + 1));
    c.generations.push_back(s);
  }
  if (c.generations.size() != static_cast<std::size_t>(c.state.generation)) {
    root.fail("generations", "expected the figures of the " + std::to_string(c.state.generation) + " generations done");
  }
  for (const ConfigNode& f : root.sequence("faults")) {
    if (!f.isMap()) f.failHere("expected a mapping {generation, index, hill_climbing, message}");
    evolution::EvaluationFault fault;
    fault.generation = static_cast<std::uint64_t>(f.integer("generation", 0, 1, c.state.generation));
    fault.index = static_cast<std::size_t>(readCount(f, "index"));
    fault.hillClimbing = f.flag("hill_climbing", false);
    fault.message = f.text("message", "");
    f.finish();
    c.faults.push_back(std::move(fault));
  }
  root.require("population");
  for (const ConfigNode& item : root.sequence("population")) {
    if (!item.isMap()) item.failHere("expected a mapping {known, connections, q}");
    gnp::Individual ind;
    const bool known = item.flag("known", false);
    if (known) item.require("fitness");
    c.state.known.push_back(known);
    c.state.knownFitness.push_back(known ? readNumber(item, "fitness") : 0.0);
    item.require("connections");
    for (const ConfigNode& t : item.sequence("connections")) {
      const double v = t.asNumber(0, std::numeric_limits<int>::max());
      if (v != std::floor(v)) t.failHere("expected a node number");
      ind.connections.push_back(static_cast<int>(v));
    }
    for (const ConfigNode& q : item.sequence("q")) ind.q.push_back(q.asNumber(-1e300, 1e300));
    item.finish();
    c.state.population.push_back(std::move(ind));
  }
  root.finish();
  return c;
}

}  // namespace gnplab
