#include "tools/experiment/run.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>

#include "render/picture_config.hpp"
#include "sim/csv.hpp"
#include "sim/random.hpp"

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
  bool passed;  ///< the step passed in a judgment cycle: the part is the one in charge before it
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
    nodes.emplace(files.nodes, "step,node,function,kind", [&partNames](std::string& out, const PartRow& r) {
      out += std::to_string(r.step);
      out += ',';
      out += std::to_string(r.part);
      out += ',';
      if (r.part >= 0) out += partNames[static_cast<std::size_t>(r.part)];
      out += r.passed ? ",judgment_cycle\n" : r.part >= 0 ? ",processing\n" : ",\n";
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
      const bool passed = controller.stepPassed();
      if (nodes) nodes->add({v.state.step, controller.partInCharge(), passed});
      if (const int part = controller.partInCharge(); part >= 0 || passed) {
        const auto wall = static_cast<std::size_t>(v.after.wallDistanceCm < scenario.metrics.inChargeNearWallCm ? wallNumber(v.after.nearestWall) : 0);
        ++(passed ? out.passedStepsByWall : out.partStepsByWall[static_cast<std::size_t>(part)])[wall];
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
  result.learned = controller.learnedState();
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

std::array<long, 1 + kWallCount> RunResult::passedStepsByWall(bool test) const {
  std::array<long, 1 + kWallCount> sum{};
  for (const EpisodeResult& e : episodes) {
    if (e.test != test) continue;
    for (std::size_t w = 0; w < sum.size(); ++w) sum[w] += e.passedStepsByWall[w];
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

}  // namespace gnplab
