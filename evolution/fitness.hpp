#pragma once
/// Fitness functions: named pieces a scenario chooses, apart from the task reward
/// that a learner sees. An accumulator is fed every step of an episode and gives the
/// episode's fitness; an individual's fitness is the sum over its training environments.
#include <cmath>

#include "sim/angles.hpp"
#include "sim/enum_names.hpp"
#include "sim/episode.hpp"
#include "sim/speed_table.hpp"
#include "sim/termination.hpp"

namespace gnplab::evolution {

enum class FitnessKind {
  BallPursuitSpeed,  ///< thesis §3.4: correct speed, ending closer, reaching sooner
  WallsPursuitSpeed, ///< thesis chapter 5 (Pseudo code 13): pursuit away from walls, speed by distance, no wall contact
};
inline constexpr std::array<EnumName<FitnessKind>, 2> kFitnessNames{
    {{FitnessKind::BallPursuitSpeed, "ball_pursuit_speed"}, {FitnessKind::WallsPursuitSpeed, "walls_pursuit_speed"}}};

/// Table 5.1's ball reward: |angle from ball| Small → 8, Medium → 4, Large → 0, by the centre
/// of mass. The thesis's membership plot is lost: [ours] Small is full up to 10° and gone at
/// 30°, Medium peaks at 30° and is gone at 10° and 90°, Large is full from 90°.
inline double fuzzyBallReward(double ballAngleDeg) {
  const double a = std::abs(ballAngleDeg);
  const double small = a <= 10 ? 1.0 : a >= 30 ? 0.0 : (30 - a) / 20;
  const double medium = a <= 10 || a >= 90 ? 0.0 : a <= 30 ? (a - 10) / 20 : (90 - a) / 60;
  const double large = a <= 30 ? 0.0 : a >= 90 ? 1.0 : (a - 30) / 60;
  return (8.0 * small + 4.0 * medium) / (small + medium + large);
}

/// The weights are [ours] for ball_pursuit_speed: one point per step at the speed table's
/// speed, per cm the robot ended closer to the ball than it started, and per step left when it
/// reached the ball. walls_pursuit_speed uses the thesis's numbers (Pseudo code 13).
struct FitnessConfig {
  FitnessKind kind = FitnessKind::BallPursuitSpeed;
  double speedStepWeight = 1.0;
  double closerCmWeight = 1.0;
  double stepsLeftWeight = 1.0;
  /// walls_pursuit_speed, §5.3.3's variants: false drops rules 3 and 4 (the −50 near a wall and
  /// the −15 for moving away from the ball; without them "the robots just turn around"), and
  /// avoidanceReward is paid on each step a wall-avoidance node commands within 20 cm of a wall
  /// (rewarding the avoidance action; 0 = not).
  bool penalties = true;
  double avoidanceReward = 0.0;
  /// false: a step that passed in a judgment cycle scores nothing, as in Appendix B's code (where
  /// the robot stands still in it); only with judgment_cycle: stand_still (the scenario checks).
  bool scoreJudgmentCycles = true;
  /// [ours] Smooth wall avoidance (the thesis's future work, chapter 6), walls_pursuit_speed: each
  /// step within smoothNearWallCm of a wall costs headingWeight per degree the heading turned in
  /// it and turnChangeWeight per degree its turn differed from the step before's. The first is
  /// the turning itself; the second is the change of the wheels' difference, the zig-zag of a
  /// robot that turns one way, then the other, at the wall. 0 and 0: the thesis's fitness.
  double smoothHeadingWeight = 0.0;
  double smoothTurnChangeWeight = 0.0;
  double smoothNearWallCm = 20.0;
  double speedTolerance = 0.25;             ///< as metrics.speed_tolerance
  double reachDistanceCm = kReachDistanceCm; ///< reached: the ball centre within this distance
};

/// thesis chapter 5, Pseudo code 13, per step: `before` and `after` are the observations around it.
/// Every step is scored, those that passed in a judgment cycle (max_judgments) too: the robot
/// moves in them, so a step left unscored would let an individual sit against a wall unpunished
/// (in Appendix B's code such steps score nothing, but there the robot stands still in them).
///  1. within 20 cm of the nearest wall and heading away from it (|angle| ≥ 90°): 20 + ball
///     reward; within 20 cm heading towards it: nothing; further away: the ball reward;
///  2. + 6 at the speed table's speed for the distance;
///  3. − 50 within 15 cm of the nearest wall;
///  4. − 15 when the robot moved away from the ball.
inline double wallsPursuitStepFitness(double ballDistanceBeforeCm, const Observation& after, double speedTolerance,
                                      bool penalties = true) {
  double f = 0.0;
  if (after.wallDistanceCm < 20.0) {
    if (std::abs(after.wallAngleDeg) >= 90.0) f += 20.0 + fuzzyBallReward(after.ballAngleDeg);
  } else {
    f += fuzzyBallReward(after.ballAngleDeg);
  }
  if (isDesiredSpeed(after.robotSpeed, after.ballDistanceCm, speedTolerance)) f += 6.0;
  if (!penalties) return f;
  if (after.wallDistanceCm < 15.0) f -= 50.0;
  if (after.ballDistanceCm > ballDistanceBeforeCm) f -= 15.0;
  return f;
}
/// Pseudo code 13's end of an episode: 500 − 10·distance from ball.
constexpr double wallsPursuitFinalFitness(double ballDistanceCm) { return 500.0 - 10.0 * ballDistanceCm; }

/// The fitness of one episode, step by step; allocation-free.
class FitnessAccumulator {
 public:
  explicit FitnessAccumulator(const FitnessConfig& config) : m_config(config) {}

