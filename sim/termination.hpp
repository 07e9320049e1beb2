#pragma once
/// Task termination rules: named pieces a scenario selects (SPEC §4.1: an individual's run
/// ends when the robot reaches the ball or is too far from it). An episode that ends by a
/// rule is `terminated` (no bootstrap); one that ends by its step count is `truncated`.
#include <array>
#include <vector>

#include "sim/enum_names.hpp"
#include "sim/observation.hpp"

namespace gnplab {

enum class TerminationKind {
  BallReached,     ///< the ball is within `distanceCm` of the robot centre
  TooFarFromBall,  ///< the ball is farther than `distanceCm` from the robot centre
};
inline constexpr std::array<EnumName<TerminationKind>, 2> kTerminationNames{
    {{TerminationKind::BallReached, "ball_reached"}, {TerminationKind::TooFarFromBall, "too_far_from_ball"}}};

struct TerminationCondition {
  TerminationKind kind = TerminationKind::BallReached;
  double distanceCm = 7.0;  ///< cm; ball_reached default: a little beyond corner contact (3.75·√2 + 1.5 = 6.8)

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
