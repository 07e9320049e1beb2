#include "sim/reward.hpp"

#include <gtest/gtest.h>

namespace gnplab {

TEST(BallPursuitReward, PseudoCode7) {
  // Both negative and closer to zero: 30·(1 − new/old).
  EXPECT_DOUBLE_EQ(ballPursuitReward(-90.0, -60.0), 30.0 * (1.0 - 60.0 / 90.0));
  // Both positive and smaller.
  EXPECT_DOUBLE_EQ(ballPursuitReward(40.0, 10.0), 30.0 * 0.75);
  // Moving away: nothing.
  EXPECT_EQ(ballPursuitReward(-10.0, -20.0), 0.0);
  EXPECT_EQ(ballPursuitReward(10.0, 20.0), 0.0);
  // Crossing zero is not "both on one side": 10 if now within 1°, else 0.
  EXPECT_EQ(ballPursuitReward(-5.0, 0.5), 10.0);
  EXPECT_EQ(ballPursuitReward(-5.0, 3.0), 0.0);
  // Holding the ball dead ahead.
  EXPECT_EQ(ballPursuitReward(0.0, 0.0), 10.0);
  EXPECT_EQ(ballPursuitReward(0.5, 0.5), 10.0);
  // Closing in from 0.8° to 0.4°: the proportional branch applies first.
  EXPECT_DOUBLE_EQ(ballPursuitReward(0.8, 0.4), 15.0);
  Observation before, after;
  before.ballAngleDeg = -90;
  after.ballAngleDeg = -45;
  EXPECT_DOUBLE_EQ((RewardFunction{RewardKind::BallPursuit})(before, after), 15.0);
  EXPECT_EQ((RewardFunction{RewardKind::None})(before, after), 0.0);
  EXPECT_EQ(parseEnum(kRewardNames, "ball_pursuit"), RewardKind::BallPursuit);
  EXPECT_FALSE(parseEnum(kRewardNames, "fitness"));
}

}  // namespace gnplab
