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
  BallPursuit, ///< thesis Pseudo code 7 (Pseudo code 7, Appendix A)
  GnpBallPursuit, ///< thesis §2.4, §3.4 (Pseudo code 8): GNP-RL's reward in §3.4
  WallAvoidancePursuit, ///< thesis chapter 4 (Pseudo code 9): ball pursuit away from walls, turning away near one
  WallAvoidancePursuitAsWritten,  ///< Pseudo code 9 as its text joins the pursuit branch: far *and* heading away
};

inline constexpr std::array<EnumName<RewardKind>, 5> kRewardNames{{{RewardKind::None, "none"},
                                                                   {RewardKind::BallPursuit, "ball_pursuit"},
                                                                   {RewardKind::GnpBallPursuit, "gnp_ball_pursuit"},
                                                                   {RewardKind::WallAvoidancePursuit, "wall_avoidance_pursuit"},
                                                                   {RewardKind::WallAvoidancePursuitAsWritten, "wall_avoidance_pursuit_as_written"}}};

/// Pseudo code 9's "near a wall": closer than this to the nearest wall, cm (thesis chapter 4).
inline constexpr double kWallNearCm = 15.0;

/// The bonus of Pseudo code 8 for reaching the ball [ours: its size, a few good steps' worth].
inline constexpr double kReachBonus = 50.0;

/// thesis Pseudo code 7: with the old and new angle from ball (degrees), if both are negative and the
/// new is larger, or both positive and the new smaller, r = 30·(1 − new/old); otherwise 10
/// if |new| < 1°, else 0.
constexpr double ballPursuitReward(double oldAngleDeg, double newAngleDeg) {
  const bool closerFromLeft = oldAngleDeg < 0 && newAngleDeg < 0 && newAngleDeg > oldAngleDeg;
  const bool closerFromRight = oldAngleDeg > 0 && newAngleDeg > 0 && newAngleDeg < oldAngleDeg;
  if (closerFromLeft || closerFromRight) return 30.0 * (1.0 - newAngleDeg / oldAngleDeg);
  return (newAngleDeg < 1.0 && newAngleDeg > -1.0) ? 10.0 : 0.0;
}

/// thesis §2.4, §3.4 (Pseudo code 8): r = 30·(1 − |new|/|old|) when |angle from ball| shrinks, plus
/// kReachBonus when the ball is reached (centre within kReachDistanceCm).
constexpr double gnpBallPursuitReward(const Observation& before, const Observation& after) {
  const double oldAbs = before.ballAngleDeg < 0 ? -before.ballAngleDeg : before.ballAngleDeg;
  const double newAbs = after.ballAngleDeg < 0 ? -after.ballAngleDeg : after.ballAngleDeg;
  const double turn = newAbs < oldAbs ? 30.0 * (1.0 - newAbs / oldAbs) : 0.0;
  return turn + (after.ballDistanceCm <= kReachDistanceCm ? kReachBonus : 0.0);
}

/// thesis chapter 4 (Pseudo code 9), branching on the state the step started from: far from the nearest
/// wall (≥ kWallNearCm) or heading away from it (|angle from wall| ≥ 90°), the ball-pursuit
/// reward of §3.1; near it and heading towards it, r = 30·(1 − |old|/|new|) when the |angle
/// from that wall| grew but stays below 90°, 10 when it reached 90° or more (turned away), else 0.
/// `asWritten`: the pursuit branch needs far *and* heading away, as the thesis's text has it; every
/// other state (near, or heading towards the nearest wall) takes the wall branch.
constexpr double wallAvoidancePursuitReward(const Observation& before, const Observation& after, bool asWritten = false) {
  const double oldAbs = before.wallAngleDeg < 0 ? -before.wallAngleDeg : before.wallAngleDeg;
  const bool far = before.wallDistanceCm >= kWallNearCm, away = oldAbs >= 90.0;
  if (asWritten ? far && away : far || away) return ballPursuitReward(before.ballAngleDeg, after.ballAngleDeg);
  const double next = after.wallAngle(before.nearestWall);  // the same wall, after the step
  const double newAbs = next < 0 ? -next : next;
  if (newAbs >= 90.0) return 10.0;
  return newAbs > oldAbs ? 30.0 * (1.0 - oldAbs / newAbs) : 0.0;
}

struct RewardFunction {
  RewardKind kind = RewardKind::None;

  /// The reward of the step from `before` to `after`.
  constexpr double operator()(const Observation& before, const Observation& after) const {
    switch (kind) {
      case RewardKind::None: return 0.0;
      case RewardKind::BallPursuit: return ballPursuitReward(before.ballAngleDeg, after.ballAngleDeg);
      case RewardKind::GnpBallPursuit: return gnpBallPursuitReward(before, after);
      case RewardKind::WallAvoidancePursuit: return wallAvoidancePursuitReward(before, after);
      case RewardKind::WallAvoidancePursuitAsWritten: return wallAvoidancePursuitReward(before, after, true);
    }
    return 0.0;
  }
};

/// "none", "ball_pursuit", "gnp_ball_pursuit", "wall_avoidance_pursuit", "wall_avoidance_pursuit_as_written".
constexpr std::string_view rewardName(RewardKind kind) { return enumName(kRewardNames, kind); }

}  // namespace gnplab
