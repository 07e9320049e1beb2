#include "tools/gnplab/run_scenario.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <nlohmann/json.hpp>

#include "render/trace_image.hpp"
#include "sim/csv.hpp"
#include "sim/number_text.hpp"
#include "sim/random.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/q_table_file.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab {

namespace {

/// Rows streamed to a CSV file while the episode runs: rows are gathered in a fixed block and
/// written a block at a time, so memory stays bounded however long the episode, and the step
/// loop neither allocates nor does I/O but once per block.
template <class Row>
class CsvStream {
 public:
  static constexpr std::size_t kBlockRows = 1 << 15;
  using Append = std::function<void(std::string&, const Row&)>;  ///< called once per row, per block

  CsvStream(const std::filesystem::path& path, std::string_view header, Append append)
      : m_path(path), m_file(std::fopen(path.c_str(), "wb")), m_append(std::move(append)) {
    if (m_file == nullptr) fail("create");
    m_rows.reserve(kBlockRows);
    m_text.reserve(kBlockRows * 200);
    m_text.assign(header).push_back('\n');
  }
  ~CsvStream() {
    if (m_file != nullptr) std::fclose(m_file);
  }
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;

  void add(const Row& row) {
    m_rows.push_back(row);
    if (m_rows.size() == kBlockRows) writeBlock();
  }
  /// Write what is left and close; throws naming the file on any error.
  void close() {
    writeBlock();
    std::FILE* f = std::exchange(m_file, nullptr);
    if (std::fclose(f) != 0) fail("write");
  }

 private:
  void writeBlock() {
    for (const Row& r : m_rows) m_append(m_text, r);
    m_rows.clear();
    if (std::fwrite(m_text.data(), 1, m_text.size(), m_file) != m_text.size()) fail("write");
    m_text.clear();
  }
  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(m_path.string() + ": cannot " + what + ": " + std::strerror(errno));
  }

  std::filesystem::path m_path;
  std::FILE* m_file;
  Append m_append;
  std::vector<Row> m_rows;
  std::string m_text;
};

/// A node-log row: the step and the part of the controller in charge.
struct PartRow {
  long step;
  int part;
};

constexpr long kStopCheckSteps = 256;  ///< how often a long episode asks whether to stop (about 50 µs)

/// The files an episode streams: its trace and, for a controller made of parts, its node log.
struct EpisodeFiles {
  std::filesystem::path trace;
  std::filesystem::path nodes;
};

/// `stopRequested` (may be empty) is asked every kStopCheckSteps steps; true ends the episode there.
EpisodeResult runEpisodeOf(World& world, Controller& controller, const Environment& env, const Scenario& scenario,
                           bool test, std::uint64_t seed, const EpisodeFiles& files, bool keepTrace,
                           const std::function<bool()>& stopRequested) {
  world.reset(env.start);
  controller.reset(seed);
  std::optional<CsvStream<TraceRow>> csv;
  if (!files.trace.empty()) csv.emplace(files.trace, kTraceCsvHeader, &appendTraceCsvRow);
  std::optional<CsvStream<PartRow>> nodes;
  std::vector<std::string> partNames;
  if (!files.nodes.empty()) {
    for (int i = 0; i < controller.partCount(); ++i) partNames.push_back(csvField(controller.partName(i)));
    nodes.emplace(files.nodes, "step,node,function", [&partNames](std::string& out, const PartRow& r) {
      out += std::to_string(r.step);
      out += ',';
      out += std::to_string(r.part);
      out += ',';
      if (r.part >= 0) out += partNames[static_cast<std::size_t>(r.part)];
      out += '\n';
    });
  }
  TraceRecorder trace(keepTrace ? env.steps : 0);
  MetricsAccumulator metrics(scenario.metrics, env.steps);
  const auto record = [&](const WorldState& state, const WheelCommand& command) {
    const TraceRow row = traceRow(state, command);
    if (csv) csv->add(row);
    if (keepTrace) trace.add(row);
  };
  record(world.state(), WheelCommand{});
  // Test episodes are measured: no reward reaches the controller unless the task says its
  // method adapts online (test_reward), and they run their full length (the termination rule
  // shapes training; a test measures sustained behaviour).
  const RewardFunction reward = test && !scenario.task.testReward ? RewardFunction{} : scenario.task.reward;
  const TerminationRule termination = test ? TerminationRule{} : scenario.task.termination;
  EpisodeResult out;
  out.environment = env.name;
  out.test = test;
  out.partStepsByWall.assign(static_cast<std::size_t>(controller.partCount()), {});
  try {
    Rng placementRng = ballPlacementRng(seed);
    out.end = runEpisode(world, controller, env.steps, reward, termination, scenario.task.ballPlacement.forEpisode(test), placementRng,
                         [&](const StepView& v) -> bool {
      record(v.state, v.command);
      metrics.add(v.after, v.state);
      if (nodes) nodes->add({v.state.step, controller.partInCharge()});
      if (const int part = controller.partInCharge(); part >= 0) {
        const int wall = v.after.wallDistanceCm < scenario.metrics.inChargeNearWallCm ? wallNumber(v.after.nearestWall) : 0;
        ++out.partStepsByWall[static_cast<std::size_t>(part)][static_cast<std::size_t>(wall)];
      }
      return !(stopRequested && v.state.step % kStopCheckSteps == 0 && stopRequested());
    });
  } catch (const PhysicsFault& e) {  // keeps its type: an evolution skips such an individual
    throw PhysicsFault(e.step(), (test ? "test environment '" : "environment '") + env.name + "': " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error((test ? "test environment '" : "environment '") + env.name + "', step " +
                             std::to_string(world.state().step) + ": " + e.what());
  }
  if (csv) csv->close();
  if (nodes) nodes->close();
  metrics.finish();
  if (keepTrace) out.trace = trace.take();
  out.total = metrics.total();
  out.late = metrics.late();
  out.windows = metrics.windows();
  return out;
}

}  // namespace

