#include "tools/scenario/checkpoint_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <cmath>
#include <limits>
#include <span>
#include <type_traits>

#include "sim/number_text.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/input_file.hpp"
#include "tools/scenario/scenario.hpp"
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

/// The largest count a checkpoint holds (world steps, evaluations): 2^53, exact in a double and
/// in every figure computed from it, and more than a million years of simulation.
constexpr long long kMaxCount = 9'007'199'254'740'992;

long readCount(const ConfigNode& map, std::string_view key) {
  map.require(key);
  return static_cast<long>(map.integer(key, 0, 0, kMaxCount));
}

/// A learned value or a fitness that is known: finite (a skipped individual's fitness, −∞, only
/// where `allowSkipped`), never NaN.
double readFinite(const ConfigNode& node, bool allowSkipped = false) {
  if (allowSkipped && node.isScalar() && node.asText() == "-.inf") return -std::numeric_limits<double>::infinity();
  return node.asNumber(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
}

/// A whole count in a sequence (a long written as a YAML number), at least `min`.
long readCountItem(const ConfigNode& item, long min = 0) {
  const double v = item.asNumber(static_cast<double>(min), static_cast<double>(kMaxCount));
  if (v != std::floor(v)) item.failHere("expected a whole number");
  return static_cast<long>(v);
}

// A span's metrics as one flow sequence, in the order of SpanMetrics's fields.
constexpr const char* kSpanComment = "start_step, steps, |ball angle|, desired speed, wall close, collisions, contact, ball distance, steps to ball, |heading change|, |wheel change|";

SpanMetrics readSpan(const ConfigNode& node) {
  const std::vector<ConfigNode> v = node.items();
  if (v.size() != 11) {
    node.failHere(std::string("expected 11 numbers: ") + kSpanComment +
                  (v.size() == 9 ? " (a checkpoint from before the smoothness metrics: run the scenario again)" : ""));
  }
  SpanMetrics m;
  m.startStep = readCountItem(v[0]);
  m.steps = readCountItem(v[1]);
  m.meanAbsBallAngleDeg = readNumber(v[2]);
  m.desiredSpeedFraction = readNumber(v[3]);
  m.wallCloseSteps = readCountItem(v[4]);
  m.wallCollisions = readCountItem(v[5]);
  m.wallContactSteps = readCountItem(v[6]);
  m.finalBallDistanceCm = readNumber(v[7]);
  m.stepsToReachBall = readCountItem(v[8], -1);  // −1: never reached
  m.meanAbsHeadingChangeDeg = readNumber(v[9]);
  m.meanAbsWheelChange = readNumber(v[10]);
  return m;
}

/// A string as a YAML double-quoted scalar.
std::string quoted(const std::string& text) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << text;
  return out.c_str();
}

// The training part is written as text rather than through YAML::Emitter, which takes some
// 70 µs per episode: with each episode's line rendered once (trainingEpisodeYaml), a checkpoint
// of chapter 4's 2000 episodes costs a few ms instead of 0.14 s.
template <class T>
void appendFlowSequence(std::string& out, const std::vector<T>& values) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    if constexpr (std::is_floating_point_v<T>) {
      out += yamlNumber(values[i]);
    } else {
      out += std::to_string(values[i]);
    }
  }
  out += ']';
}

void appendSpan(std::string& out, const SpanMetrics& m) {
  out += '[';
  for (long v : {m.startStep, m.steps}) out += std::to_string(v) + ", ";
  for (double v : {m.meanAbsBallAngleDeg, m.desiredSpeedFraction}) out += yamlNumber(v) + ", ";
  for (long v : {m.wallCloseSteps, m.wallCollisions, m.wallContactSteps}) out += std::to_string(v) + ", ";
  out += yamlNumber(m.finalBallDistanceCm) + ", " + std::to_string(m.stepsToReachBall) + ", ";
  out += yamlNumber(m.meanAbsHeadingChangeDeg) + ", " + yamlNumber(m.meanAbsWheelChange) + ']';
}

