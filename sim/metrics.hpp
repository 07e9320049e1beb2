#pragma once
/// The metrics of SPEC §8, over a whole episode and per window of steps.
#include <vector>

#include "sim/observation.hpp"
#include "sim/world_state.hpp"

namespace gnplab {

struct MetricsOptions {
  double wallCloseCm = 15.0;    ///< a step is "close to a wall" below this distance, cm (SPEC §5)
  double speedTolerance = 0.25; ///< |speed − table speed| counted as desired, cm/step [ours]: half the table's spacing
  long windowSteps = 0;         ///< window length for per-window metrics, steps; 0 = no windows
  long lateFromStep = 0;        ///< first step of the "late" span (after learning); 0 = the second half
};

/// Metrics over a span of steps, each sampled on the observation after the step.
struct SpanMetrics {
  long startStep = 0;               ///< first step of the span (1-based: step 1 is the first world step)
  long steps = 0;                   ///< number of steps in the span
  double meanAbsBallAngleDeg = 0.0; ///< mean |angle from ball|, degrees
  double desiredSpeedFraction = 0.0;///< fraction of steps at the speed-table speed
  long wallCloseSteps = 0;          ///< steps with distance from the nearest wall < wallCloseCm
  long wallCollisions = 0;          ///< robot-wall contacts begun in the span
  double finalBallDistanceCm = 0.0; ///< distance from ball after the span's last step, cm
};

/// Accumulates metrics step by step; allocation-free after construction.
class MetricsAccumulator {
 public:
  MetricsAccumulator(const MetricsOptions& options, long expectedSteps);

  /// Sample the state reached by a step and what the robot observes there.
  void add(const Observation& after, const WorldState& state);
  /// Close the last, possibly partial, window (call once at the end of an episode).
  void finish();

  /// Every step so far.
  SpanMetrics total() const { return close(m_all); }
  /// The steps from lateFromStep on: what a learner holds after learning.
  SpanMetrics late() const { return close(m_late); }
  const std::vector<SpanMetrics>& windows() const { return m_windows; }

 private:
  struct Sums {
    long steps = 0;
    double absAngle = 0.0;
    long desiredSpeed = 0;
    long wallClose = 0;
    long collisionsAtStart = 0;
    long firstStep = 1;
  };
  /// The metrics of a span (all zero for a span with no steps).
  SpanMetrics close(const Sums& sums) const;
  void closeWindow();

  MetricsOptions m_options;
  Sums m_all;
  Sums m_window;
  Sums m_late;
  long m_lateFrom;
  long m_collisions = 0;
  double m_lastDistance = 0.0;
  std::vector<SpanMetrics> m_windows;
};

}  // namespace gnplab