  /// Before the first step: the observation at the start and the step limit.
  void begin(const Observation& start, long maxSteps) {
    m_startDistance = start.ballDistanceCm;
    m_previousDistance = start.ballDistanceCm;
    m_maxSteps = maxSteps;
    m_speedSteps = 0;
    m_reachedAt = -1;
    m_steps = 0;
    m_sum = 0.0;
    m_previousHeading = start.robotHeadingDeg;
    m_previousTurn = 0.0;
  }
  /// After a step; `avoidanceActed`: a wall-avoidance node commanded it (FitnessConfig::avoidanceReward);
  /// `passed`: it passed in a judgment cycle (FitnessConfig::scoreJudgmentCycles).
  void add(const Observation& after, bool avoidanceActed = false, bool passed = false) {
    ++m_steps;
    if (isDesiredSpeed(after.robotSpeed, after.ballDistanceCm, m_config.speedTolerance)) ++m_speedSteps;
    if (m_reachedAt < 0 && after.ballDistanceCm <= m_config.reachDistanceCm) m_reachedAt = m_steps;
    const bool scored = m_config.kind == FitnessKind::WallsPursuitSpeed && (m_config.scoreJudgmentCycles || !passed);
    if (scored) {
      m_sum += wallsPursuitStepFitness(m_previousDistance, after, m_config.speedTolerance, m_config.penalties);
      if (avoidanceActed && after.wallDistanceCm < 20.0) m_sum += m_config.avoidanceReward;
    }
    if (m_config.smoothHeadingWeight != 0.0 || m_config.smoothTurnChangeWeight != 0.0) addSmoothness(after, scored);
    m_previousDistance = after.ballDistanceCm;  // all a step needs of the one before (no copy of the observation)
    m_lastDistance = after.ballDistanceCm;
  }
  double fitness() const {
    if (m_config.kind == FitnessKind::WallsPursuitSpeed) return m_sum + (m_steps > 0 ? wallsPursuitFinalFitness(m_lastDistance) : 0.0);
    const double closer = m_steps > 0 ? m_startDistance - m_lastDistance : 0.0;
    const double stepsLeft = m_reachedAt >= 0 ? static_cast<double>(m_maxSteps - m_reachedAt) : 0.0;
    return m_config.speedStepWeight * static_cast<double>(m_speedSteps) + m_config.closerCmWeight * closer +
           m_config.stepsLeftWeight * stepsLeft;
  }
  long speedSteps() const { return m_speedSteps; }
  long reachedAt() const { return m_reachedAt; }

 private:
  /// Every step updates the turn; a scored one near a wall pays for it.
  void addSmoothness(const Observation& after, bool scored) {
    const double turn = normalizeDeg180(after.robotHeadingDeg - m_previousHeading);
    if (scored && after.wallDistanceCm < m_config.smoothNearWallCm) {
      m_sum -= m_config.smoothHeadingWeight * std::abs(turn) + m_config.smoothTurnChangeWeight * std::abs(turn - m_previousTurn);
    }
    m_previousHeading = after.robotHeadingDeg;
    m_previousTurn = turn;
  }

  FitnessConfig m_config;
  double m_previousHeading = 0.0, m_previousTurn = 0.0;
  double m_previousDistance = 0.0;
  double m_startDistance = 0.0, m_lastDistance = 0.0, m_sum = 0.0;
  long m_maxSteps = 0, m_speedSteps = 0, m_reachedAt = -1, m_steps = 0;
};

}  // namespace gnplab::evolution