std::string trainingYaml(const TrainingProgress& t, std::span<const std::string> episodeLines) {
  std::string out = "training_episodes_done: " + std::to_string(t.episodes.size()) + "\nlearned:\n  values: ";
  appendFlowSequence(out, t.learned.values);
  out += "\n  counts: ";
  appendFlowSequence(out, t.learned.counts);
  out += std::string("\nepisodes:") + (t.episodes.empty() ? " []" : "") + "  # spans: " + kSpanComment + "\n";
  for (std::size_t i = 0; i < t.episodes.size(); ++i) {
    out += i < episodeLines.size() ? episodeLines[i] : trainingEpisodeYaml(t.episodes[i], i < t.pictureTraces.size() ? t.pictureTraces[i] : "");
  }
  out += t.files.empty() ? "files: []\n" : "files:\n";
  for (const std::string& f : t.files) out += "  - " + quoted(f) + "\n";
  out += t.fileBytes.empty() ? "file_bytes: {}\n" : "file_bytes:\n";
  for (const auto& [name, bytes] : t.fileBytes) out += "  " + quoted(name) + ": " + std::to_string(bytes) + "\n";
  return out;
}

/// A file name in the checkpoint's files folder: a plain name, never a path out of it.
bool isPlainFileName(const std::string& name) { return !name.empty() && name.find('/') == std::string::npos && name != "." && name != ".."; }

std::string readFileName(const ConfigNode& node) {
  std::string name = node.asText();
  if (!isPlainFileName(name)) node.failHere("expected a file name");
  return name;
}

TrainingProgress readTraining(const ConfigNode& root, const Scenario& scenario) {
  TrainingProgress t;
  root.require("training_episodes_done");
  const auto environments = static_cast<long long>(scenario.task.environments.size());
  const auto done = static_cast<std::size_t>(root.integer("training_episodes_done", 0, 0, environments));
  root.require("learned");
  const ConfigNode learned = root.map("learned");
  for (const ConfigNode& v : learned.sequence("values")) t.learned.values.push_back(readFinite(v));
  for (const ConfigNode& v : learned.sequence("counts")) t.learned.counts.push_back(readCountItem(v));
  // What the scenario's controller learns has one size: a table of another would be a
  // different controller (or a hand-edited file).
  const LearnedState fresh = scenario.controller.make()->learnedState();
  if (t.learned.values.size() != fresh.values.size() || t.learned.counts.size() != fresh.counts.size()) {
    root.fail("learned", "holds " + std::to_string(t.learned.values.size()) + " values and " + std::to_string(t.learned.counts.size()) +
                             " counts; the scenario's " + scenario.controller.type + " controller learns " +
                             std::to_string(fresh.values.size()) + " and " + std::to_string(fresh.counts.size()));
  }
  learned.finish();
  root.require("episodes");
  for (const ConfigNode& e : root.sequence("episodes")) {
    if (!e.isMap()) e.failHere("expected a mapping of an episode's figures");
    EpisodeResult r;
    r.environment = e.text("environment", "");
    e.require("steps");
    r.end.steps = static_cast<long>(e.integer("steps", 0, 0, kMaxSteps));
    r.end.terminated = e.flag("terminated", false);
    e.require("total");
    r.total = readSpan(e.child("total"));
    e.require("late");
    r.late = readSpan(e.child("late"));
    for (const ConfigNode& w : e.sequence("windows")) r.windows.push_back(readSpan(w));
    for (const ConfigNode& p : e.sequence("part_steps_by_wall")) {
      const std::vector<ConfigNode> v = p.items();
      if (v.size() != 1 + kWallCount) p.failHere("expected " + std::to_string(1 + kWallCount) + " step counts");
      auto& counts = r.partStepsByWall.emplace_back();
      for (std::size_t k = 0; k < v.size(); ++k) counts[k] = readCountItem(v[k]);
    }
    if (e.has("passed_steps_by_wall")) {  // absent: a checkpoint of a controller without parts
      const std::vector<ConfigNode> v = e.sequence("passed_steps_by_wall");
      if (v.size() != 1 + kWallCount) e.child("passed_steps_by_wall").failHere("expected " + std::to_string(1 + kWallCount) + " step counts");
      for (std::size_t k = 0; k < v.size(); ++k) r.passedStepsByWall[k] = readCountItem(v[k]);
    }
    t.pictureTraces.push_back(e.has("picture_trace") ? readFileName(e.child("picture_trace")) : std::string());
    r.trace.stride = static_cast<long>(e.integer("trace_stride", 1, 1, kMaxSteps));
    e.finish();
    t.episodes.push_back(std::move(r));
  }
  if (t.episodes.size() != done) root.fail("episodes", "expected the figures of the " + std::to_string(done) + " episodes done");
  for (const ConfigNode& f : root.sequence("files")) t.files.push_back(readFileName(f));
  root.require("file_bytes");
  for (const auto& [name, bytes] : root.map("file_bytes").entries()) {
    if (!isPlainFileName(name)) bytes.failHere("expected a file name");
    t.fileBytes[name] = static_cast<std::uintmax_t>(readCountItem(bytes));
  }
  const auto known = [&](const ConfigNode& at, const std::string& name) {
    if (!t.fileBytes.contains(name)) at.fail("file_bytes", "has no size for " + name);
  };
  for (const std::string& f : t.files) known(root, f);
  for (const std::string& f : t.pictureTraces) {
    if (!f.empty()) known(root, f);
  }
  return t;
}

