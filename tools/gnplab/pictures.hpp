#pragma once
/// The pictures of a run: trace.png and the per-window plot, drawn headless with OSMesa.
#include <filesystem>
#include <string>
#include <vector>

#include "render/plot.hpp"
#include "tools/gnplab/run_scenario.hpp"

namespace gnplab {

/// "default | kinematic | chase | seed 1 | 600 steps".
std::string traceCaption(const Scenario& scenario, long steps);

/// Mean |angle from ball| per window (Figures 3.11, 3.13).
LinePlot windowBallAnglePlot(const std::vector<SpanMetrics>& windows, long windowSteps, const std::string& seriesName);

/// Encode an image and write it atomically.
void writePng(const std::filesystem::path& path, const Image& image);

/// Draw the pictures the scenario asks for into outDir (which exists); returns the files
/// written. Throws RenderError if pictures cannot be drawn.
std::vector<std::filesystem::path> writeRunPictures(const Scenario& scenario, const RunResult& result,
                                                    const std::filesystem::path& outDir);

}  // namespace gnplab
