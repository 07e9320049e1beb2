#pragma once
/// `gnplab calibrate`: the open-loop calibration cases (sim/calibration.hpp) on both backends,
/// and how far each Box2D parameter moves them — the experiment and its report.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/calibration.hpp"

namespace gnplab {

struct CalibrationReport {
  std::string source;  ///< where the world came from: "the default world", "the world of FILE"
  WorldConfig world;
  std::vector<CalibrationCase> cases;
  std::vector<CalibrationOutcome> outcomes;  ///< per case, on the world as given
  std::vector<Box2DVariant> variants;
  std::vector<std::vector<double>> sensitivity;  ///< [case][variant]: Box2D's value with the variant applied
  /// Every case within its tolerance.
  bool allWithinTolerance() const;
};

/// Run every case on `world` and on each Box2D variant of it. `stopRequested` is asked before
/// each case and variant: true ends it (RunStopped).
CalibrationReport runCalibration(const WorldConfig& world, std::string source, const std::function<bool()>& stopRequested = {});

}  // namespace gnplab
