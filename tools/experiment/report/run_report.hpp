#pragma once
/// What a run leaves in its folder: summary.json, the learned table's coverage, the per-window
/// metrics, scenario.resolved.yaml — and, drawn headless, its pictures (report/pictures.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "render/render_error.hpp"
#include "tools/experiment/run.hpp"

namespace gnplab {

/// summary.json text.
std::string summaryJson(const Scenario& scenario, const RunResult& result);
/// A learned table's coverage: per state its id, name, steps spent there and their fraction.
std::string stateVisitsCsv(const QTableArtefact& table);
/// The per-window metrics of the training episodes as CSV.
std::string windowsCsv(const RunResult& result);

/// Write the numeric outputs the scenario asks for into `outDir` (an OutputFolder's staging
/// folder), and scenario.resolved.yaml. Returns the files written, the streamed traces first.
std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir);

/// What every picture writer throws in a gnplab built without pictures (GNPLAB_WITH_RENDER=OFF):
/// a run then writes its numbers only.
struct PicturesNotBuilt : RenderError {
  PicturesNotBuilt() : RenderError("this gnplab was built without pictures (GNPLAB_WITH_RENDER=OFF)") {}
};

/// trace.png (test_traces.png, one per test and their contact sheet when asked), the per-window
/// plots and the learned table's coverage, as the scenario asks, into outDir (which exists);
/// returns the files written. Throws RenderError if pictures cannot be drawn.
std::vector<std::filesystem::path> writeRunPictures(const Scenario& scenario, const RunResult& result,
                                                    const std::filesystem::path& outDir);

}  // namespace gnplab
