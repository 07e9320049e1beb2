#pragma once
/// What a run leaves in its folder: summary.json, the learned table's coverage, the per-window
/// metrics, scenario.resolved.yaml — and, drawn headless, its pictures (report/pictures.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "tools/experiment/run.hpp"

namespace gnplab {

/// The fields every summary.json opens with: format and gnplab versions, scenario and its
/// summary.json text.
std::string summaryJson(const Scenario& scenario, const RunResult& result);
/// summary.json's `episodes`: per environment its name, test, steps, terminated, metrics,
/// A learned table's coverage: per state its id, name, steps spent there and their fraction.
std::string stateVisitsCsv(const QTableArtefact& table);
/// The per-window metrics of the training episodes as CSV.
std::string windowsCsv(const RunResult& result);

/// Write the numeric outputs the scenario asks for into `outDir` (an OutputFolder's staging
/// folder), and scenario.resolved.yaml. Returns the files written, the streamed traces first.
std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir);
}  // namespace gnplab
