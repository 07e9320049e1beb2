// Conformance tests that every World backend passes: straight lines, spinning in
// place, circles of the predicted radius, containment under extreme commands, rejected NaN,
// a ball that slows and stops, kicks, collisions and determinism.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sim/angles.hpp"
#include "sim/random.hpp"
#include "sim/world_factory.hpp"

namespace gnplab {

namespace {

struct CircleFit {
  Eigen::Vector2d centre;
  double radius = 0.0;
  double maxResidual = 0.0;  ///< max |distance from centre − radius|
};

/// Least-squares (Kåsa) circle through points, on centred coordinates for conditioning.
CircleFit fitCircle(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d q = points[i] - mean;
    a.row(static_cast<Eigen::Index>(i)) << 2 * q.x(), 2 * q.y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = q.squaredNorm();
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  CircleFit fit;
  fit.centre = mean + Eigen::Vector2d(s(0), s(1));
  fit.radius = std::sqrt(s(2) + s(0) * s(0) + s(1) * s(1));
  for (const auto& p : points) fit.maxResidual = std::max(fit.maxResidual, std::abs((p - fit.centre).norm() - fit.radius));
  return fit;
}

struct BackendCase {
  Backend backend;
  double headingTolDeg;  ///< how straight "straight" is
  double lineTolCm;
};

class WorldConformance : public ::testing::TestWithParam<BackendCase> {
 protected:
  std::unique_ptr<World> make(const WorldConfig& base = {}) const {
    WorldConfig c = base;
    c.backend = GetParam().backend;
    return makeWorld(c);
  }
  bool kinematic() const { return GetParam().backend == Backend::Kinematic; }
};

StartState start(double x, double y, double heading, double speed, Eigen::Vector2d ball = {200, 170}) {
  StartState s;
  s.robotPosition = {x, y};
  s.robotHeadingDeg = heading;
  s.robotSpeed = speed;
  s.ballPosition = ball;
  return s;
}

}  // namespace

TEST_P(WorldConformance, EqualWheelSpeedsDriveStraight) {
  auto world = make();
  world->reset(start(30, 90, 0, 1.0));
  for (int i = 0; i < 100; ++i) world->step({1.0, 1.0});
  const RobotState& r = world->state().robot;
  EXPECT_NEAR(normalizeDeg180(r.headingDeg), 0.0, GetParam().headingTolDeg);
  EXPECT_NEAR(r.position.y(), 90.0, GetParam().lineTolCm);
  EXPECT_NEAR(r.position.x(), 130.0, kinematic() ? 1e-9 : 1.0);
  EXPECT_NEAR(r.speed, 1.0, kinematic() ? 1e-12 : 0.01);
}

TEST_P(WorldConformance, OppositeWheelSpeedsSpinInPlace) {
  auto world = make();
  world->reset(start(110, 90, 0, 0.0));
  const double L = world->field().wheelSeparationCm;
  const double turnPerStep = radToDeg(2.0 / L);  // (v_r − v_l)/L with v_r = 1, v_l = −1
  double turned = 0.0, previous = world->state().robot.headingDeg;
  for (int i = 0; i < 120; ++i) {
    world->step({-1.0, 1.0});
    turned += normalizeDeg180(world->state().robot.headingDeg - previous);
    previous = world->state().robot.headingDeg;
  }
  EXPECT_NEAR((world->state().robot.position - Eigen::Vector2d(110, 90)).norm(), 0.0, kinematic() ? 1e-9 : 0.3);
  // Box2D accelerates from rest within a few steps; compare the turn over the whole run.
  EXPECT_NEAR(turned, 120 * turnPerStep, kinematic() ? 1e-6 : 0.05 * 120 * turnPerStep);
}

TEST_P(WorldConformance, UnequalWheelSpeedsTraceThePredictedCircle) {
  WorldConfig config;
  if (kinematic()) config.kinematic.motion = KinematicMotion::Arc;
  auto world = make(config);
  const double vl = 0.8, vr = 1.2, L = config.field.wheelSeparationCm;
  const double predicted = 0.5 * L * (vr + vl) / (vr - vl);  // 17 cm
  world->reset(start(110, 60, 0, 1.0));
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 400; ++i) {
    world->step({vl, vr});
    if (i >= 100) points.push_back(world->state().robot.position);
  }
  const CircleFit fit = fitCircle(points);
  if (kinematic()) {
    EXPECT_NEAR(fit.radius, predicted, 1e-9);
    EXPECT_LT(fit.maxResidual, 1e-9);
  } else {
    RecordProperty("box2d_radius_cm", std::to_string(fit.radius));
    EXPECT_NEAR(fit.radius, predicted, 0.03 * predicted) << "Box2D radius " << fit.radius;
    EXPECT_LT(fit.maxResidual, 0.05 * predicted);
  }
}

