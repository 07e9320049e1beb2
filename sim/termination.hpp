#pragma once
/// Task termination rules: named pieces a scenario selects (thesis §2.4, §3.4: an individual's run
/// ends when the robot reaches the ball or is too far from it). An episode that ends by a
/// rule is `terminated` (no bootstrap); one that ends by its step count is `truncated`.
#include <array>
#include <vector>

#include "sim/enum_names.hpp"
#include "sim/observation.hpp"

namespace gnplab {

/// The ball counts as reached within this centre distance, cm [ours]: a little beyond corner
/// contact (3.75·√2 + 1.5 = 6.8 cm). The default of ball_reached and of the reach metric.
inline constexpr double kReachDistanceCm = 7.0;
/// The default distance of too_far_from_ball, cm [ours].
inline constexpr double kTooFarFromBallCm = 150.0;

enum class TerminationKind {
  BallReached,     ///< the ball is within `distanceCm` of the robot centre
  TooFarFromBall,  ///< the ball is farther than `distanceCm` from the robot centre
};
inline constexpr std::array<EnumName<TerminationKind>, 2> kTerminationNames{
    {{TerminationKind::BallReached, "ball_reached"}, {TerminationKind::TooFarFromBall, "too_far_from_ball"}}};

/// The default distance of a rule, cm.
constexpr double defaultTerminationDistanceCm(TerminationKind kind) {
  return kind == TerminationKind::BallReached ? kReachDistanceCm : kTooFarFromBallCm;
}

struct TerminationCondition {
  TerminationKind kind = TerminationKind::BallReached;
  double distanceCm = kReachDistanceCm;  ///< cm

  constexpr bool holds(const Observation& o) const {
    return kind == TerminationKind::BallReached ? o.ballDistanceCm <= distanceCm : o.ballDistanceCm > distanceCm;
  }
};

/// The episode ends as soon as any condition holds after a step; no condition: never.
struct TerminationRule {
  std::vector<TerminationCondition> any;

  bool operator()(const Observation& after) const {
    for (const TerminationCondition& c : any) {
      if (c.holds(after)) return true;
    }
    return false;
  }
};

}  // namespace gnplab