/// The files the checkpoint says its run read; each must still be what the scenario reads now,
/// byte for byte: a resumed run would otherwise go on with another table or individual, and end
/// as neither the run that was started nor a new one.
std::vector<InputFile> readInputs(const ConfigNode& root, const Scenario& scenario) {
  std::vector<InputFile> inputs;
  const std::vector<ConfigNode> items = root.sequence("inputs");
  for (const ConfigNode& item : items) {
    if (!item.isMap()) item.failHere("expected a mapping {path, bytes, digest}");
    item.require("path");
    item.require("bytes");
    item.require("digest");
    InputFile f{item.text("path", ""), static_cast<std::uintmax_t>(item.integer("bytes", 0, 0, kMaxCount)), 0};
    const std::string digest = item.text("digest", "");
    const auto now = std::find_if(scenario.inputs.begin(), scenario.inputs.end(), [&](const InputFile& i) { return i.path == f.path; });
    if (now == scenario.inputs.end()) item.fail("path", "the run's scenario reads no such file");
    for (const InputFile& earlier : inputs) {
      if (earlier.path == f.path) item.fail("path", "names a file named before");
    }
    if (now->bytes != f.bytes || digestText(now->digest) != digest) {
      item.fail("path", messageText(f.path, 200) + " has changed since the run started (" + std::to_string(now->bytes) +
                            " bytes, digest " + digestText(now->digest) + "; then " + std::to_string(f.bytes) + " bytes, digest " +
                            messageText(digest) + "): a resumed run would read another file than the run did. Put the file back, "
                            "or start a new run");
    }
    f.digest = now->digest;
    item.finish();
    inputs.push_back(std::move(f));
  }
  if (root.has("inputs") && inputs.size() != scenario.inputs.size()) {
    root.fail("inputs", "names " + std::to_string(inputs.size()) + " files; the run's scenario reads " + std::to_string(scenario.inputs.size()));
  }
  return inputs;
}

