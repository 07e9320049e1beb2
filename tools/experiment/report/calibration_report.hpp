#pragma once
/// What `gnplab calibrate` leaves in its folder: calibration.md/.csv, sensitivity.csv and a
/// picture per case.
#include <filesystem>
#include <string>
#include <vector>

#include "render/picture_config.hpp"
#include "tools/experiment/calibration_run.hpp"

namespace gnplab {

/// A number as the calibration report writes it: 4 significant digits.
std::string calibrationNumber(double v);

/// calibration.md, calibration.csv and sensitivity.csv into outDir; returns the files.
std::vector<std::filesystem::path> writeCalibrationOutputs(const CalibrationReport& report, const std::filesystem::path& outDir);
/// calibration_CASE.png (both runs on one pitch) and calibration_sheet.png. Throws RenderError.
std::vector<std::filesystem::path> writeCalibrationPictures(const CalibrationReport& report, const TraceImageConfig& image,
                                                            const std::filesystem::path& outDir);

}  // namespace gnplab