std::string episodeTraceFileName(const Scenario& scenario, const Environment& env, bool test) {
  if (scenario.task.environments.size() + scenario.task.testEnvironments.size() == 1) return "trace.csv";
  return (test ? "test_trace_" : "trace_") + env.name + ".csv";
}

RunResult runScenario(const Scenario& scenario, const RunRecording& recording, const TrainingControl& control) {
  const std::unique_ptr<Controller> controller = scenario.controller.make();
  return runController(scenario, *controller, recording, true, control);
}

RunResult runController(const Scenario& scenario, Controller& controller, const RunRecording& recording, bool training,
                        const TrainingControl& control) {
  const std::unique_ptr<World> world = makeWorld(scenario.world);
  RunResult result;
  const auto t0 = std::chrono::steady_clock::now();
  double earlierWallTimeS = 0.0;  // a resumed run's training time before its checkpoint
  std::size_t done = 0;           // training episodes done (those of the checkpoint resumed from)
  if (const Checkpoint* c = control.resumeFrom) {
    controller.restoreLearnedState(c->training->learned);
    result.episodes = c->training->episodes;
    for (const std::string& f : c->training->files) result.traceFiles.push_back(recording.traceFolder / f);
    done = result.episodes.size();
    earlierWallTimeS = c->wallTimeS;
  }
  const auto elapsed = [&] { return earlierWallTimeS + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // A checkpoint of the first `episodes` training episodes, the controller as it was after them
  // and the first `files` trace files (theirs).
  const bool checkpoints = training && control.writeCheckpoint;
  std::size_t checkpointed = done;  // the training episodes the last checkpoint holds
  const auto writeCheckpoint = [&](std::size_t episodes, LearnedState learned, std::size_t files) {
    checkpointed = episodes;
    TrainingProgress p;
    p.learned = std::move(learned);
    for (std::size_t i = 0; i < episodes; ++i) {
      EpisodeResult e = result.episodes[i];
      e.trace = Trace{{}, e.trace.stride};
      p.episodes.push_back(std::move(e));
    }
    for (std::size_t i = 0; i < files; ++i) p.files.push_back(result.traceFiles[i].filename().string());
    control.writeCheckpoint(p, std::span<const EpisodeResult>(result.episodes.data(), episodes), elapsed());
  };
  LearnedState learnedAtStart;  // of the current episode: what a stop inside it saves
  long stepsDone = result.trainingSteps();
  std::uint64_t index = training ? done : scenario.task.environments.size();
  const std::vector<std::size_t> drawn = shownLayers(scenario.task.environments.size());
  const auto keepsTrace = [&](bool test) {
    const std::size_t i = index;  // the training episode's place among the environments
    return recording.keepTraces && (test || !recording.onlyDrawnTraces || std::find(drawn.begin(), drawn.end(), i) != drawn.end());
  };
  const auto runAll = [&](std::span<const Environment> environments, bool test) {
    for (const Environment& env : environments) {
      const std::size_t filesAtStart = result.traceFiles.size();
      if (!test && recording.stopRequested && recording.stopRequested()) {
        result.interrupted = true;
        if (checkpoints) writeCheckpoint(result.episodes.size(), controller.learnedState(), filesAtStart);
        break;
      }
      if (checkpoints && !test) learnedAtStart = controller.learnedState();
      EpisodeFiles files;
      if (!recording.traceFolder.empty()) {
        const std::string name = episodeTraceFileName(scenario, env, test);
        files.trace = recording.traceFolder / name;
        result.traceFiles.push_back(files.trace);
        if (controller.partCount() > 0) {
          std::string nodesName = name;
          nodesName.replace(nodesName.find("trace"), 5, "nodes");
          files.nodes = recording.traceFolder / nodesName;
          result.traceFiles.push_back(files.nodes);
        }
      }
      // Episode k of the run draws from its own stream of the run seed. A test runs on a copy:
      // whatever it does to the controller is not kept, and tests do not depend on each other.
      const std::unique_ptr<Controller> copy = test ? controller.clone() : nullptr;
      if (copy) copy->setTesting(true);
      const bool keepTrace = keepsTrace(test);
      // A training run stopped early still runs its tests (they measure what it learned); a run
      // stopped in its tests ends at once.
      const bool stoppable = !test || !result.interrupted;
      result.episodes.push_back(runEpisodeOf(*world, test ? *copy : controller, env, scenario, test, deriveSeed(scenario.seed, {index++}),
                                             files, keepTrace, stoppable ? recording.stopRequested : std::function<bool()>{}));
      if (result.episodes.back().end.stopped && (test || recording.stopEndsRun)) {
        throw RunStopped(test ? "during the held-out test " + env.name : "during the episode " + env.name);
      }
      if (result.episodes.back().end.stopped) {  // a training episode cut short: the tests still run
        result.interrupted = true;
        if (checkpoints) writeCheckpoint(result.episodes.size() - 1, std::move(learnedAtStart), filesAtStart);
        break;
      }
      if (test) continue;
      const long before = std::exchange(stepsDone, stepsDone + result.episodes.back().end.steps);
      if (checkpoints && control.checkpointSteps > 0 && stepsDone / control.checkpointSteps > before / control.checkpointSteps) {
        writeCheckpoint(result.episodes.size(), controller.learnedState(), result.traceFiles.size());
      }
    }
  };
  if (training) runAll(std::span(scenario.task.environments).subspan(std::min(done, scenario.task.environments.size())), false);
  result.trainingWallTimeS = elapsed();
  // Training done: a checkpoint of all of it, unless the last one holds it already, so that a stop
  // in the tests, the outputs or the pictures loses none of it (its resume runs the tests only).
  if (checkpoints && !result.interrupted && checkpointed < result.episodes.size()) {
    writeCheckpoint(result.episodes.size(), controller.learnedState(), result.traceFiles.size());
  }
  runAll(scenario.task.testEnvironments, true);
  result.wallTimeS = elapsed();
  result.artefacts = controller.artefacts();
  return result;
}

std::vector<std::array<long, 1 + kWallCount>> RunResult::partStepsByWall(bool test) const {
  std::vector<std::array<long, 1 + kWallCount>> sum;
  for (const EpisodeResult& e : episodes) {
    if (e.test != test) continue;
    sum.resize(e.partStepsByWall.size());
    for (std::size_t p = 0; p < e.partStepsByWall.size(); ++p) {
      for (std::size_t w = 0; w < sum[p].size(); ++w) sum[p][w] += e.partStepsByWall[p][w];
    }
  }
  return sum;
}

std::vector<SpanMetrics> RunResult::trainingWindows() const {
  std::vector<SpanMetrics> out;
  long before = 0;  // training steps of the earlier episodes
  for (const EpisodeResult& e : episodes) {
    if (e.test) continue;
    for (SpanMetrics w : e.windows) {
      w.startStep += before;
      out.push_back(w);
    }
    before += e.end.steps;
  }
  return out;
}

long RunResult::steps() const {
  long n = 0;
  for (const EpisodeResult& e : episodes) n += e.end.steps;
  return n;
}

long RunResult::trainingSteps() const {
  long n = 0;
  for (const EpisodeResult& e : episodes) n += e.test ? 0 : e.end.steps;
  return n;
}

MetricValues RunResult::mean(bool test, SpanMetrics EpisodeResult::*span) const {
  std::vector<MetricValues> spans;
  for (const EpisodeResult& e : episodes) {
    if (e.test == test) spans.push_back(metricValues(e.*span));
  }
  return meanMetrics(spans);
}

namespace {

using Json = nlohmann::ordered_json;

Json spanJson(const SpanMetrics& m) {
  Json j = {{"start_step", m.startStep}, {"steps", m.steps}};
  j.update(metricsJson(metricValues(m)));
  return j;
}

}  // namespace

nlohmann::ordered_json metricsJson(const MetricValues& values) {
  Json j = Json::object();
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) {
      j[std::string(kSpanMetrics[i].name)] = nullptr;
    } else if (kSpanMetrics[i].integer && v == std::floor(v)) {
      j[std::string(kSpanMetrics[i].name)] = static_cast<long long>(v);
    } else {
      j[std::string(kSpanMetrics[i].name)] = v;
    }
  }
  return j;
}