void emitGenerations(YAML::Emitter& out, const Checkpoint& c) {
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
    out << YAML::Key << "cache_hits" << YAML::Value << g.cacheHits;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

/// One line of a generations file (kGenerationsFileHeader's columns): every number exactly, the
/// non-finite ones as nan, inf, -inf.
std::string generationLine(const evolution::GenerationStats& g) {
  std::string line = std::to_string(g.generation);
  for (double v : {g.best, g.mean, g.worst, g.top[0], g.top[1], g.top[2], g.bestBeforeHillClimbing, g.wallTimeS}) {
    line += ',';
    line += std::isnan(v) ? "nan" : std::isinf(v) ? (v < 0 ? "-inf" : "inf") : numberText(v);
  }
  line += g.hillClimbed ? ",true," : ",false,";
  line += std::to_string(g.hillClimbEvaluations) + "," + std::to_string(g.hillClimbSkipped) + "," + std::to_string(g.skipped) + "," + std::to_string(g.cacheHits) + "\n";
  return line;
}

/// The generations of a generations file's first `bytes`; errors name the file, line and column.
std::vector<evolution::GenerationStats> readGenerationsFile(const std::string& path, std::uintmax_t bytes) {
  // Only the first `bytes` are read: whatever follows (lines a kill left, or anything) costs nothing.
  try {
    checkInputFile(path, std::numeric_limits<std::uintmax_t>::max());
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(bytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() < bytes) {
    throw ConfigError(path + ": error: is " + std::to_string(text.size()) + " bytes, shorter than the " + std::to_string(bytes) +
                      " the checkpoint holds (cut short?)");
  }
  const bool withHits = text.rfind(kGenerationsFileHeader, 0) == 0;
  if (!withHits && text.rfind(kGenerationsFileHeaderWithoutHits, 0) != 0) {
    throw ConfigError(path + ":1:1: error: expected the header " + std::string(kGenerationsFileHeader.substr(0, 30)) + "...");
  }
  const std::string_view header = withHits ? kGenerationsFileHeader : kGenerationsFileHeaderWithoutHits;
  const std::size_t columns = withHits ? 14 : 13;
  std::vector<evolution::GenerationStats> out;
  std::size_t at = header.size();
  for (int line = 2; at < text.size(); ++line) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) throw ConfigError(path + ":" + std::to_string(line) + ":1: error: the line is cut short");
    std::vector<std::string_view> cells;
    for (std::size_t b = at;;) {
      const std::size_t comma = text.find(',', b);
      if (comma == std::string::npos || comma > end) {
        cells.emplace_back(text.data() + b, end - b);
        break;
      }
      cells.emplace_back(text.data() + b, comma - b);
      b = comma + 1;
    }
    const auto fail = [&](std::size_t cell, const std::string& what) {
      std::size_t column = 1;
      for (std::size_t k = 0; k < cell && k < cells.size(); ++k) column += cells[k].size() + 1;
      throw ConfigError(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + what);
    };
    if (cells.size() != columns) fail(0, "expected " + std::to_string(columns) + " cells (" + std::string(header.substr(0, header.size() - 1)) + ")");
    const auto integer = [&](std::size_t k) {
      long long v = -1;
      const auto [p, ec] = std::from_chars(cells[k].data(), cells[k].data() + cells[k].size(), v);
      if (ec != std::errc() || p != cells[k].data() + cells[k].size() || v < 0 || v > kMaxCount) fail(k, "expected a count, got '" + messageText(cells[k]) + "'");
      return v;
    };
    const auto number = [&](std::size_t k) {
      double v = 0;
      const auto [p, ec] = std::from_chars(cells[k].data(), cells[k].data() + cells[k].size(), v);
      if (ec != std::errc() || p != cells[k].data() + cells[k].size()) fail(k, "expected a number, got '" + messageText(cells[k]) + "'");
      return v;
    };
    evolution::GenerationStats g;
    const long long generation = integer(0);
    if (generation != static_cast<long long>(out.size()) + 1) fail(0, "expected generation " + std::to_string(out.size() + 1));
    g.generation = static_cast<int>(generation);
    g.best = number(1);
    g.mean = number(2);
    g.worst = number(3);
    g.top = {number(4), number(5), number(6)};
    g.bestBeforeHillClimbing = number(7);
    g.wallTimeS = number(8);
    if (cells[9] != "true" && cells[9] != "false") fail(9, "expected true or false");
    g.hillClimbed = cells[9] == "true";
    g.hillClimbEvaluations = static_cast<long>(integer(10));
    g.hillClimbSkipped = static_cast<long>(integer(11));
    g.skipped = static_cast<long>(integer(12));
    if (withHits) g.cacheHits = static_cast<long>(integer(13));
    out.push_back(g);
    at = end + 1;
  }
  return out;
}

