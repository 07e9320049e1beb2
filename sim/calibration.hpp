#pragma once
/// Open-loop calibration of the two backends (gnplab calibrate): fixed wheel-command
/// programmes — a straight line, a spin, circles at several wheel-speed ratios, acceleration
/// from rest, a push of the ball, a bounce, a free roll — run on the kinematic model and on
/// Box2D, each reduced to one physical quantity that both should agree on.
#include <functional>
#include <string>
#include <vector>

#include "sim/trace.hpp"
#include "sim/trace_deviation.hpp"
#include "sim/world_factory.hpp"

namespace gnplab {

struct CalibrationCase {
  std::string name;
  std::string quantity;  ///< what is measured, with its unit: "distance travelled (cm)"
  StartState start;
  long steps = 0;
  std::function<WheelCommand(long step)> command;  ///< the command of step k (1-based)
  std::function<double(const Trace&)> measure;     ///< the quantity from the episode's trace
  double expected = 0.0;  ///< what the ideal model of thesis §3.1 gives
  /// How far Box2D may be from the kinematic model at the default parameters, relative to
  /// the kinematic value (the calibration test checks it).
  double tolerance = 0.0;
};

/// The cases on the given pitch.
std::vector<CalibrationCase> calibrationCases(const Field& field);

struct CalibrationOutcome {
  Trace kinematic, box2d;
  double kinematicValue = 0.0, box2dValue = 0.0;
  DeviationSummary deviation;  ///< kinematic against Box2D, step by step
  /// |Box2D − kinematic| / max(|kinematic|, tiny): within the case's tolerance?
  double relativeGap() const;
  bool withinTolerance(const CalibrationCase& c) const { return relativeGap() <= c.tolerance; }
};

/// Run one case on both backends of `world` (its pitch and parameters).
CalibrationOutcome runCalibrationCase(const CalibrationCase& c, const WorldConfig& world);

/// A Box2D parameter changed from its default, for the sensitivity table.
struct Box2DVariant {
  std::string name;  ///< "wheel_max_force_n × 2"
  std::function<void(Box2DConfig&)> apply;
};
/// The variants the sensitivity table tries: each parameter that could move a case, halved and doubled.
std::vector<Box2DVariant> box2dVariants();

}  // namespace gnplab