nlohmann::ordered_json summaryJsonHead(const Scenario& scenario) {
  Json j;
  j["format_version"] = 2;
  j["gnplab_version"] = kGnplabVersion;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.sourcePath;
  j["backend"] = backendName(scenario.world.backend);
  j["controller"] = scenario.controller.type;
  return j;
}

std::string summaryJson(const Scenario& scenario, const RunResult& result) {
  Json j = summaryJsonHead(scenario);
  j["reward"] = rewardName(scenario.task.reward.kind);
  j["seed"] = scenario.seed;
  j["interrupted"] = result.interrupted;  // the training stopped early on SIGINT or SIGTERM
  j["steps"] = result.steps();
  // How it ran, apart from what it computed: the one part of the file that differs between two
  // runs of the same scenario and seed.
  j["execution"] = {{"wall_time_s", result.wallTimeS},
                    {"steps_per_second", result.wallTimeS > 0 ? static_cast<double>(result.steps()) / result.wallTimeS : 0.0}};
  j["metrics"] = metricsJson(result.meanTotal(false));
  j["late_metrics"] = metricsJson(result.meanLate());
  if (!scenario.task.testEnvironments.empty()) j["test_metrics"] = metricsJson(result.meanTotal(true));
  j["episodes"] = episodesJson(scenario, result);
  // Invalid UTF-8 in a name is replaced, never written raw: the file stays JSON.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

nlohmann::ordered_json episodesJson(const Scenario& scenario, const RunResult& result) {
  Json episodes = Json::array();
  for (const EpisodeResult& e : result.episodes) {
    Json ej = {{"environment", e.environment}, {"test", e.test}, {"steps", e.end.steps}, {"terminated", e.end.terminated}};
    ej["metrics"] = spanJson(e.total);
    ej["late_metrics"] = spanJson(e.late);
    if (scenario.metrics.windowSteps > 0 && !e.test) {
      Json windows = Json::array();
      for (const SpanMetrics& w : e.windows) windows.push_back(spanJson(w));
      ej["window_steps"] = scenario.metrics.windowSteps;
      ej["windows"] = std::move(windows);
    }
    episodes.push_back(std::move(ej));
  }
  return episodes;
}

std::string stateVisitsCsv(const QTableArtefact& table) {
  long total = 0;
  for (long v : table.visits) total += v;
  std::string out = "state,name,visits,fraction\n";
  for (std::size_t s = 0; s < table.visits.size(); ++s) {
    out += std::to_string(s) + "," + csvField(table.states[s]) + "," + std::to_string(table.visits[s]);
    appendCsvNumber(out, total > 0 ? static_cast<double>(table.visits[s]) / static_cast<double>(total) : 0.0);
    out += '\n';
  }
  return out;
}

std::string windowsCsv(const RunResult& result) {
  std::string out = "environment,start_step,steps";
  for (const SpanMetricInfo& m : kSpanMetrics) out.append(",").append(m.name);
  out += '\n';
  for (const EpisodeResult& e : result.episodes) {
    if (e.test) continue;
    for (const SpanMetrics& w : e.windows) {
      out += csvField(e.environment) + "," + std::to_string(w.startStep) + "," + std::to_string(w.steps);
      for (double v : metricValues(w)) appendCsvNumber(out, v);
      out += '\n';
    }
  }
  return out;
}

std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written = result.traceFiles;
  const auto write = [&](const std::string& name, const std::string& content) {
    writeFileAtomically(outDir / name, content);
    written.push_back(outDir / name);
  };
  write("scenario.resolved.yaml", scenario.resolvedYaml);
  if (scenario.metrics.windowSteps > 0) write("windows.csv", windowsCsv(result));
  for (const Artefact& a : result.artefacts) {
    write(a.name + ".yaml", std::visit([](const auto& content) { return qTableYaml(content); }, a.content));
    const QTableArtefact& table = std::get<QTableArtefact>(a.content);
    if (!table.visits.empty()) write(a.name + "_visits.csv", stateVisitsCsv(table));
  }
  if (scenario.output.summaryJson) write("summary.json", summaryJson(scenario, result));
  return written;
}

}  // namespace gnplab
