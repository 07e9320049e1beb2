#include "sim/metrics.hpp"

#include <cmath>

#include "sim/speed_table.hpp"

namespace gnplab {

MetricsAccumulator::MetricsAccumulator(const MetricsOptions& options, long expectedSteps) : m_options(options) {
  if (options.windowSteps > 0) m_windows.reserve(static_cast<std::size_t>(expectedSteps / options.windowSteps + 1));
}

void MetricsAccumulator::add(const Observation& after, const WorldState& state) {
  m_collisions = state.wallCollisions;
  m_lastDistance = after.ballDistanceCm;
  const bool desired = isDesiredSpeed(after.robotSpeed, after.ballDistanceCm, m_options.speedTolerance);
  const bool nearWall = after.wallDistanceCm < m_options.wallCloseCm;
  for (Sums* s : {&m_all, &m_window}) {
    if (s->steps == 0) s->firstStep = state.step;
    ++s->steps;
    s->absAngle += std::abs(after.ballAngleDeg);
    s->desiredSpeed += desired;
    s->wallClose += nearWall;
  }
  close(m_all, m_total);
  if (m_options.windowSteps > 0 && m_window.steps == m_options.windowSteps) {
    m_windows.emplace_back();
    close(m_window, m_windows.back());
    m_window = Sums{.collisionsAtStart = m_collisions};
  }
}

void MetricsAccumulator::finish() {
  if (m_options.windowSteps > 0 && m_window.steps > 0) {
    m_windows.emplace_back();
    close(m_window, m_windows.back());
    m_window = Sums{.collisionsAtStart = m_collisions};
  }
}

void MetricsAccumulator::close(const Sums& s, SpanMetrics& out) const {
  out.startStep = s.firstStep;
  out.steps = s.steps;
  const double n = s.steps > 0 ? static_cast<double>(s.steps) : 1.0;
  out.meanAbsBallAngleDeg = s.absAngle / n;
  out.desiredSpeedFraction = static_cast<double>(s.desiredSpeed) / n;
  out.wallCloseSteps = s.wallClose;
  out.wallCollisions = m_collisions - s.collisionsAtStart;
  out.finalBallDistanceCm = m_lastDistance;
}

}  // namespace gnplab
