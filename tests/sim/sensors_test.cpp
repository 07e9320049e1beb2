#include "sim/sensors.hpp"

#include <gtest/gtest.h>

namespace gnplab {

namespace {

WorldState stateAt(double x, double y, double heading, double bx, double by) {
  WorldState s;
  s.robot.position = {x, y};
  s.robot.headingDeg = heading;
  s.ball.position = {bx, by};
  return s;
}

}  // namespace

TEST(Sensors, ThesisStartBallOnTheLeftIsMinus90) {
  // thesis §3.3.3: robot at the centre facing Wall 1, ball at (25, 90).
  const Observation o = observe(stateAt(110, 90, 90, 25, 90), Field{});
  EXPECT_DOUBLE_EQ(o.ballAngleDeg, -90.0);
  EXPECT_DOUBLE_EQ(o.ballDistanceCm, 85.0);
}

TEST(Sensors, BallOnTheRightIsPositiveAndAheadIsZero) {
  EXPECT_DOUBLE_EQ(observe(stateAt(110, 90, 90, 200, 90), Field{}).ballAngleDeg, 90.0);
  EXPECT_NEAR(observe(stateAt(110, 90, 90, 110, 150), Field{}).ballAngleDeg, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(observe(stateAt(110, 90, 90, 110, 30), Field{}).ballAngleDeg, 180.0);
  // 45 degrees to the left while heading 0: ball up and to the right of +x is on the left.
  EXPECT_NEAR(observe(stateAt(100, 100, 0, 110, 110), Field{}).ballAngleDeg, -45.0, 1e-12);
}

TEST(Sensors, EachWallCanBeNearestWithDistanceAndAngle) {
  const Field f;
  struct Case {
    double x, y, heading;
    Wall wall;
    double distance, angle;
  };
  const Case cases[] = {
      {110, 170, 90, Wall::Top, 10, 0},       // heading straight at Wall 1
      {212, 90, 90, Wall::Right, 8, 90},      // Wall 2 on the right
      {110, 5, 0, Wall::Bottom, 5, 90},       // heading +x, Wall 3 below = right
      {4, 90, 0, Wall::Left, 4, 180},         // heading away from Wall 4
      {6, 90, 135, Wall::Left, 6, -45},       // Wall 4 ahead-left
  };
  for (const Case& c : cases) {
    const Observation o = observe(stateAt(c.x, c.y, c.heading, 50, 50), f);
    EXPECT_EQ(o.nearestWall, c.wall) << c.x << "," << c.y;
    EXPECT_DOUBLE_EQ(o.wallDistanceCm, c.distance);
    EXPECT_DOUBLE_EQ(o.wallAngleDeg, c.angle) << c.x << "," << c.y;
  }
}

TEST(Sensors, EveryNamedWallIsObserved) {
  const Observation o = observe(stateAt(50, 30, 90, 0, 0), Field{});
  EXPECT_DOUBLE_EQ(o.wallDistance(Wall::Top), 150.0);
  EXPECT_DOUBLE_EQ(o.wallDistance(Wall::Right), 170.0);
  EXPECT_DOUBLE_EQ(o.wallDistance(Wall::Bottom), 30.0);
  EXPECT_DOUBLE_EQ(o.wallDistance(Wall::Left), 50.0);
  EXPECT_DOUBLE_EQ(o.wallAngle(Wall::Top), 0.0);
  EXPECT_DOUBLE_EQ(o.wallAngle(Wall::Right), 90.0);
  EXPECT_DOUBLE_EQ(o.wallAngle(Wall::Bottom), 180.0);
  EXPECT_DOUBLE_EQ(o.wallAngle(Wall::Left), -90.0);
  EXPECT_EQ(o.nearestWall, Wall::Bottom);
  EXPECT_EQ(wallNumber(Wall::Top), 1);
  EXPECT_EQ(wallFromNumber(4), Wall::Left);
}

TEST(Sensors, PoseAndSpeedsPassThrough) {
  WorldState s = stateAt(10, 20, 30, 40, 50);
  s.robot.speed = 1.25;
  s.ball.velocity = {0.5, -0.25};
  const Observation o = observe(s, Field{});
  EXPECT_EQ(o.robotPosition, Eigen::Vector2d(10, 20));
  EXPECT_EQ(o.robotHeadingDeg, 30);
  EXPECT_EQ(o.robotSpeed, 1.25);
  EXPECT_EQ(o.ballPosition, Eigen::Vector2d(40, 50));
  EXPECT_EQ(o.ballVelocity, Eigen::Vector2d(0.5, -0.25));
}

}  // namespace gnplab
