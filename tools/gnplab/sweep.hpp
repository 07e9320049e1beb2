#pragma once
/// `gnplab sweep`: many seeded runs of one or more scenarios on one or both backends, run in
/// parallel (OpenMP) with results that do not depend on the thread count, summarised as
/// mean and spread.
#include <filesystem>
#include <string>
#include <vector>

#include "render/plot.hpp"
#include "tools/gnplab/run_scenario.hpp"

namespace gnplab {

struct SweepOptions {
  std::vector<std::string> scenarioPaths;
  std::vector<Backend> backends;   ///< empty: each scenario's own backend
  int seeds = 10;                  ///< seeds first_seed .. first_seed + seeds − 1
  std::uint64_t firstSeed = 1;
  std::optional<long> steps;       ///< override run.steps
  int threads = 0;                 ///< 0: OpenMP's default
  bool quiet = false;
};

/// One run of the sweep.
struct SweepRun {
  std::string scenario;
  Backend backend = Backend::Kinematic;
  std::uint64_t seed = 0;
  SpanMetrics total;
  SpanMetrics late;
  std::vector<SpanMetrics> windows;
  double wallTimeS = 0.0;
};

/// Mean and sample standard deviation.
struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;
};

/// The runs of one scenario on one backend.
struct SweepGroup {
  std::string scenario;
  Backend backend = Backend::Kinematic;
  std::vector<const SweepRun*> runs;
  MeanSd lateAngle, totalAngle, finalDistance, desiredSpeed, wallCloseSteps, collisions;
  long windowSteps = 0;
};

struct SweepResult {
  std::vector<SweepRun> runs;      ///< in (scenario, backend, seed) order, whatever the threads
  std::vector<SweepGroup> groups;
  double wallTimeS = 0.0;
  int threads = 1;
};

/// Load every scenario (all are validated before any run), run everything, summarise.
/// Throws ConfigError for an invalid scenario.
SweepResult runSweep(const SweepOptions& options);

MeanSd meanSd(const std::vector<double>& values);

/// Writes sweep.csv, sweep.json and, with windows, windows_ball_angle.png/.csv into outDir.
/// Returns the files written; the picture's failure (RenderError) is left to the caller.
std::vector<std::filesystem::path> writeSweepOutputs(const SweepResult& result, const std::filesystem::path& outDir);
std::vector<std::filesystem::path> writeSweepPictures(const SweepResult& result, const std::filesystem::path& outDir);

/// A text table of the groups for the terminal.
std::string sweepTable(const SweepResult& result);

}  // namespace gnplab
