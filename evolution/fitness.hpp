#pragma once
/// Fitness functions: named pieces a scenario chooses (DESIGN.md), apart from the task reward
/// that a learner sees. An accumulator is fed every step of an episode and gives the
/// episode's fitness; an individual's fitness is the sum over its training environments.
#include "sim/enum_names.hpp"
#include "sim/episode.hpp"
#include "sim/speed_table.hpp"
#include "sim/termination.hpp"

namespace gnplab::evolution {

enum class FitnessKind {
  BallPursuitSpeed,  ///< SPEC §4.1 (§3.4): correct speed, ending closer, reaching sooner
};
inline constexpr std::array<EnumName<FitnessKind>, 1> kFitnessNames{{{FitnessKind::BallPursuitSpeed, "ball_pursuit_speed"}}};

/// The weights are [ours]: one point per step at the speed table's speed, per cm the robot
/// ended closer to the ball than it started, and per step left when it reached the ball.
struct FitnessConfig {
  FitnessKind kind = FitnessKind::BallPursuitSpeed;
  double speedStepWeight = 1.0;
  double closerCmWeight = 1.0;
  double stepsLeftWeight = 1.0;
  double speedTolerance = 0.25;             ///< as metrics.speed_tolerance
  double reachDistanceCm = kReachDistanceCm; ///< reached: the ball centre within this distance
};

/// The fitness of one episode, step by step; allocation-free.
class FitnessAccumulator {
 public:
  explicit FitnessAccumulator(const FitnessConfig& config) : m_config(config) {}

  /// Before the first step: the observation at the start and the step limit.
  void begin(const Observation& start, long maxSteps) {
    m_startDistance = start.ballDistanceCm;
    m_maxSteps = maxSteps;
    m_speedSteps = 0;
    m_reachedAt = -1;
    m_steps = 0;
  }
  void add(const Observation& after) {
    ++m_steps;
    if (isDesiredSpeed(after.robotSpeed, after.ballDistanceCm, m_config.speedTolerance)) ++m_speedSteps;
    if (m_reachedAt < 0 && after.ballDistanceCm <= m_config.reachDistanceCm) m_reachedAt = m_steps;
    m_lastDistance = after.ballDistanceCm;
  }
  double fitness() const {
    const double closer = m_steps > 0 ? m_startDistance - m_lastDistance : 0.0;
    const double stepsLeft = m_reachedAt >= 0 ? static_cast<double>(m_maxSteps - m_reachedAt) : 0.0;
    return m_config.speedStepWeight * static_cast<double>(m_speedSteps) + m_config.closerCmWeight * closer +
           m_config.stepsLeftWeight * stepsLeft;
  }
  long speedSteps() const { return m_speedSteps; }
  long reachedAt() const { return m_reachedAt; }

 private:
  FitnessConfig m_config;
  double m_startDistance = 0.0, m_lastDistance = 0.0;
  long m_maxSteps = 0, m_speedSteps = 0, m_reachedAt = -1, m_steps = 0;
};

}  // namespace gnplab::evolution
