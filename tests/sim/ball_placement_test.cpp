// The ball placement rule: a reached ball is put at rest somewhere new, on the pitch and away
// from the robot, from the episode's own random stream; the agent acts on the new place.
#include "sim/ball_placement.hpp"

#include <gtest/gtest.h>

#include "controllers/chase_controller.hpp"
#include "sim/episode.hpp"
#include "sim/world_factory.hpp"

namespace gnplab {

TEST(BallPlacement, AReachedBallIsPutSomewhereNewAndTheRobotGoesAfterIt) {
  for (Backend backend : {Backend::Kinematic, Backend::Box2D}) {
    WorldConfig config;
    config.backend = backend;
    const auto world = makeWorld(config);
    StartState start;
    start.robotPosition = {110, 90};
    start.ballPosition = {110, 120};
    world->reset(start);
    ChaseController chase(ChaseConfig{0.5, 25, 1.5, config.field.wheelSeparationCm});
    chase.reset(1);
    BallPlacementRule rule;
    rule.kind = BallPlacementKind::WhenReached;
    Rng rng(3);
    int placements = 0;
    Eigen::Vector2d lastBall = start.ballPosition;
    const EpisodeEnd end = runEpisode(*world, chase, 3000, RewardFunction{}, TerminationRule{}, rule, rng, [&](const StepView& v) {
      if ((v.state.ball.position - lastBall).norm() > 15.0) ++placements;  // a jump no push makes in one step
      lastBall = v.state.ball.position;
      const Field& f = config.field;
      ASSERT_GE(v.state.ball.position.x(), f.ballRadiusCm() - 1e-9);
      ASSERT_LE(v.state.ball.position.x(), f.widthCm - f.ballRadiusCm() + 1e-9);
    });
    EXPECT_EQ(end.steps, 3000);
    EXPECT_GE(placements, 5) << backendName(backend) << ": the chase reaches ball after ball";
  }
  // Drawn positions keep their distance from the robot and stay on the pitch.
  Field f;
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d p = randomBallPosition(f, {50, 50}, 20.0, rng);
    EXPECT_GE((p - Eigen::Vector2d(50, 50)).norm(), 20.0);
    EXPECT_GE(p.x(), f.ballRadiusCm());
    EXPECT_LE(p.y(), f.heightCm - f.ballRadiusCm());
  }
}

TEST(BallPlacement, TheWallBandRulePutsALeavingBallBackIntoTheBand) {
  Field f;
  BallPlacementRule rule;
  rule.kind = BallPlacementKind::WallBand;
  rule.bandCm = 20;
  Rng rng(5);
  Observation o;
  o.robotPosition = {110, 90};
  o.ballPosition = {30, 150};  // 30 cm from Wall 1 and Wall 4: outside the band
  int perWall[4] = {0, 0, 0, 0};
  for (int i = 0; i < 2000; ++i) {
    const auto p = rule(o, f, rng);
    ASSERT_TRUE(p.has_value());
    const double d = distanceToNearestWall(f, *p);
    EXPECT_GE(d, f.ballRadiusCm() - 1e-12);
    EXPECT_LE(d, 20.0 + 1e-12);
    EXPECT_GE(((*p) - o.robotPosition).norm(), rule.minSeparationCm);
    int nearest = 0;
    for (int w = 1; w < 4; ++w) {
      if (f.wallDistance(kWalls[static_cast<std::size_t>(w)], *p) < f.wallDistance(kWalls[static_cast<std::size_t>(nearest)], *p)) nearest = w;
    }
    ++perWall[nearest];
  }
  for (int w = 0; w < 4; ++w) EXPECT_GT(perWall[w], 300) << "every wall's band is used, wall " << w + 1;
  o.ballPosition = {10, 150};  // in the band: left alone
  EXPECT_FALSE(rule(o, f, rng).has_value());
}

}  // namespace gnplab