void emitEvolution(YAML::Emitter& out, const Checkpoint& c, const std::optional<GenerationsFile>& generations) {
  out << YAML::Key << "generations_done" << YAML::Value << c.state.generation;
  out << YAML::Key << "world_steps" << YAML::Value << c.worldSteps;
  out << YAML::Key << "wall_time_s" << YAML::Value << yamlNumber(c.wallTimeS);
  if (generations) {
    out << YAML::Key << "generations" << YAML::Comment("the first `bytes` of this file beside the checkpoint, one line per generation")
        << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "file" << YAML::Value << YAML::DoubleQuoted << generations->name
        << YAML::Key << "bytes" << YAML::Value << generations->bytes << YAML::EndMap;
  } else {
    emitGenerations(out, c);
  }
  out << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (const evolution::EvaluationFault& f : c.faults) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "generation" << YAML::Value << f.generation << YAML::Key << "index"
        << YAML::Value << f.index << YAML::Key << "hill_climbing" << YAML::Value << f.hillClimbing << YAML::Key << "message"
        << YAML::Value << YAML::DoubleQuoted << f.message << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

/// The population as text, like the training part (and for the same reason: YAML::Emitter
/// checks every number it writes against its patterns, some 5 µs each, which made a checkpoint
/// of a 10-individual population cost 2 ms).
std::string populationYaml(const Checkpoint& c) {
  std::string out = "population:";
  out += c.state.population.empty() ? " []" : "";
  out += "  # bred from generation generations_done, to be evaluated next\n";
  for (std::size_t i = 0; i < c.state.population.size(); ++i) {
    const gnp::Individual& ind = c.state.population[i];
    out += c.state.known[i] ? "  - {known: true, fitness: " + yamlNumber(c.state.knownFitness[i]) + ", connections: " : "  - {known: false, connections: ";
    appendFlowSequence(out, ind.connections);
    out += ", q: ";
    appendFlowSequence(out, ind.q);
    if (ind.nodes) {  // its own node list: per node kind, functions, execution steps, values
      out += ", nodes: [";
      bool first = true;
      for (const gnp::NodeGene& g : ind.nodes->nodes()) {
        out += first ? "{kind: " : ", {kind: ";
        first = false;
        out += std::to_string(static_cast<int>(g.kind)) + ", functions: ";
        appendFlowSequence(out, g.functions);
        out += ", execution_steps: " + std::to_string(g.executionSteps) + ", values: ";
        appendFlowSequence(out, g.values);
        out += "}";
      }
      out += "]";
    }
    out += "}\n";
  }
  return out;
}

}  // namespace

