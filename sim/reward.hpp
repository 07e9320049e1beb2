#pragma once
/// Task reward functions: named pieces a scenario selects, never baked into a controller.
#include <optional>
#include <string_view>

#include "sim/enum_names.hpp"
#include "sim/observation.hpp"
#include "sim/termination.hpp"

namespace gnplab {

enum class RewardKind {
  None,        ///< no reward: controllers do not learn
  BallPursuit, ///< SPEC §3.1 (Pseudo code 7, Appendix A)
  GnpBallPursuit, ///< SPEC §4.1 (Pseudo code 8): GNP-RL's reward in §3.4
};

inline constexpr std::array<EnumName<RewardKind>, 3> kRewardNames{
    {{RewardKind::None, "none"}, {RewardKind::BallPursuit, "ball_pursuit"}, {RewardKind::GnpBallPursuit, "gnp_ball_pursuit"}}};

/// The bonus of Pseudo code 8 for reaching the ball [ours: its size, a few good steps' worth].
inline constexpr double kReachBonus = 50.0;

/// SPEC §3.1: with the old and new angle from ball (degrees), if both are negative and the
/// new is larger, or both positive and the new smaller, r = 30·(1 − new/old); otherwise 10
/// if |new| < 1°, else 0.
constexpr double ballPursuitReward(double oldAngleDeg, double newAngleDeg) {
  const bool closerFromLeft = oldAngleDeg < 0 && newAngleDeg < 0 && newAngleDeg > oldAngleDeg;
  const bool closerFromRight = oldAngleDeg > 0 && newAngleDeg > 0 && newAngleDeg < oldAngleDeg;
  if (closerFromLeft || closerFromRight) return 30.0 * (1.0 - newAngleDeg / oldAngleDeg);
  return (newAngleDeg < 1.0 && newAngleDeg > -1.0) ? 10.0 : 0.0;
}

/// SPEC §4.1 (Pseudo code 8): r = 30·(1 − |new|/|old|) when |angle from ball| shrinks, plus
/// kReachBonus when the ball is reached (centre within kReachDistanceCm).
constexpr double gnpBallPursuitReward(const Observation& before, const Observation& after) {
  const double oldAbs = before.ballAngleDeg < 0 ? -before.ballAngleDeg : before.ballAngleDeg;
  const double newAbs = after.ballAngleDeg < 0 ? -after.ballAngleDeg : after.ballAngleDeg;
  const double turn = newAbs < oldAbs ? 30.0 * (1.0 - newAbs / oldAbs) : 0.0;
  return turn + (after.ballDistanceCm <= kReachDistanceCm ? kReachBonus : 0.0);
}

struct RewardFunction {
  RewardKind kind = RewardKind::None;

  /// The reward of the step from `before` to `after`.
  constexpr double operator()(const Observation& before, const Observation& after) const {
    switch (kind) {
      case RewardKind::None: return 0.0;
      case RewardKind::BallPursuit: return ballPursuitReward(before.ballAngleDeg, after.ballAngleDeg);
      case RewardKind::GnpBallPursuit: return gnpBallPursuitReward(before, after);
    }
    return 0.0;
  }
};

/// "none", "ball_pursuit", "gnp_ball_pursuit".
constexpr std::string_view rewardName(RewardKind kind) { return enumName(kRewardNames, kind); }

}  // namespace gnplab
