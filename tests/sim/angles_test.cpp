#include "sim/angles.hpp"

#include <gtest/gtest.h>

namespace gnplab {

TEST(Angles, NormalizeTo180HalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalizeDeg180(180.0), 180.0);
  EXPECT_DOUBLE_EQ(normalizeDeg180(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(normalizeDeg180(190.0), -170.0);
  EXPECT_DOUBLE_EQ(normalizeDeg180(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(normalizeDeg180(720.0 + 45.0), 45.0);
  EXPECT_DOUBLE_EQ(normalizeDeg180(0.0), 0.0);
}

TEST(Angles, WrapTo360) {
  EXPECT_DOUBLE_EQ(wrapDeg360(360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapDeg360(-90.0), 270.0);
  EXPECT_DOUBLE_EQ(wrapDeg360(725.0), 5.0);
  EXPECT_LT(wrapDeg360(-1e-20), 360.0);
}

TEST(Angles, RelativeAngleSignNegativeIsLeft) {
  // Heading 90 (up), target bearing 180 (to the left): negative.
  EXPECT_DOUBLE_EQ(relativeAngleDeg(90.0, 180.0), -90.0);
  // Heading 90, bearing 0 (to the right): positive.
  EXPECT_DOUBLE_EQ(relativeAngleDeg(90.0, 0.0), 90.0);
  // Across the 0/360 seam.
  EXPECT_DOUBLE_EQ(relativeAngleDeg(350.0, 10.0), -20.0);
}

}  // namespace gnplab
