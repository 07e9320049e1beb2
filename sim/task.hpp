#pragma once
/// The task: what the robot is asked to do, from where, and how an episode ends (Gymnasium's
/// env, pagmo's problem without the fitness).
#include <vector>

#include "sim/ball_placement.hpp"
#include "sim/environment.hpp"
#include "sim/reward.hpp"
#include "sim/termination.hpp"

namespace gnplab {

struct TaskConfig {
  std::vector<Environment> environments;      ///< the episodes of a run, in order (at least one)
  RewardFunction reward;                      ///< what online learners learn from
  TerminationRule termination;                ///< ends an episode early (terminated); none: never
  BallPlacementRule ballPlacement;            ///< puts the ball somewhere new during an episode
  std::vector<Environment> testEnvironments;  ///< held out: only measured, never learned from
  /// Deliver the reward in test episodes too, for a method whose behaviour adapts online
  /// within an episode (GNP-RL picks sub-nodes by values it updates as it goes). Each test
  /// episode runs on a copy of the controller, so nothing a test teaches is kept.
  bool testReward = false;
};

}  // namespace gnplab