std::string trainingEpisodeYaml(const EpisodeResult& e, const std::string& pictureTrace) {
  std::string out = "  - {environment: " + quoted(e.environment) + ", steps: " + std::to_string(e.end.steps) +
                    ", terminated: " + (e.end.terminated ? "true" : "false") + ", total: ";
  appendSpan(out, e.total);
  out += ", late: ";
  appendSpan(out, e.late);
  out += ", windows: [";
  for (std::size_t w = 0; w < e.windows.size(); ++w) {
    if (w > 0) out += ", ";
    appendSpan(out, e.windows[w]);
  }
  out += "], part_steps_by_wall: [";
  for (std::size_t p = 0; p < e.partStepsByWall.size(); ++p) {
    if (p > 0) out += ", ";
    appendFlowSequence(out, std::vector<long>(e.partStepsByWall[p].begin(), e.partStepsByWall[p].end()));
  }
  out += ']';
  if (!e.partStepsByWall.empty()) {
    out += ", passed_steps_by_wall: ";
    appendFlowSequence(out, std::vector<long>(e.passedStepsByWall.begin(), e.passedStepsByWall.end()));
  }
  if (!pictureTrace.empty()) out += ", picture_trace: " + quoted(pictureTrace) + ", trace_stride: " + std::to_string(e.trace.stride);
  return out + "}\n";
}

std::filesystem::path checkpointFilesFor(const std::filesystem::path& outDir) {
  std::filesystem::path p = checkpointPathFor(outDir);
  return p.replace_extension(".files");
}

std::filesystem::path checkpointGenerationsFor(const std::filesystem::path& outDir) {
  std::filesystem::path p = checkpointPathFor(outDir);
  return p.replace_extension(".generations.csv");
}

EvolutionCheckpointWriter::EvolutionCheckpointWriter(const std::filesystem::path& outDir)
    : m_checkpoint(checkpointPathFor(outDir)), m_generations(checkpointGenerationsFor(outDir)) {}

EvolutionCheckpointWriter::~EvolutionCheckpointWriter() {
  if (m_fd >= 0) ::close(m_fd);
}

