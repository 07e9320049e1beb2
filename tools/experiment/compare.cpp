#include "tools/experiment/compare.hpp"

#include <nlohmann/json.hpp>

#include "controllers/replay_controller.hpp"
#include "sim/angles.hpp"
#include "sim/csv.hpp"
#include "sim/number_text.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

namespace {

using Json = nlohmann::ordered_json;

/// The scenario on another backend. A field assigned, not withOverrides: the copy may hold a task
/// changed in memory (a replay's environment) that its resolved YAML does not describe; it is
/// run here only, never written or checkpointed.
Scenario onBackend(const Scenario& scenario, Backend backend) {
  Scenario s = scenario;
  s.world.backend = backend;
  return s;
}

std::string name(Backend b) { return std::string(backendName(b)); }

std::size_t slot(Backend b) { return b == Backend::Kinematic ? 0 : 1; }

/// Pictures only: the compared runs keep their (bounded) traces, nothing streams to disk.
const RunRecording kKeepTraces{.keepTraces = true, .traceFolder = {}};

/// Keep the test episodes of a run that trained first: the compared ones.
void keepTests(RunResult& run) { std::erase_if(run.episodes, [](const EpisodeResult& e) { return !e.test; }); }

void measureDeviations(CompareResult& result, const CompareConfig& config) {
  const auto& a = result.runs[0].episodes;
  const auto& b = result.runs[1].episodes;
  for (std::size_t i = 0; i < a.size(); ++i) {
    result.deviations.push_back(traceDeviation(a[i].trace, b[i].trace));
    result.summaries.push_back(summarizeDeviation(result.deviations.back(), config.apartCm));
  }
}

}  // namespace

CompareResult compareController(const Scenario& scenario, const CompareConfig& config, const GenerationCallback& onGeneration) {
  RunRecording recording = kKeepTraces;
  recording.stopRequested = config.stopRequested;
  recording.stopEndsRun = true;
  CompareResult result;
  result.source = scenario.world.backend;
  const Backend other = otherBackend(result.source);
  const std::string what = scenario.evolution ? "individual evolved on " + std::string(backendName(result.source)) + " and chosen as `gnplab run` chooses"
                                              : scenario.controller.type + " controller";
  if (!scenario.task.testEnvironments.empty()) {
    TransferredRun run = runAndTransfer(scenario, other, recording, onGeneration);
    keepTests(run.source);
    result.runs[slot(result.source)] = std::move(run.source);
    result.runs[slot(other)] = std::move(run.transferred);
    result.basis = "The " + what + ", after the scenario's environments on " + name(result.source) + ", unchanged, on the held-out tests";
  } else {
    const ScenarioController initial = scenarioController(scenario, onGeneration, config.stopRequested);
    for (Backend b : kComparedBackends) {
      const std::unique_ptr<Controller> controller = initial.controller->clone();
      result.runs[slot(b)] = runController(onBackend(scenario, b), *controller, recording, true);
    }
    result.basis = "The scenario's environments from the same " + what + " on each backend (a learner learns on each)";
  }
  measureDeviations(result, config);
  return result;
}

CompareResult compareReplay(const Scenario& scenario, const Trace& recording, const std::string& name, const CompareConfig& config) {
  if (recording.rows.size() < 2) throw std::invalid_argument("the trace has no steps to replay");
  ReplayController replay(recordedCommands(recording));
  const TraceRow& first = recording.rows.front();
  Scenario s = scenario;
  Environment env;
  env.name = name;
  env.start.robotPosition = {first.robotX, first.robotY};
  env.start.robotHeadingDeg = first.headingDeg;
  env.start.robotSpeed = first.speed;
  env.start.ballPosition = {first.ballX, first.ballY};
  env.steps = recording.rows.back().step - first.step;
  // A trace holds no ball velocity: the scenario's environment that starts where the trace
  // does gives it (a rolling ball's start); any other trace starts with the ball at rest.
  // Within 0.001 cm and degrees: a Box2D trace records its start in single precision.
  const auto startsThere = [&](const Environment& e) {
    constexpr double kClose = 1e-3;
    return first.step == 0 && (e.start.robotPosition - env.start.robotPosition).norm() < kClose &&
           std::abs(normalizeDeg180(e.start.robotHeadingDeg - first.headingDeg)) < kClose &&
           (e.start.ballPosition - env.start.ballPosition).norm() < kClose;
  };
  const Environment* match = nullptr;
  for (const auto* list : {&scenario.task.environments, &scenario.task.testEnvironments}) {
    for (const Environment& e : *list) {
      if (!match && startsThere(e)) match = &e;
    }
  }
  if (match) env.start = match->start;
  s.task = TaskConfig{};
  s.task.environments = {env};
  CompareResult result;
  result.replay = true;
  result.source = scenario.world.backend;
  result.basis = "The " + std::to_string(env.steps) + " recorded wheel commands of " + name + ", replayed open loop from its first state";
  result.basis += match ? " (environment " + match->name + " of the scenario)" : " (the ball at rest: the trace matches no environment of the scenario)";
  for (Backend b : kComparedBackends) result.runs[slot(b)] = runController(onBackend(s, b), replay, kKeepTraces, true);
  measureDeviations(result, config);
  Trace rebased = recording;  // step numbers from 0, as the replays count them
  for (TraceRow& r : rebased.rows) r.step -= first.step;
  for (std::size_t k = 0; k < 2; ++k) {
    result.fromRecording[k] = summarizeDeviation(traceDeviation(result.runs[k].episodes.front().trace, rebased), config.apartCm);
  }
  result.recording = std::move(rebased);
  return result;
}

}  // namespace gnplab