TEST(KinematicWorld, EulerMotionIsTheThesisPolygon) {
  // The thesis's model turns then moves: the positions are the vertices of a regular polygon
  // with side v and exterior angle ω, whose circumradius v / (2 sin(ω/2)) tends to R as ω → 0.
  KinematicWorld world(Field{}, KinematicConfig{});
  const double vl = 0.8, vr = 1.2, L = Field{}.wheelSeparationCm;
  const double omega = (vr - vl) / L, v = 0.5 * (vl + vr);
  world.reset(start(110, 60, 0, 1.0));
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 300; ++i) {
    world.step({vl, vr});
    points.push_back(world.state().robot.position);
  }
  const CircleFit fit = fitCircle(points);
  EXPECT_NEAR(fit.radius, v / (2 * std::sin(omega / 2)), 1e-9);
  EXPECT_LT(fit.maxResidual, 1e-9);
}

TEST(KinematicWorld, AccelerationLimitsRampTheSpeedAndTheTurnToTheCommand) {
  KinematicConfig params;
  params.speedAccelerationLimit = 0.25;
  params.turnAccelerationLimitDeg = 2.0;
  KinematicWorld world(Field{}, params);
  const double L = Field{}.wheelSeparationCm;
  world.reset(start(110, 90, 0, 0.0));
  for (int k = 1; k <= 6; ++k) {
    world.step(toWheels({5.0, 1.0}, L));
    const Drive d = toDrive({world.state().robot.leftWheel, world.state().robot.rightWheel}, L);
    EXPECT_NEAR(d.speed, std::min(1.0, 0.25 * k), 1e-12) << k;
    EXPECT_NEAR(d.turnDeg, std::min(5.0, 2.0 * k), 1e-12) << k;
  }
  world.step({0.0, 0.0});  // braking is limited too
  const Drive d = toDrive({world.state().robot.leftWheel, world.state().robot.rightWheel}, L);
  EXPECT_NEAR(d.speed, 0.75, 1e-12);
  EXPECT_NEAR(d.turnDeg, 3.0, 1e-12);
}

TEST_P(WorldConformance, RobotAndBallNeverLeaveThePitchUnderExtremeCommands) {
  auto world = make();
  const Field& f = world->field();
  world->reset(start(20, 20, 225, 0.0, {12, 12}));
  Rng rng(7);
  const double tol = 0.25;  // Box2D's contact slop, cm
  for (int i = 0; i < 3000; ++i) {
    const double big = (i % 3 == 0) ? 1e9 : f.maxWheelSpeed;
    const WheelCommand c{rng.uniform(-big, big), rng.uniform(-big, big)};
    world->step(i % 500 < 250 ? WheelCommand{big, big} : c);
    const WorldState& s = world->state();
    ASSERT_GE(s.robot.position.x(), f.robotHalfCm() - tol) << "step " << i;
    ASSERT_LE(s.robot.position.x(), f.widthCm - f.robotHalfCm() + tol) << "step " << i;
    ASSERT_GE(s.robot.position.y(), f.robotHalfCm() - tol) << "step " << i;
    ASSERT_LE(s.robot.position.y(), f.heightCm - f.robotHalfCm() + tol) << "step " << i;
    ASSERT_GE(s.ball.position.x(), f.ballRadiusCm() - tol) << "step " << i;
    ASSERT_LE(s.ball.position.x(), f.widthCm - f.ballRadiusCm() + tol) << "step " << i;
    ASSERT_GE(s.ball.position.y(), f.ballRadiusCm() - tol) << "step " << i;
    ASSERT_LE(s.ball.position.y(), f.heightCm - f.ballRadiusCm() + tol) << "step " << i;
    ASSERT_LE(std::abs(s.robot.leftWheel), f.maxWheelSpeed + 0.5);
  }
  EXPECT_GT(world->state().wallCollisions, 0);
}

TEST_P(WorldConformance, NonFiniteCommandsAreRejectedAndStateIsKept) {
  auto world = make();
  world->reset(start(110, 90, 90, 0.5));
  world->step({0.5, 0.5});
  const WorldState before = world->state();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const WheelCommand bad : {WheelCommand{nan, 0}, WheelCommand{0, nan}, WheelCommand{inf, 0}, WheelCommand{0, -inf}}) {
    EXPECT_THROW(world->step(bad), std::invalid_argument);
    EXPECT_EQ(world->state().step, before.step);
    EXPECT_EQ(world->state().robot.position, before.robot.position);
    EXPECT_TRUE(world->state().robot.position.allFinite());
  }
}

