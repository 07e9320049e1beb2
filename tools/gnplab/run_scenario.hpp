#pragma once
/// `gnplab run`: one scenario — its environments in order, then its held-out test
/// environments — and the numbers and files it leaves.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/artefact.hpp"
#include "sim/episode.hpp"
#include "sim/metrics.hpp"
#include "sim/trace.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {

/// One episode of a run.
struct EpisodeResult {
  std::string environment;  ///< the environment's name
  bool test = false;        ///< a held-out test episode (measured, not learned from)
  EpisodeEnd end;           ///< steps run, and whether the termination rule ended it
  Trace trace;  ///< for pictures: every step, or every k-th of a long episode (see TraceRecorder)
  SpanMetrics total;
  SpanMetrics late;                  ///< from metrics.late_from_step on
  std::vector<SpanMetrics> windows;  ///< when metrics.window_steps > 0
  /// A controller made of parts: per part, the steps it was in charge with the robot near no
  /// wall ([0]) or within metrics.wall_close_cm of Wall k ([k]); empty for other controllers.
  std::vector<std::array<long, 1 + kWallCount>> partStepsByWall;
};

struct RunResult {
  std::vector<EpisodeResult> episodes;  ///< the environments in order, then the test environments
  std::vector<Artefact> artefacts;      ///< what the controller learned (after every episode)
  std::vector<std::filesystem::path> traceFiles;  ///< the trace CSV files streamed during the run
  double wallTimeS = 0.0;               ///< time of the episodes themselves, s
  double trainingWallTimeS = 0.0;       ///< the part of it spent on the training (non-test) episodes
  bool interrupted = false;             ///< the training stopped on request before its end

  /// World steps simulated (in the training episodes only: `training`).
  long steps() const;
  long trainingSteps() const;
  /// The mean of each metric over the training (test = false) or test episodes.
  MetricValues meanTotal(bool test) const { return mean(test, &EpisodeResult::total); }
  MetricValues meanLate() const { return mean(false, &EpisodeResult::late); }  ///< over the training episodes
  /// partStepsByWall summed over the test (or training) episodes; empty without parts.
  std::vector<std::array<long, 1 + kWallCount>> partStepsByWall(bool test) const;
  /// The windows of the training episodes one after another, numbered by the step of the run
  /// (a learner's episodes continue one learning run: Figures 4.6 and 4.8 over all of them).
  std::vector<SpanMetrics> trainingWindows() const;

 private:
  MetricValues mean(bool test, SpanMetrics EpisodeResult::*span) const;
};

/// What a run keeps of its steps besides the metrics.
struct RunRecording {
  bool keepTraces = true;              ///< each episode's (bounded) trace in EpisodeResult::trace
  std::filesystem::path traceFolder;   ///< stream every step of each episode as CSV into this folder
  /// Asked before each training episode and every 256 steps of one; true ends the training
  /// there (the episode cut short is kept as far as it ran; RunResult::interrupted) and the
  /// run goes on with its tests.
  std::function<bool()> stopRequested{};
};

/// Run the scenario on its backend with a fresh controller. Learning carries over from one
/// environment to the next; test episodes neither learn nor stop at the termination rule. Memory does not grow with the number
/// of steps. An error names the environment and the step (learning that diverged, a file that
/// cannot be written).
RunResult runScenario(const Scenario& scenario, const RunRecording& recording = {});

/// The same with a given controller (an evolved individual); `training` false runs only the
/// test environments. A controller made of parts also gets a node log beside each trace
/// (nodes.csv, nodes_ENV.csv, test_nodes_ENV.csv: step, node, function).
RunResult runController(const Scenario& scenario, Controller& controller, const RunRecording& recording, bool training);

/// The fields every summary.json opens with: format and gnplab versions, scenario and its
/// file, backend, controller.
nlohmann::ordered_json summaryJsonHead(const Scenario& scenario);
/// Every metric by its kSpanMetrics name: null when it has no value, counts as integers.
nlohmann::ordered_json metricsJson(const MetricValues& values);
/// summary.json text.
std::string summaryJson(const Scenario& scenario, const RunResult& result);
/// summary.json's `episodes`: per environment its name, test, steps, terminated, metrics,
/// late_metrics and (training, with windows) its windows.
nlohmann::ordered_json episodesJson(const Scenario& scenario, const RunResult& result);
/// A learned table's coverage: per state its id, name, steps spent there and their fraction.
std::string stateVisitsCsv(const QTableArtefact& table);
/// The per-window metrics of the training episodes as CSV.
std::string windowsCsv(const RunResult& result);

/// Write the numeric outputs the scenario asks for into `outDir` (an OutputFolder's staging
/// folder), and scenario.resolved.yaml. Returns the files written, the streamed traces first.
std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir);

}  // namespace gnplab
