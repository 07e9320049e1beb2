#pragma once
/// What one episode of a run measured: its end, metrics, windows and (for pictures) trace.
#include <array>
#include <string>
#include <vector>

#include "sim/episode.hpp"
#include "sim/field.hpp"
#include "sim/metrics.hpp"
#include "sim/trace.hpp"

namespace gnplab {

/// One episode of a run.
struct EpisodeResult {
  std::string environment;  ///< the environment's name
  bool test = false;        ///< a held-out test episode (measured, not learned from)
  EpisodeEnd end;           ///< steps run, and whether the termination rule ended it
  Trace trace;  ///< for pictures: every step, or every k-th of a long episode (see TraceRecorder)
  SpanMetrics total;
  SpanMetrics late;                  ///< from metrics.late_from_step on
  std::vector<SpanMetrics> windows;  ///< when metrics.window_steps > 0
  /// A controller made of parts: per part, the steps it was in charge with the robot near no
  /// wall ([0]) or within metrics.in_charge_near_wall_cm of Wall k ([k]); empty for other controllers.
  std::vector<std::array<long, 1 + kWallCount>> partStepsByWall;
  /// Steps that passed with no part acting (a GNP judgment cycle that hit max_judgments), by
  /// wall as partStepsByWall; they are no part's.
  std::array<long, 1 + kWallCount> passedStepsByWall{};
};

}  // namespace gnplab
