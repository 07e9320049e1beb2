#pragma once
/// How far two runs of one episode are apart, step by step: the kinematic model against Box2D
/// (gnplab compare), or a replay against the recording it replays.
#include <span>
#include <vector>

#include "sim/trace.hpp"

namespace gnplab {

/// The distance between two runs at one step.
struct StepDeviation {
  long step = 0;
  double robotCm = 0.0;     ///< between the robot centres
  double headingDeg = 0.0;  ///< |difference of the headings|, in [0, 180]
  double ballCm = 0.0;      ///< between the ball centres
};

/// The deviation at every step both traces recorded, rows matched by step number (a picture
/// trace of a long episode keeps every k-th step: then so does this).
std::vector<StepDeviation> traceDeviation(const Trace& a, const Trace& b);

/// Root mean square and maximum of each deviation over an episode.
struct DeviationSummary {
  long steps = 0;  ///< steps compared
  double robotRmsCm = 0.0, robotMaxCm = 0.0;
  double headingRmsDeg = 0.0, headingMaxDeg = 0.0;
  double ballRmsCm = 0.0, ballMaxCm = 0.0;
  long firstStepRobotApart = -1;  ///< first step the robots are more than the threshold apart (−1: never)
};

DeviationSummary summarizeDeviation(std::span<const StepDeviation> deviation, double apartCm);

}  // namespace gnplab
