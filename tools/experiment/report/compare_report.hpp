#pragma once
/// What `gnplab compare` leaves in its folder: compare.md/.json/.csv, deviation.csv and the
/// overlay and deviation pictures.
#include <filesystem>
#include <string>
#include <vector>

#include "tools/experiment/compare.hpp"

namespace gnplab {

/// A number as the comparison's tables write it: 3 significant digits, "–" for none.
std::string compareCell(double v);

/// compare.json, compare.csv (one row per episode and backend: every metric and the
/// deviation), deviation.csv (every step) and compare.md (the report). Returns the files.
std::vector<std::filesystem::path> writeCompareOutputs(const Scenario& scenario, const CompareResult& result,
                                                       const CompareConfig& config, const std::filesystem::path& outDir);
/// overlay_ENV.png per episode (both runs, and a replay's recording, on one pitch),
/// overlay_sheet.png, deviation.png (robot) and deviation_ball.png over the steps. Throws RenderError.
std::vector<std::filesystem::path> writeComparePictures(const Scenario& scenario, const CompareResult& result,
                                                        const std::filesystem::path& outDir);

}  // namespace gnplab
