#include "sim/metrics.hpp"

#include <cmath>

#include "sim/angles.hpp"
#include "sim/speed_table.hpp"

namespace gnplab {

MetricsAccumulator::MetricsAccumulator(const MetricsConfig& options, long expectedSteps)
    : m_options(options), m_lateFrom(options.lateFromStep > 0 ? options.lateFromStep : expectedSteps / 2 + 1) {
  if (options.windowSteps > 0) m_windows.reserve(static_cast<std::size_t>(expectedSteps / options.windowSteps + 1));
}

void MetricsAccumulator::add(const Observation& after, const WorldState& state) {
  const bool desired = isDesiredSpeed(after.robotSpeed, after.ballDistanceCm, m_options.speedTolerance);
  const bool nearWall = after.wallDistanceCm < m_options.wallCloseCm;
  const RobotState& robot = state.robot;
  const double headingChange = m_previous ? std::abs(normalizeDeg180(robot.headingDeg - m_previousRobot.headingDeg)) : 0.0;
  const double wheelChange =
      m_previous ? 0.5 * (std::abs(robot.leftWheel - m_previousRobot.leftWheel) + std::abs(robot.rightWheel - m_previousRobot.rightWheel)) : 0.0;
  Sums* spans[3] = {&m_all, &m_window, state.step >= m_lateFrom ? &m_late : nullptr};
  for (Sums* s : spans) {
    if (s == nullptr) continue;
    if (s->steps == 0) {
      s->firstStep = state.step;
      s->collisionsAtStart = m_collisions;  // the count before this step
    }
    ++s->steps;
    s->absAngle += std::abs(after.ballAngleDeg);
    s->desiredSpeed += desired;
    s->wallClose += nearWall;
    s->wallContact += state.touchingWall;
    if (s->reachedAfter < 0 && after.ballDistanceCm <= m_options.reachDistanceCm) s->reachedAfter = s->steps;
    s->changes += m_previous;
    s->headingChange += headingChange;
    s->wheelChange += wheelChange;
  }
  m_previous = true;
  m_previousRobot = robot;
  m_collisions = state.wallCollisions;
  m_lastDistance = after.ballDistanceCm;
  if (m_options.windowSteps > 0 && m_window.steps == m_options.windowSteps) closeWindow();
}

void MetricsAccumulator::finish() {
  if (m_options.windowSteps > 0 && m_window.steps > 0) closeWindow();
}

void MetricsAccumulator::closeWindow() {
  m_windows.push_back(close(m_window));  // within the reserved capacity: no allocation
  m_window = Sums{};
}

SpanMetrics MetricsAccumulator::close(const Sums& s) const {
  SpanMetrics out;
  if (s.steps == 0) return out;
  const auto n = static_cast<double>(s.steps);
  out.startStep = s.firstStep;
  out.steps = s.steps;
  out.meanAbsBallAngleDeg = s.absAngle / n;
  out.desiredSpeedFraction = static_cast<double>(s.desiredSpeed) / n;
  out.wallCloseSteps = s.wallClose;
  out.wallCollisions = m_collisions - s.collisionsAtStart;
  out.wallContactSteps = s.wallContact;
  out.finalBallDistanceCm = m_lastDistance;
  out.stepsToReachBall = s.reachedAfter;
  if (s.changes > 0) {
    out.meanAbsHeadingChangeDeg = s.headingChange / static_cast<double>(s.changes);
    out.meanAbsWheelChange = s.wheelChange / static_cast<double>(s.changes);
  }
  return out;
}

}  // namespace gnplab
