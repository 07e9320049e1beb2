#include "sim/wheel_command.hpp"

#include <gtest/gtest.h>

#include "sim/speed_table.hpp"

namespace gnplab {

TEST(WheelCommand, TurnAndSpeedToWheels) {
  const double L = 6.8;
  const WheelCommand w = toWheels(Drive{25.0, 0.6}, L);
  const double half = degToRad(25.0) * L / 2;
  EXPECT_DOUBLE_EQ(w.right, 0.6 + half);
  EXPECT_DOUBLE_EQ(w.left, 0.6 - half);
  // A positive (left) turn speeds up the right wheel.
  EXPECT_GT(w.right, w.left);
}

TEST(WheelCommand, RoundTripsBothWays) {
  const double L = 6.8;
  for (double turn : {-25.0, -5.0, -1.0, 0.0, 1.0, 5.0, 25.0}) {
    for (double speed : {-1.0, 0.0, 0.6, 2.0}) {
      const Drive d = toDrive(toWheels(Drive{turn, speed}, L), L);
      EXPECT_NEAR(d.turnDeg, turn, 1e-12);
      EXPECT_NEAR(d.speed, speed, 1e-12);
    }
  }
  const WheelCommand w{0.3, 1.7};
  const WheelCommand back = toWheels(toDrive(w, L), L);
  EXPECT_NEAR(back.left, w.left, 1e-12);
  EXPECT_NEAR(back.right, w.right, 1e-12);
}

TEST(SpeedTable, ThresholdsOfTheChapter5SpeedTable) {
  EXPECT_EQ(desiredSpeedForDistance(9.99), 0.5);
  EXPECT_EQ(desiredSpeedForDistance(10.0), 1.0);
  EXPECT_EQ(desiredSpeedForDistance(19.99), 1.0);
  EXPECT_EQ(desiredSpeedForDistance(20.0), 1.5);
  EXPECT_EQ(desiredSpeedForDistance(49.99), 1.5);
  EXPECT_EQ(desiredSpeedForDistance(50.0), 2.0);
  EXPECT_TRUE(isDesiredSpeed(1.75, 60.0, 0.3));
  EXPECT_FALSE(isDesiredSpeed(1.6, 60.0, 0.3));
}

}  // namespace gnplab
