#pragma once
/// `gnplab sweep`: many seeded runs of one or more scenarios on one or both backends, run in
/// parallel (OpenMP) with results that do not depend on the thread count, summarised as
/// mean and spread of every metric of kSpanMetrics.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evolution/gnp_evolution.hpp"
#include "render/plot.hpp"
#include "tools/gnplab/run_scenario.hpp"

namespace gnplab {

struct SweepConfig {
  std::vector<std::string> scenarioPaths;
  std::vector<Backend> backends;   ///< empty: each scenario's own backend
  int seeds = 10;                  ///< seeds first_seed .. first_seed + seeds − 1
  std::uint64_t firstSeed = 1;
  std::optional<long> steps;       ///< override run.steps
  int threads = 0;                 ///< 0: OpenMP's default
  bool quiet = false;
  /// Also run each run's held-out tests, with the controller as it ended the run, on the other
  /// backend: trained on one, tested on both (the transfer table).
  bool transfer = false;
  /// Measure every scenario on this scenario file's held-out test environments instead of its
  /// own (one suite for every method); evolutions still choose on their own.
  std::optional<std::string> testsFrom;
  /// Asked before each run, between generations and every 256 steps: true ends the sweep
  /// (runSweep throws RunStopped once the runs under way have stopped).
  std::function<bool()> stopRequested;
};

/// One run of the sweep.
struct SweepRun {
  std::size_t scenarioIndex = 0;     ///< which of SweepConfig::scenarioPaths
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

/// The runs of one scenario on one backend.
struct SweepGroup {
  std::size_t scenarioIndex = 0;
  std::string scenario;
  Backend backend = Backend::Kinematic;
  std::vector<const SweepRun*> runs;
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
  int threads = 1;
};

/// Load every scenario (all are validated before any run), run everything, summarise. A
/// scenario that evolves is evolved, and its chosen individual run, as `gnplab run` does.
/// Throws ConfigError for an invalid scenario; an error in a run is rethrown after the
/// parallel loop, naming the run (scenario, backend, seed).
SweepResult runSweep(const SweepConfig& options);

MeanSd meanSd(const std::vector<double>& values);

/// Writes sweep.csv and sweep.json into outDir, and with transfer runs transfer.md and
/// transfer.csv (per scenario, trained on, tested on: the test metrics). Returns the files written.
std::vector<std::filesystem::path> writeSweepOutputs(const SweepResult& result, const std::filesystem::path& outDir);
/// windows_ball_angle.png/.csv and, when a scenario evolves, fitness.png/.csv (each group's
/// top-3 fitness per generation, mean over seeds); a RenderError is left to the caller.
std::vector<std::filesystem::path> writeSweepPictures(const SweepResult& result, const std::filesystem::path& outDir);

/// Text for a Markdown table cell: a | would end the cell.
std::string markdownCell(std::string_view text);

/// A Markdown and a CSV table of sweep groups (transfer.md, methods.md): one row per add(),
/// its leading cells, then the group's seeds, mean training cost (wall time on one thread,
/// world steps) and every metric of `stats` as mean ± sd.
class GroupTable {
 public:
  /// The leading columns' names in each table.
  GroupTable(const std::vector<std::string>& markdownColumns, const std::vector<std::string>& csvColumns);
  /// Cells as they are written: Markdown cells raw, CSV cells quoted by the caller if need be.
  void add(const std::vector<std::string>& markdownCells, const std::vector<std::string>& csvCells, const SweepGroup& group,
           const std::array<MeanSd, kSpanMetrics.size()>& stats);
  const std::string& markdown() const { return m_markdown; }
  const std::string& csv() const { return m_csv; }

 private:
  std::string m_markdown, m_csv;
};

/// A text table of the groups for the terminal.
std::string sweepTable(const SweepResult& result);

}  // namespace gnplab
