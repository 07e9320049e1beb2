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

TEST(WallAvoidancePursuitReward, EachBranchOfPseudoCode9) {
  Observation before, after;
  before.nearestWall = Wall::Top;
  before.ballAngleDeg = -90;
  after.ballAngleDeg = -45;  // the pursuit reward would be 15
  const auto set = [](Observation& o, double wallDistance, double wallAngle) {
    o.wallDistanceCm = wallDistance;
    o.wallAngleDeg = wallAngle;
    o.wallAnglesDeg[static_cast<int>(Wall::Top)] = wallAngle;
  };
  // Far from the wall: the ball-pursuit reward of §3.1, whatever the wall angle does.
  set(before, 40, 10);
  set(after, 39, 5);
  EXPECT_DOUBLE_EQ(wallAvoidancePursuitReward(before, after), 15.0);
  // Near the wall but heading away from it (|angle| >= 90): pursuit again.
  set(before, 10, 120);
  set(after, 9, 100);
  EXPECT_DOUBLE_EQ(wallAvoidancePursuitReward(before, after), 15.0);
  // Near and heading towards it: turning away (|angle| grows below 90) earns 30·(1 − old/new).
  set(before, 10, -20);
  set(after, 10, -40);
  EXPECT_DOUBLE_EQ(wallAvoidancePursuitReward(before, after), 30.0 * (1.0 - 20.0 / 40.0));
  // ... turning to 90° or more earns 10 ...
  set(after, 11, 95);
  EXPECT_DOUBLE_EQ(wallAvoidancePursuitReward(before, after), 10.0);
  // ... and turning further into it earns nothing, however the ball angle changed.
  set(after, 9, -10);
  EXPECT_DOUBLE_EQ(wallAvoidancePursuitReward(before, after), 0.0);
  // The branch is taken on the wall the step started near: after the step another wall may be
  // nearest, but the angle is read from the same one.
  set(after, 9, -10);
  after.nearestWall = Wall::Left;
  after.wallAnglesDeg[static_cast<int>(Wall::Top)] = -60;
  EXPECT_DOUBLE_EQ(wallAvoidancePursuitReward(before, after), 30.0 * (1.0 - 20.0 / 60.0));
  EXPECT_EQ(parseEnum(kRewardNames, "wall_avoidance_pursuit"), RewardKind::WallAvoidancePursuit);
  // As the text has it, pursuit needs far *and* heading away: near and heading away, turning
  // further away pays the wall branch's +10; in the open heading towards the wall, too.
  const RewardFunction asWritten{parseEnum(kRewardNames, "wall_avoidance_pursuit_as_written").value()};
  before.nearestWall = after.nearestWall = Wall::Top;
  set(before, 10, 120);
  set(after, 9, 100);
  EXPECT_DOUBLE_EQ(asWritten(before, after), 10.0) << "near, heading away";
  set(before, 40, 10);
  set(after, 39, 5);
  EXPECT_DOUBLE_EQ(asWritten(before, after), 0.0) << "far, heading towards: turning into it earns nothing";
  set(before, 40, 120);
  set(after, 39, 100);
  EXPECT_DOUBLE_EQ(asWritten(before, after), 15.0) << "far and heading away: pursuit";
}

}  // namespace gnplab
