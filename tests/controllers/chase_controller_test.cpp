#include "controllers/chase_controller.hpp"

#include <gtest/gtest.h>

#include "sim/episode.hpp"
#include "sim/kinematic_world.hpp"

namespace gnplab {

TEST(ChaseController, TurnsTowardsTheBall) {
  ChaseController chase(ChaseConfig{});
  Observation left;
  left.ballAngleDeg = -40.0;  // ball on the left → turn left (positive): right wheel faster
  const Drive d = toDrive(chase.act(left), ChaseConfig{}.wheelSeparationCm);
  EXPECT_NEAR(d.turnDeg, 20.0, 1e-9);
  EXPECT_NEAR(d.speed, 1.0, 1e-12);
  Observation right;
  right.ballAngleDeg = 170.0;
  EXPECT_NEAR(toDrive(chase.act(right), ChaseConfig{}.wheelSeparationCm).turnDeg, -25.0, 1e-9);  // saturated
}

TEST(ChaseController, ReachesAStillBallFromTheThesisStart) {
  KinematicWorld world(Field{}, KinematicConfig{});
  StartState start;  // thesis §3.3.3: (110, 90) facing Wall 1, ball at (25, 90) on the left
  world.reset(start);
  ChaseController chase(ChaseConfig{});
  long reached = -1;
  runEpisode(world, chase, 200, [&](const StepView& v) {
    if (reached < 0 && v.after.ballDistanceCm <= Field{}.robotHalfCm() + Field{}.ballRadiusCm() + 0.5) reached = v.state.step;
  });
  EXPECT_GT(reached, 0);
  EXPECT_LT(reached, 100);  // 85 cm at 1 cm/step plus the turn
  const auto copy = chase.clone();
  EXPECT_EQ(copy->name(), "chase");
}

}  // namespace gnplab
