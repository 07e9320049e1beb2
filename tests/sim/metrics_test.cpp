#include "sim/metrics.hpp"

#include <gtest/gtest.h>

namespace gnplab {

namespace {

void feed(MetricsAccumulator& m, long step, double angle, double distance, double speed, double wallDistance,
          long collisions, bool touching = false) {
  Observation o;
  o.ballAngleDeg = angle;
  o.ballDistanceCm = distance;
  o.robotSpeed = speed;
  o.wallDistanceCm = wallDistance;
  WorldState s;
  s.step = step;
  s.wallCollisions = collisions;
  s.touchingWall = touching;
  m.add(o, s);
}

}  // namespace

TEST(Metrics, TotalsAndWindowsByHand) {
  MetricsConfig options;
  options.windowSteps = 2;
  MetricsAccumulator m(options, 5);
  feed(m, 1, -10, 60, 2.0, 50, 0);  // desired (2.0 at >= 50 cm)
  feed(m, 2, 20, 40, 1.0, 10, 1, true);  // not desired (1.5), near a wall, a collision, touching
  feed(m, 3, -30, 15, 1.0, 14, 1, true); // desired, near a wall, still touching
  feed(m, 4, 40, 5, 0.5, 30, 2, true);   // desired, a collision
  feed(m, 5, 0, 4, 0.0, 30, 2);     // not desired
  m.finish();
  const SpanMetrics& t = m.total();
  EXPECT_EQ(t.steps, 5);
  EXPECT_DOUBLE_EQ(t.meanAbsBallAngleDeg, 20.0);
  EXPECT_DOUBLE_EQ(t.desiredSpeedFraction, 0.6);
  EXPECT_EQ(t.wallCloseSteps, 2);
  EXPECT_EQ(t.wallCollisions, 2);
  EXPECT_EQ(t.wallContactSteps, 3);
  EXPECT_DOUBLE_EQ(t.finalBallDistanceCm, 4.0);
  ASSERT_EQ(m.windows().size(), 3u);
  EXPECT_EQ(m.windows()[0].startStep, 1);
  EXPECT_DOUBLE_EQ(m.windows()[0].meanAbsBallAngleDeg, 15.0);
  EXPECT_EQ(m.windows()[0].wallCollisions, 1);
  EXPECT_EQ(m.windows()[1].startStep, 3);
  EXPECT_DOUBLE_EQ(m.windows()[1].meanAbsBallAngleDeg, 35.0);
  EXPECT_EQ(m.windows()[1].wallCollisions, 1);
  EXPECT_EQ(m.windows()[1].wallCloseSteps, 1);
  EXPECT_EQ(m.windows()[1].wallContactSteps, 2);
  EXPECT_EQ(m.windows()[2].startStep, 5);  // the partial last window
  EXPECT_EQ(m.windows()[2].steps, 1);
  EXPECT_EQ(m.windows()[2].wallCollisions, 0);
}

TEST(Metrics, NoWindowsUnlessAsked) {
  MetricsAccumulator m(MetricsConfig{}, 3);
  feed(m, 1, 5, 10, 1, 50, 0);
  m.finish();
  EXPECT_TRUE(m.windows().empty());
  EXPECT_EQ(m.total().steps, 1);
}

}  // namespace gnplab