void EvolutionCheckpointWriter::write(const Checkpoint& c) {
  const auto fail = [&](const char* what) { throw std::runtime_error(m_generations.string() + ": cannot " + what + ": " + std::strerror(errno)); };
  if (m_fd < 0) {
    // The first write of this process (a new run, or one resumed from an earlier checkpoint of
    // it): every generation done, under a temporary name renamed into place, so the earlier
    // checkpoint's file stays whole until this one replaces it.
    std::string all(kGenerationsFileHeader);
    for (const evolution::GenerationStats& g : c.generations) all += generationLine(g);
    writeFileAtomically(m_generations, all);
    m_fd = ::open(m_generations.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (m_fd < 0) fail("open");
    m_lines = c.generations.size();
    m_bytes = all.size();
  } else {
    std::string more;
    for (std::size_t i = m_lines; i < c.generations.size(); ++i) more += generationLine(c.generations[i]);
    if (::write(m_fd, more.data(), more.size()) != static_cast<ssize_t>(more.size())) fail("append");
    if (::fsync(m_fd) != 0) fail("sync");
    m_lines = c.generations.size();
    m_bytes += more.size();
  }
  if (m_head.empty()) m_head = checkpointHeadYaml(c);
  writeFileAtomically(m_checkpoint, checkpointYaml(c, {}, GenerationsFile{m_generations.filename().string(), m_bytes}, &m_head));
}

std::filesystem::path checkpointPathFor(const std::filesystem::path& outDir) {
  std::filesystem::path dir = std::filesystem::absolute(outDir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "out/" is the folder "out"
  return dir.parent_path() / (dir.filename().string() + ".checkpoint.yaml");
}

std::string checkpointHeadYaml(const Checkpoint& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "gnplab-checkpoint";
  out << YAML::Key << "version" << YAML::Value << kCheckpointFormatVersion;
  out << YAML::Key << "gnplab" << YAML::Value << std::string(kGnplabVersion);
  out << YAML::Key << "scenario_source" << YAML::Value << c.scenarioSource;
  out << YAML::Key << "scenario" << YAML::Value << YAML::Literal << c.scenarioYaml;
  out << YAML::Key << "inputs" << YAML::Comment("files the run read besides its scenario, as they were when it started")
      << YAML::Value << YAML::BeginSeq;
  for (const InputFile& f : c.inputs) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "path" << YAML::Value << YAML::DoubleQuoted << f.path << YAML::Key << "bytes"
        << YAML::Value << f.bytes << YAML::Key << "digest" << YAML::Value << digestText(f.digest) << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error("cannot write the checkpoint: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

std::string checkpointYaml(const Checkpoint& c, std::span<const std::string> episodeLines, const std::optional<GenerationsFile>& generations,
                           const std::string* head) {
  // The head and the rest are two block mappings at the top level, written one after the other:
  // together one mapping. A writer of many checkpoints renders the head (the resolved scenario,
  // the longest part) once.
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "kind" << YAML::Value << (c.training ? "training" : "evolution");
  if (c.training) out << YAML::Key << "wall_time_s" << YAML::Value << yamlNumber(c.wallTimeS);
  if (!c.training) emitEvolution(out, c, generations);
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error("cannot write the checkpoint: " + out.GetLastError());
  const std::string rest = std::string(out.c_str()) + "\n";
  // A training checkpoint's own keys follow as text, in the same top-level block mapping.
  return (head ? *head : checkpointHeadYaml(c)) + rest + (c.training ? trainingYaml(*c.training, episodeLines) : populationYaml(c));
}

Checkpoint readCheckpoint(const std::string& path, Scenario* scenarioRead) {
  const ConfigNode root = ConfigNode::loadFile(path);
  if (root.has("version") && root.text("format", "") == "gnplab-checkpoint" && root.integer("version", 0, 0, 1000) == 1) {
    root.fail("version", "a checkpoint of an earlier gnplab (version 1), whose chapter 5 fitness left the steps of judgment cycles "
                         "unscored and whose hill climbing ran at generations 1, 6, 11, ...: it would resume under other rules, so "
                         "it cannot be resumed; run the scenario again");
  }
  requireFileFormat(root, "gnplab-checkpoint", kCheckpointFormatVersion, "checkpoint");
  (void)root.text("gnplab", "");
  Checkpoint c;
  root.require("scenario");
  c.scenarioSource = root.text("scenario_source", "");
  c.scenarioYaml = root.text("scenario", "");
  // Everything below is checked against the run's own scenario, so that what does not fit it is
  // refused here, located, rather than deep inside the resumed run.
  Scenario scenario = parseScenario(c.scenarioYaml, path + " (scenario)");
  c.inputs = readInputs(root, scenario);
  const std::string kind = root.text("kind", "evolution");
  if (kind != "evolution" && kind != "training") root.fail("kind", "expected evolution or training");
  if ((kind == "training") == scenario.evolution.has_value()) {
    root.fail("kind", std::string(kind == "training" ? "a training" : "an evolution") + " checkpoint, but its scenario " +
                          (scenario.evolution ? "evolves" : "does not evolve"));
  }
  if (kind == "training") {
    c.wallTimeS = root.number("wall_time_s", 0.0, 0.0, 1e12);
    c.training = readTraining(root, scenario);
    root.finish();
    if (scenarioRead) *scenarioRead = std::move(scenario);
    return c;
  }
  const EvolutionSettings& evolution = *scenario.evolution;
  const gnp::NodeLibrary& library = *scenario.controller.gnp->library;
  root.require("generations_done");
  c.state.generation = static_cast<int>(root.integer("generations_done", 0, 1, evolution.generation.generations - 1));
  c.worldSteps = readCount(root, "world_steps");
  c.wallTimeS = root.number("wall_time_s", 0.0, 0.0, 1e12);
  // The generations: in the file beside the checkpoint that `generations` names (as gnplab
  // writes them), or listed inline (checkpoints before that file, and checkpointYaml without one).
  root.require("generations");
  const ConfigNode generations = root.child("generations");
  std::vector<ConfigNode> listed;
  if (generations.isMap()) {
    generations.require("file");
    generations.require("bytes");
    const std::string name = readFileName(generations.child("file"));
    const auto bytes = static_cast<std::uintmax_t>(generations.integer("bytes", 0, 0, kMaxCount));
    generations.finish();
    c.generations = readGenerationsFile((std::filesystem::path(path).parent_path() / name).string(), bytes);
  } else {
    listed = root.sequence("generations");
  }
  for (const ConfigNode& g : listed) {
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
    if (g.has("cache_hits")) s.cacheHits = readCount(g, "cache_hits");
    g.finish();
    if (s.generation != static_cast<int>(c.generations.size()) + 1) g.fail("generation", "expected " + std::to_string(c.generations.size() + 1));
    c.generations.push_back(s);
  }
  if (c.generations.size() != static_cast<std::size_t>(c.state.generation)) {
    root.fail("generations", "expected the figures of the " + std::to_string(c.state.generation) + " generations done");
  }
  const auto population = static_cast<std::size_t>(evolution.generation.populationSize());
  for (const ConfigNode& f : root.sequence("faults")) {
    if (!f.isMap()) f.failHere("expected a mapping {generation, index, hill_climbing, message}");
    evolution::EvaluationFault fault;
    fault.generation = static_cast<std::uint64_t>(f.integer("generation", 0, 1, c.state.generation));
    f.require("index");
    fault.index = static_cast<std::size_t>(f.integer("index", 0, 0, kMaxCount));
    fault.hillClimbing = f.flag("hill_climbing", false);
    fault.message = f.text("message", "");
    f.finish();
    c.faults.push_back(std::move(fault));
  }
  root.require("population");
  const std::vector<ConfigNode> individuals = root.sequence("population");
  if (individuals.size() != population) {
    root.fail("population", "holds " + std::to_string(individuals.size()) + " individuals; the scenario's population has " +
                                std::to_string(population));
  }
  for (const ConfigNode& item : individuals) {
    if (!item.isMap()) item.failHere("expected a mapping {known, connections, q}");
    gnp::Individual ind;
    const bool known = item.flag("known", false);
    if (known) item.require("fitness");
    c.state.known.push_back(known);
    c.state.knownFitness.push_back(known ? readFinite(item.child("fitness"), true) : 0.0);
    item.require("connections");
    for (const ConfigNode& t : item.sequence("connections")) {
      const double v = t.asNumber(0, std::numeric_limits<int>::max());
      if (v != std::floor(v)) t.failHere("expected a node number");
      ind.connections.push_back(static_cast<int>(v));
    }
    for (const ConfigNode& q : item.sequence("q")) ind.q.push_back(readFinite(q));
    if (item.has("nodes")) {
      std::vector<gnp::NodeGene> genes;
      for (const ConfigNode& n : item.sequence("nodes")) {
        if (!n.isMap()) n.failHere("expected a mapping {kind, functions, execution_steps, values}");
        gnp::NodeGene g;
        g.kind = static_cast<gnp::NodeKind>(n.integer("kind", 0, 0, 2));
        for (const ConfigNode& f : n.sequence("functions")) g.functions.push_back(static_cast<int>(readCountItem(f)));
        g.executionSteps = static_cast<int>(n.integer("execution_steps", 1, 1, 1000000));
        for (const ConfigNode& v : n.sequence("values")) g.values.push_back(readFinite(v));
        n.finish();
        genes.push_back(std::move(g));
      }
      try {
        ind.nodes = library.withNodes(std::move(genes));
      } catch (const std::invalid_argument& e) {
        item.fail("nodes", std::string("not a node list of the scenario's functions: ") + e.what());
      }
    }
    try {
      gnp::checkIndividual(ind, library);
    } catch (const std::invalid_argument& e) {
      item.failHere(std::string("does not fit the scenario's node list: ") + e.what());
    }
    item.finish();
    c.state.population.push_back(std::move(ind));
  }
  root.finish();
  if (scenarioRead) *scenarioRead = std::move(scenario);
  return c;
}

}  // namespace gnplab
