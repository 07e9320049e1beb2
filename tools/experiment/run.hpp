#pragma once
/// A run of a scenario: its environments in order (learning carries over), then its held-out
/// test environments, and what it measured (the files it leaves: report/run_report.hpp).
#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/artefact.hpp"
#include "sim/episode_result.hpp"
#include "tools/scenario/checkpoint_file.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {

/// A stop asked for while a run was finishing what it had done (its held-out tests, its
/// pictures): the run ends at once, without its outputs. A training run has written a
/// checkpoint of all its training episodes first, so a resume runs only the tests again.
struct RunStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunResult {
  std::vector<EpisodeResult> episodes;  ///< the environments in order, then the test environments
  std::vector<Artefact> artefacts;      ///< what the controller learned (after every episode)
  LearnedState learned;                 ///< the same as the controller keeps it: a fresh one restored with it acts as this one ended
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
  /// EpisodeResult::passedStepsByWall summed likewise.
  std::array<long, 1 + kWallCount> passedStepsByWall(bool test) const;
  /// The windows of the training episodes one after another, numbered by the step of the run
  /// (a learner's episodes continue one learning run: Figures 4.6 and 4.8 over all of them).
  std::vector<SpanMetrics> trainingWindows() const;

 private:
  MetricValues mean(bool test, SpanMetrics EpisodeResult::*span) const;
};

/// What a run keeps of its steps besides the metrics.
struct RunRecording {
  bool keepTraces = true;              ///< each episode's (bounded) trace in EpisodeResult::trace
  /// ... but of the training episodes only those a trace image draws (shownLayers: at most 8),
  /// so that memory and checkpoints stay small however many episodes a run has.
  bool onlyDrawnTraces = false;
  std::filesystem::path traceFolder;   ///< stream every step of each episode as CSV into this folder
  /// Asked before each training episode and every 256 steps of one; true ends the training
  /// there (the episode cut short is kept as far as it ran; RunResult::interrupted) and the
  /// run goes on with its tests. Asked in the tests too, when the training ran to its end: true
  /// there ends the run (RunStopped).
  std::function<bool()> stopRequested{};
  /// A stop in a training episode ends the run too (RunStopped), instead of going on with the
  /// tests: for a run that is itself the end of a longer one (an evolution's chosen individual).
  bool stopEndsRun = false;
};

/// The file name of an episode's streamed trace: trace.csv for a run of one episode, else
/// trace_ENV.csv or test_trace_ENV.csv.
std::string episodeTraceFileName(const Scenario& scenario, const Environment& env, bool test);

/// A training run's checkpoints: written between training episodes, where the world is reset and
/// the controller's learned state is all that carries over (an episode is never resumed midway:
/// Box2D's contact state cannot be restored exactly).
struct TrainingControl {
  /// Write a checkpoint after the first training episode that ends at or past each multiple of
  /// this many training steps (0: only when stopped).
  long checkpointSteps = 0;
  /// Writes one: the progress (episodes without their traces) and the episodes themselves, whose
  /// traces the writer may keep. A stopped run writes the progress before the episode cut short.
  std::function<void(const TrainingProgress&, std::span<const EpisodeResult>, double wallTimeS)> writeCheckpoint;
  /// Go on after this checkpoint's episodes (their picture traces loaded by the caller, their
  /// streamed files back in recording.traceFolder).
  const Checkpoint* resumeFrom = nullptr;
};

/// Run the scenario on its backend with a fresh controller. Learning carries over from one
/// environment to the next; test episodes neither learn nor stop at the termination rule. Memory does not grow with the number
/// of steps. An error names the environment and the step (learning that diverged, a file that
/// cannot be written).
RunResult runScenario(const Scenario& scenario, const RunRecording& recording = {}, const TrainingControl& control = {});

/// The same with a given controller (an evolved individual); `training` false runs only the
/// test environments. A controller made of parts also gets a node log beside each trace
/// (nodes.csv, nodes_ENV.csv, test_nodes_ENV.csv: step, node, function, kind — processing, or
/// judgment_cycle for a step that passed when a judgment cycle hit max_judgments, its node and
/// function those of the node in charge before it).
RunResult runController(const Scenario& scenario, Controller& controller, const RunRecording& recording, bool training,
                        const TrainingControl& control = {});

}  // namespace gnplab