TEST_P(WorldConformance, APushedBallSlowsDownAndStops) {
  auto world = make();
  StartState s = start(30, 30, 0, 0.0, {60, 120});
  s.ballVelocity = {2.0, 0.0};
  world->reset(s);
  double previousSpeed = 2.0 + 1e-9;
  for (int i = 0; i < 600; ++i) {
    world->step({0, 0});
    const double speed = world->state().ball.velocity.norm();
    ASSERT_LE(speed, previousSpeed + 1e-6) << "step " << i;
    previousSpeed = speed;
  }
  EXPECT_LT(world->state().ball.velocity.norm(), 1e-3);
  const double rolled = world->state().ball.position.x() - 60.0;
  EXPECT_GT(rolled, 20.0);  // the thesis's simulator, Appendix A: a kicked ball rolls a plausible 20–60 cm
  EXPECT_LT(rolled, 60.0);
  EXPECT_NEAR(world->state().ball.position.y(), 120.0, 0.1);
}

TEST_P(WorldConformance, DrivingIntoTheBallPushesItAlongTheHeading) {
  auto world = make();
  world->reset(start(60, 90, 0, 1.5, {75, 90}));
  for (int i = 0; i < 30; ++i) world->step({1.5, 1.5});
  const BallState& b = world->state().ball;
  EXPECT_GT(b.position.x(), world->state().robot.position.x() + world->field().robotHalfCm());
  EXPECT_GT(b.velocity.x(), 0.5);
  EXPECT_NEAR(b.position.y(), 90.0, 0.5);
}

TEST_P(WorldConformance, DrivingIntoAWallCountsOneCollision) {
  auto world = make();
  world->reset(start(110, 160, 90, 1.0));
  for (int i = 0; i < 60; ++i) world->step({1.0, 1.0});
  const WorldState& s = world->state();
  EXPECT_TRUE(s.touchingWall);
  EXPECT_EQ(s.wallCollisions, 1);
  EXPECT_NEAR(s.robot.position.y(), world->field().heightCm - world->field().robotHalfCm(), kinematic() ? 1e-9 : 0.25);
  for (int i = 0; i < 60; ++i) world->step({-1.0, -1.0});  // back off: contact ends
  EXPECT_FALSE(world->state().touchingWall);
  EXPECT_EQ(world->state().wallCollisions, 1);
}

TEST_P(WorldConformance, ScrapingAlongAWallIsOneCollisionAndANewApproachAnother) {
  auto world = make();
  const double rearm = world->field().collisionRearmCm;
  world->reset(start(110, 160, 90, 1.0));
  const auto driveUntil = [&](double speed, auto done) {
    for (int i = 0; i < 400 && !done(world->state()); ++i) world->step({speed, speed});
  };
  const auto clearance = [&](const WorldState& s) {
    const double h = degToRad(s.robot.headingDeg);
    return world->field().bodyClearanceCm(s.robot.position, std::cos(h), std::sin(h));
  };
  for (int bump = 0; bump < 3; ++bump) {  // in and out by less than the re-arm margin
    driveUntil(0.5, [](const WorldState& s) { return s.touchingWall; });
    ASSERT_TRUE(world->state().touchingWall);
    driveUntil(-0.2, [&](const WorldState& s) { return !s.touchingWall && clearance(s) > 0.2 * rearm; });
    ASSERT_FALSE(world->state().touchingWall);
    ASSERT_LT(clearance(world->state()), rearm);
  }
  EXPECT_EQ(world->state().wallCollisions, 1) << "a contact that flickers is one collision";
  driveUntil(-0.5, [&](const WorldState& s) { return clearance(s) > 2 * rearm; });
  driveUntil(0.5, [](const WorldState& s) { return s.touchingWall; });
  EXPECT_EQ(world->state().wallCollisions, 2) << "backing off clear of the wall and returning is a new collision";
}

TEST_P(WorldConformance, SameCommandsGiveIdenticalStates) {
  auto a = make();
  auto b = make();
  StartState s = start(40, 50, 30, 0.5, {70, 70});
  s.ballVelocity = {-0.5, 0.3};
  a->reset(s);
  b->reset(s);
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    const WheelCommand c{rng.uniform(-2, 3), rng.uniform(-2, 3)};
    a->step(c);
    b->step(c);
  }
  EXPECT_EQ(a->state().robot.position, b->state().robot.position);
  EXPECT_EQ(a->state().ball.position, b->state().ball.position);
  // reset() really starts over.
  const Eigen::Vector2d end = a->state().robot.position;
  a->reset(s);
  Rng again(3);
  for (int i = 0; i < 500; ++i) a->step({again.uniform(-2, 3), again.uniform(-2, 3)});
  EXPECT_EQ(a->state().robot.position, end);
}

INSTANTIATE_TEST_SUITE_P(Backends, WorldConformance,
                         ::testing::Values(BackendCase{Backend::Kinematic, 1e-12, 1e-9},
                                           BackendCase{Backend::Box2D, 0.5, 0.3}),
                         [](const auto& param) { return std::string(backendName(param.param.backend)); });

}  // namespace gnplab
