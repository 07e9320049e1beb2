#pragma once
/// The metrics (docs/model.md §12), over a whole episode and per window of steps.
#include <array>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "sim/observation.hpp"
#include "sim/termination.hpp"
#include "sim/world_state.hpp"

namespace gnplab {

struct MetricsConfig {
  double wallCloseCm = 15.0;    ///< a step is "close to a wall" below this distance, cm (thesis chapter 4)
  /// The node log counts a step "near a wall" below this distance, cm (nodes_by_wall.csv,
  /// in_charge_near_walls); by default wallCloseCm. Chapter 5's scenarios give their wall
  /// judgment's 20 cm: where the individual itself tells one wall from another.
  double inChargeNearWallCm = 15.0;
  double speedTolerance = 0.25; ///< |speed − table speed| counted as desired, cm/step [ours]: half the table's spacing
  long windowSteps = 0;         ///< window length for per-window metrics, steps; 0 = no windows
  long lateFromStep = 0;        ///< first step of the "late" span (after learning); 0 = the second half
  double reachDistanceCm = kReachDistanceCm; ///< the ball counts as reached within this centre distance, cm
};

/// Metrics over a span of steps, each sampled on the observation after the step.
struct SpanMetrics {
  long startStep = 0;               ///< first step of the span (1-based: step 1 is the first world step)
  long steps = 0;                   ///< number of steps in the span
  double meanAbsBallAngleDeg = 0.0; ///< mean |angle from ball|, degrees
  double desiredSpeedFraction = 0.0;///< fraction of steps at the speed-table speed
  long wallCloseSteps = 0;          ///< steps with distance from the nearest wall < wallCloseCm
  long wallCollisions = 0;          ///< robot-wall collisions in the span (see recordWallContact)
  long wallContactSteps = 0;        ///< steps ending with the robot touching a wall: a robot pinned against one collides once but touches for long
  double finalBallDistanceCm = 0.0; ///< distance from ball after the span's last step, cm
  long stepsToReachBall = -1;       ///< steps from the span's start until the ball is first reached; −1 = never
  /// Smoothness (the thesis's future work, chapter 6): the mean change per step of the heading,
  /// |Δheading| in degrees, and of the wheels, (|Δleft| + |Δright|) / 2 in cm/step (the ground
  /// speeds the world reports: what the robot did, after its limits), over the steps after the first.
  double meanAbsHeadingChangeDeg = 0.0;
  double meanAbsWheelChange = 0.0;
};

/// One metric of a span, by name: the single list that JSON, CSV, sweep statistics and the
/// terminal table are all written from.
struct SpanMetricInfo {
  std::string_view name;   ///< key in JSON and CSV
  std::string_view label;  ///< column heading in terminal tables
  double (*value)(const SpanMetrics&);  ///< NaN when the span has no value (a ball never reached)
  bool integer;            ///< a count: written without a fraction
};

inline constexpr std::array<SpanMetricInfo, 9> kSpanMetrics{{
    {"mean_abs_ball_angle_deg", "|angle| (deg)", [](const SpanMetrics& m) { return m.meanAbsBallAngleDeg; }, false},
    {"desired_speed_fraction", "desired speed", [](const SpanMetrics& m) { return m.desiredSpeedFraction; }, false},
    {"wall_close_steps", "near wall", [](const SpanMetrics& m) { return static_cast<double>(m.wallCloseSteps); }, true},
    {"wall_collisions", "collisions", [](const SpanMetrics& m) { return static_cast<double>(m.wallCollisions); }, true},
    {"wall_contact_steps", "wall contact", [](const SpanMetrics& m) { return static_cast<double>(m.wallContactSteps); }, true},
    {"final_ball_distance_cm", "final dist (cm)", [](const SpanMetrics& m) { return m.finalBallDistanceCm; }, false},
    {"steps_to_reach_ball", "steps to ball",
     [](const SpanMetrics& m) {
       return m.stepsToReachBall < 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(m.stepsToReachBall);
     },
     true},
    {"mean_abs_heading_change_deg", "|dheading| (deg)", [](const SpanMetrics& m) { return m.meanAbsHeadingChangeDeg; }, false},
    {"mean_abs_wheel_change", "|dwheel|", [](const SpanMetrics& m) { return m.meanAbsWheelChange; }, false},
}};

/// The position of a metric in kSpanMetrics (a compile-time constant for the names above).
constexpr std::size_t metricIndex(std::string_view name) {
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) {
    if (kSpanMetrics[i].name == name) return i;
  }
  return kSpanMetrics.size();
}
inline constexpr std::size_t kBallAngleMetric = metricIndex("mean_abs_ball_angle_deg");
inline constexpr std::size_t kDesiredSpeedMetric = metricIndex("desired_speed_fraction");

/// The values of kSpanMetrics for one span, or their mean over several.
using MetricValues = std::array<double, kSpanMetrics.size()>;

/// Every metric of a span, in kSpanMetrics order.
inline MetricValues metricValues(const SpanMetrics& m) {
  MetricValues v{};
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) v[i] = kSpanMetrics[i].value(m);
  return v;
}

/// The mean of each metric over spans, skipping NaN (a ball never reached); NaN when none has one.
inline MetricValues meanMetrics(const std::vector<MetricValues>& spans) {
  MetricValues mean{};
  for (std::size_t i = 0; i < mean.size(); ++i) {
    double sum = 0.0;
    int n = 0;
    for (const MetricValues& s : spans) {
      if (std::isnan(s[i])) continue;
      sum += s[i];
      ++n;
    }
    mean[i] = n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
  }
  return mean;
}

/// Accumulates metrics step by step; allocation-free after construction.
class MetricsAccumulator {
 public:
  MetricsAccumulator(const MetricsConfig& options, long expectedSteps);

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
    long wallContact = 0;
    long collisionsAtStart = 0;
    long firstStep = 1;
    long reachedAfter = -1;  ///< steps of the span until the ball was first reached
    long changes = 0;        ///< steps with a previous one to change from
    double headingChange = 0.0;
    double wheelChange = 0.0;
  };
  /// The metrics of a span (all zero for a span with no steps).
  SpanMetrics close(const Sums& sums) const;
  void closeWindow();

  MetricsConfig m_options;
  Sums m_all;
  Sums m_window;
  Sums m_late;
  long m_lateFrom;
  long m_collisions = 0;
  double m_lastDistance = 0.0;
  bool m_previous = false;  ///< a step has been sampled: the next one has changes
  RobotState m_previousRobot;
  std::vector<SpanMetrics> m_windows;
};

}  // namespace gnplab
