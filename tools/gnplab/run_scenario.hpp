#pragma once
/// `gnplab run`: one scenario — its environments in order, then its held-out test
/// environments — and the numbers and files it leaves.
#include <filesystem>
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
  Trace trace;
  SpanMetrics total;
  SpanMetrics late;                  ///< from metrics.late_from_step on
  std::vector<SpanMetrics> windows;  ///< when metrics.window_steps > 0
};

struct RunResult {
  std::vector<EpisodeResult> episodes;  ///< the environments in order, then the test environments
  std::vector<Artefact> artefacts;      ///< what the controller learned (after every episode)
  double wallTimeS = 0.0;               ///< time of the episodes themselves, s

  /// World steps simulated.
  long steps() const;
  /// The mean of each metric over the training (test = false) or test episodes.
  MetricValues meanTotal(bool test) const { return mean(test, &EpisodeResult::total); }
  MetricValues meanLate() const { return mean(false, &EpisodeResult::late); }  ///< over the training episodes

 private:
  MetricValues mean(bool test, SpanMetrics EpisodeResult::*span) const;
};

/// Run the scenario on its backend with a fresh controller. Learning carries over from one
/// environment to the next; test episodes do not learn.
RunResult runScenario(const Scenario& scenario);

/// summary.json text.
std::string summaryJson(const Scenario& scenario, const RunResult& result);
/// The per-window metrics of the training episodes as CSV.
std::string windowsCsv(const RunResult& result);
/// The file name of an episode's trace: trace.csv for a run of one episode.
std::string traceFileName(const RunResult& result, const EpisodeResult& episode);

/// Write the outputs the scenario asks for into `outDir` (created if needed), each
/// atomically, and scenario.resolved.yaml. Returns the files written.
std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir);

}  // namespace gnplab
