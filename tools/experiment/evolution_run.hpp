#pragma once
/// `gnplab run` of a scenario with `evolution`: evolve the GNP controller's individuals on the
/// training environments, re-test the fittest on the held-out test environments, choose by that
/// measurement (never by fitness alone: thesis §2.4, §3.4, Table 3.5), and run the chosen one.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "controllers/gnp/gnp_controller.hpp"
#include "distributed/farm.hpp"
#include "controllers/gnp/individual.hpp"
#include "evolution/gnp_evolution.hpp"
#include "tools/experiment/run.hpp"
#include "tools/scenario/checkpoint_file.hpp"

namespace gnplab {

/// One of the fittest individuals, as re-tested.
struct TestedIndividual {
  int fitnessRank = 0;  ///< 1 = the fittest of the last generation
  std::size_t index = 0;
  double fitness = 0.0;
  MetricValues test{};  ///< mean over the test environments
  double score = 0.0;   ///< the choice measure (larger is better)
  gnp::Individual individual;
};

struct EvolutionResult {
  std::vector<evolution::GenerationStats> generations;
  std::vector<TestedIndividual> tested;  ///< ranked by the measurement, best first: the chosen one is tested[0]
  RunResult chosenRun;                   ///< the chosen individual on every environment (traces, node logs)
  double evolutionWallTimeS = 0.0;
  long worldSteps = 0;                   ///< of the evaluations during evolution (the cache's answers counted as simulated)
  long simulatedSteps = 0;               ///< of them simulated by this run (not restored, not the cache's)
  long cacheHits = 0;                    ///< evaluations the cache answered in this run
  long cacheBytes = 0;                   ///< the memory the cache held at the end
  long cacheRestarts = 0;                ///< times it was full and started again
  int threads = 1;                       ///< evaluator threads on each rank
  int ranks = 1;                         ///< MPI ranks the evaluations were spread over (1: none)
  distributed::Farm::Traffic traffic{};  ///< the messages of those evaluations (of this part of a resumed run)
  std::vector<evolution::EvaluationFault> faults;  ///< evaluations the physics guard stopped (skipped)
  bool interrupted = false;  ///< stopped on request before its last generation (generations.size() were run)
  /// Where the node count evolves: the last population's fitness, size (reachable nodes) and front
  /// (pareto.hpp; 0 the non-dominated), per individual. Empty otherwise.
  std::vector<double> finalFitness;
  std::vector<int> finalSizes;
  std::vector<int> finalFront;
};

/// Called after every generation (progress, generations.csv).
using GenerationCallback = std::function<void(const evolution::GenerationStats&)>;

/// What drives an evolution besides its progress: checkpoints, a resume, a stop.
struct EvolutionControl {
  int checkpointEvery = 0;  ///< write a checkpoint after every this many generations (0: never)
  std::function<void(const Checkpoint&)> writeCheckpoint;  ///< writes one (atomically)
  const Checkpoint* resumeFrom = nullptr;  ///< go on from here (a checkpoint of this scenario)
  /// Asked after every generation; true ends the evolution there (a checkpoint is written
  /// first), and the fittest so far are re-tested and the chosen one run as usual.
  std::function<bool()> stopRequested;
};

/// Evolve, re-test, choose, and run the chosen individual with `recording` (its traces and
/// node logs stream into recording.traceFolder). Resumed, the result equals the uninterrupted
/// run's in everything but the wall times.
EvolutionResult runEvolution(const Scenario& scenario, const RunRecording& recording, const GenerationCallback& onGeneration,
                             const EvolutionControl& control = {});

/// The controller `gnplab run` runs the scenario's environments with: a fresh one of the
/// scenario's type or, for a scenario that evolves, the individual evolved and chosen as
/// runEvolution chooses (`onGeneration` reports the evolution's progress).
struct ScenarioController {
  std::unique_ptr<Controller> controller;
  double evolutionWallTimeS = 0.0;  ///< what the evolution cost (0: none)
  long evolutionSteps = 0;
};
/// `stopRequested`: asked between generations of an evolution; true ends it (RunStopped).
ScenarioController scenarioController(const Scenario& scenario, const GenerationCallback& onGeneration = {},
                                      const std::function<bool()>& stopRequested = {});

/// A scenario's run and the same controller's held-out tests on another backend.
struct TransferredRun {
  RunResult source;       ///< the environments, then the tests, on the scenario's backend (as `gnplab run`)
  RunResult transferred;  ///< the tests only, on `other`, with the controller as it ended `source` (none without `other`)
  double trainingWallTimeS = 0.0;  ///< evolving and the training episodes: what the method cost to train
  long trainingSteps = 0;          ///< world steps of the same
};
/// `measuredOn` replaces the scenario's test environments in both runs (an evolution still
/// chooses its individual on the scenario's own: the measurement stays held out).
TransferredRun runAndTransfer(const Scenario& scenario, std::optional<Backend> other, const RunRecording& recording,
                              const GenerationCallback& onGeneration = {}, const std::vector<Environment>* measuredOn = nullptr);

/// The scenario's GNP controller running `individual`.
gnp::GnpController controllerFor(const Scenario& scenario, const gnp::Individual& individual);
/// The choice measure of test metrics (larger is better).
double choiceScore(ChoiceMeasure measure, const MetricValues& test);

}  // namespace gnplab
