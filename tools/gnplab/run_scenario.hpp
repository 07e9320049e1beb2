#pragma once
/// `gnplab run`: one scenario, one episode, its numbers and files.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/trace.hpp"
#include "tools/gnplab/scenario.hpp"

namespace gnplab {

/// Command-line settings that take precedence over the scenario file.
struct RunOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<Backend> backend;
  std::optional<long> steps;
};

void applyOverrides(Scenario& scenario, const RunOverrides& overrides);

struct RunResult {
  Trace trace;
  SpanMetrics total;
  SpanMetrics late;                 ///< from metrics.late_from_step on
  std::vector<SpanMetrics> windows;
  std::string qTableYaml;           ///< the learned table, when the controller learns
  double wallTimeS = 0.0;  ///< time of the episode itself, s
};

/// Run the scenario's episode on its backend with its controller.
RunResult runScenario(const Scenario& scenario);

/// summary.json text.
std::string summaryJson(const Scenario& scenario, const RunResult& result);
/// The per-window metrics as CSV (header and one line per window).
std::string windowsCsv(const std::vector<SpanMetrics>& windows);

/// Write the outputs the scenario asks for into `outDir` (created if needed), each atomically.
/// Returns the files written.
std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir);

}  // namespace gnplab
