#pragma once
/// `gnplab sweep`: many seeded runs of one or more scenarios on one or both backends, run in
/// parallel (OpenMP, and the ranks of an MPI job: distributed::currentFarm()) with results that
/// do not depend on the thread or rank count, summarised as mean and spread of every metric of
/// kSpanMetrics.
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evolution/gnp_evolution.hpp"
#include "tools/experiment/run.hpp"

namespace gnplab {

struct SweepConfig {
  std::vector<Scenario> scenarios;  ///< each run is one of them with its seed and backend (see withOverrides)
  std::vector<Backend> backends;   ///< empty: each scenario's own backend
  int seeds = 10;                  ///< seeds first_seed .. first_seed + seeds − 1
  std::uint64_t firstSeed = 1;
  int threads = 0;                 ///< 0: OpenMP's default
  /// Also run each run's held-out tests, with the controller as it ended the run, on the other
  /// backend: trained on one, tested on both (the transfer table).
  bool transfer = false;
  /// Measure every scenario on this scenario's held-out test environments instead of its own
  /// (one suite for every method; its pitch must be theirs); evolutions still choose on their own.
  std::optional<Scenario> testsFrom;
  /// Asked before each run, between generations and every 256 steps: true ends the sweep
  /// (runSweep throws RunStopped once the runs under way have stopped).
  std::function<bool()> stopRequested;
  /// Called after each run (from the worker thread that ran it, one call at a time, in order):
  /// runs finished so far, of how many. It must not throw (it runs inside the parallel loop).
  std::function<void(long finished, long total)> onRunDone;
};

/// The scenario files of a sweep, read and checked (ConfigError), with `steps` overriding
/// run.steps and every environment's steps.
std::vector<Scenario> loadSweepScenarios(const std::vector<std::string>& paths, std::optional<long> steps = std::nullopt);

/// One run of the sweep.
struct SweepRun {
  std::size_t scenarioIndex = 0;     ///< which of SweepConfig::scenarios
  std::string scenario;              ///< its name
  Backend backend = Backend::Kinematic;
  std::uint64_t seed = 0;
  MetricValues total{};              ///< mean over the training episodes
  MetricValues late{};               ///< the same from metrics.late_from_step on
  std::optional<MetricValues> test;  ///< mean over the held-out test episodes, when there are any
  std::optional<MetricValues> transferTest;  ///< the same tests on the other backend (SweepConfig::transfer)
  long lateFromStep = 0;             ///< first step of the late span (of the first episode)
  std::vector<SpanMetrics> windows;  ///< of the first episode
  /// An evolving scenario's generations, in order (empty for one that does not evolve).
  std::vector<evolution::GenerationStats> generations;
  double wallTimeS = 0.0;
  double trainingWallTimeS = 0.0;  ///< evolving (if the scenario evolves) and the training episodes
  long trainingSteps = 0;          ///< world steps of the same
};

/// Mean and sample standard deviation over the values that exist (NaN skipped).
struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;
  int n = 0;  ///< how many values
};

/// The runs of one scenario on one backend: SweepResult::runs[firstRun, firstRun + runCount).
struct SweepGroup {
  std::size_t scenarioIndex = 0;
  std::string scenario;
  Backend backend = Backend::Kinematic;
  std::size_t firstRun = 0, runCount = 0;
  double trainingWallTimeS = 0.0;  ///< mean over the runs: evolving and the training episodes
  double trainingSteps = 0.0;      ///< mean over the runs: world steps of the same
  std::array<MeanSd, kSpanMetrics.size()> total{}, late{}, test{}, transferTest{};
  bool hasTest = false;
  bool hasTransfer = false;
  long windowSteps = 0;
  /// Of an evolving scenario, at its last generation: the best fitness and the mean of the
  /// three fittest (Figures 5.12, 5.13), over the seeds.
  MeanSd bestFitness{}, top3Fitness{};
};

struct SweepResult {
  std::vector<SweepRun> runs;      ///< in (scenario, backend, seed) order, whatever the threads
  std::vector<SweepGroup> groups;
  double wallTimeS = 0.0;
  int threads = 1;  ///< runs at a time on each rank
  int ranks = 1;    ///< MPI ranks the runs were spread over (1: none)

  std::span<const SweepRun> runsOf(const SweepGroup& g) const { return {runs.data() + g.firstRun, g.runCount}; }
};

/// Run everything, summarise. A scenario that evolves is evolved, and its chosen individual
/// run, as `gnplab run` does. Throws ConfigError for a tests_from scenario that cannot measure
/// them; an error in a run is rethrown after the parallel loop, naming the run (scenario,
/// backend, seed).
SweepResult runSweep(const SweepConfig& options);

MeanSd meanSd(const std::vector<double>& values);
/// The mean of a generation's three fittest (the top-3 fitness of Figures 5.12, 5.13).
double top3Mean(const evolution::GenerationStats& g);
/// An evolving run's best and top-3 fitness at its last generation (NaN for one that does not evolve).
double lastBestFitness(const SweepRun& run);
double lastTop3Fitness(const SweepRun& run);

}  // namespace gnplab
