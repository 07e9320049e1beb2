// The contact model tells the truth: checked independently of the worlds' own
// geometry, every step, over many seeded random runs and the known hard cases, on both
// backends: the ball never overlaps the robot square by more than 0.05 cm, and neither body
// leaves the pitch. Plus: a blocked robot reports the distance it travelled, a saturated motor
// pair keeps the turn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/angles.hpp"
#include "sim/random.hpp"
#include "sim/world_factory.hpp"

namespace gnplab {

namespace {

constexpr double kOverlapToleranceCm = 0.05;
constexpr double kInsideToleranceCm = 0.05;

/// How deep the ball's disc reaches into the robot's square (≤ 0: no overlap), computed here
/// from the state alone.
double ballRobotOverlap(const WorldState& s, const Field& f) {
  const double h = f.robotHalfCm(), r = f.ballRadiusCm();
  const double th = degToRad(s.robot.headingDeg);
  const Eigen::Vector2d d = s.ball.position - s.robot.position;
  const double lx = std::cos(th) * d.x() + std::sin(th) * d.y();
  const double ly = -std::sin(th) * d.x() + std::cos(th) * d.y();
  const double qx = std::clamp(lx, -h, h), qy = std::clamp(ly, -h, h);
  const double outside = std::hypot(lx - qx, ly - qy);
  if (outside > 0.0) return r - outside;
  return r + std::min(h - std::abs(lx), h - std::abs(ly));  // centre inside the square
}

/// How far the robot's corners or the ball's disc reach beyond the pitch (≤ 0: inside).
double outsidePitch(const WorldState& s, const Field& f) {
  const double th = degToRad(s.robot.headingDeg);
  const double e = f.robotHalfCm() * (std::abs(std::cos(th)) + std::abs(std::sin(th)));
  const double r = f.ballRadiusCm();
  const Eigen::Vector2d& p = s.robot.position;
  const Eigen::Vector2d& b = s.ball.position;
  return std::max({e - p.x(), p.x() + e - f.widthCm, e - p.y(), p.y() + e - f.heightCm, r - b.x(), b.x() + r - f.widthCm,
                   r - b.y(), b.y() + r - f.heightCm});
}

}  // namespace

class ContactInvariants : public ::testing::TestWithParam<Backend> {
 protected:
  /// Step a world with commands from `command(step)` and check the invariants after each step.
  template <class Command>
  void expectInvariants(const StartState& start, long steps, Command&& command, const std::string& what) {
    WorldConfig config;
    config.backend = GetParam();
    const auto world = makeWorld(config);
    world->reset(start);
    for (long t = 0; t < steps; ++t) {
      world->step(command(t, world->state()));
      const WorldState& s = world->state();
      const double overlap = ballRobotOverlap(s, config.field);
      ASSERT_LE(overlap, kOverlapToleranceCm) << what << ": step " << t + 1 << " ball " << s.ball.position.transpose()
                                              << " robot " << s.robot.position.transpose() << " heading " << s.robot.headingDeg;
      ASSERT_LE(outsidePitch(s, config.field), kInsideToleranceCm) << what << ": step " << t + 1;
      ASSERT_TRUE(std::isfinite(s.ball.position.x()) && std::isfinite(s.robot.position.x())) << what;
    }
  }
};

TEST_P(ContactInvariants, ABallSqueezedAgainstAWallStaysBetweenRobotAndWall) {
  // Robot at (30, 90) heading 180° drives into a ball at (15, 90) against Wall 4.
  StartState s;
  s.robotPosition = {30, 90};
  s.robotHeadingDeg = 180;
  s.ballPosition = {15, 90};
  WorldConfig config;
  config.backend = GetParam();
  const auto world = makeWorld(config);
  world->reset(s);
  for (int t = 0; t < 120; ++t) {
    world->step({1.0, 1.0});
    const WorldState& st = world->state();
    ASSERT_LE(ballRobotOverlap(st, config.field), kOverlapToleranceCm) << "step " << t + 1;
    ASSERT_LT(st.ball.position.x(), st.robot.position.x()) << "step " << t + 1 << ": the ball passed to the robot's back";
  }
  expectInvariants(s, 300, [](long, const WorldState&) { return WheelCommand{3.0, 3.0}; }, "squeeze at full speed");
}

TEST_P(ContactInvariants, CornerSqueezesHoldTheBall) {
  // Into each corner, heading diagonally and flat, with the ball in the corner.
  const struct {
    double x, y, heading, bx, by;
  } cases[] = {{20, 20, 225, 2, 2}, {200, 160, 45, 218, 178}, {20, 160, 135, 1.5, 178.5}, {200, 20, 315, 218.5, 1.5},
               {20, 20, 180, 5, 5},  {200, 160, 90, 215, 176}};
  for (const auto& c : cases) {
    StartState s;
    s.robotPosition = {c.x, c.y};
    s.robotHeadingDeg = c.heading;
    s.ballPosition = {c.bx, c.by};
    expectInvariants(s, 250, [](long t, const WorldState&) { return WheelCommand{t % 40 < 30 ? 2.5 : 1.0, 2.5}; },
                     "corner " + std::to_string(c.x) + "," + std::to_string(c.y));
  }
}

TEST_P(ContactInvariants, AFastBallDoesNotTunnelThroughTheRobot) {
  // A ball at 20 cm/step towards a parked robot: without a swept test it jumps past it.
  StartState s;
  s.robotPosition = {110, 90};
  s.robotHeadingDeg = 90;
  s.ballPosition = {40, 90};
  s.ballVelocity = {20, 0};
  WorldConfig config;
  config.backend = GetParam();
  const auto world = makeWorld(config);
  world->reset(s);
  for (int t = 0; t < 10; ++t) {
    world->step({0.0, 0.0});
    ASSERT_LT(world->state().ball.position.x(), 110.0) << "step " << t + 1 << ": the ball went through the robot";
  }
  expectInvariants(s, 100, [](long, const WorldState&) { return WheelCommand{0.0, 0.0}; }, "fast ball");
}

TEST_P(ContactInvariants, ManySeededRandomRunsKeepBothBodiesApartAndInside) {
  const Field field;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    Rng rng(seed);
    StartState s;
    s.robotPosition = {rng.uniform(10, 210), rng.uniform(10, 170)};
    s.robotHeadingDeg = rng.uniform(0, 360);
    s.ballPosition = {rng.uniform(2, 218), rng.uniform(2, 178)};
    s.ballVelocity = {rng.uniform(-8, 8), rng.uniform(-8, 8)};
    // Chase the ball with random turns and speeds, often flat out: it ends up against walls.
    Rng commands(seed * 7919);
    expectInvariants(s, 1500,
                     [&](long, const WorldState& st) {
                       const Eigen::Vector2d d = st.ball.position - st.robot.position;
                       const double bearing = radToDeg(std::atan2(d.y(), d.x()));
                       const double turn = std::clamp(normalizeDeg180(bearing - st.robot.headingDeg), -25.0, 25.0) +
                                           commands.uniform(-10, 10);
                       return toWheels(Drive{turn, commands.uniform(0.0, 3.0)}, field.wheelSeparationCm);
                     },
                     "seed " + std::to_string(seed));
  }
}

TEST_P(ContactInvariants, PlaceBallMovesTheBallDuringAnEpisodeAndKeepsTheCounters) {
  WorldConfig config;
  config.backend = GetParam();
  const auto world = makeWorld(config);
  StartState s;
  s.robotPosition = {110, 176.25};  // flat against Wall 1
  s.robotHeadingDeg = 90;
  world->reset(s);
  world->step({1.0, 1.0});  // pressing into Wall 1: one collision
  const long collisions = world->state().wallCollisions;
  const long step = world->state().step;
  EXPECT_EQ(collisions, 1);
  world->placeBall({50, 20}, {0.0, 1.0});
  EXPECT_EQ(world->state().ball.position, Eigen::Vector2d(50, 20));
  EXPECT_EQ(world->state().wallCollisions, collisions);
  EXPECT_EQ(world->state().step, step);
  world->step({0.0, 0.0});
  EXPECT_NEAR(world->state().ball.position.x(), 50.0, 1e-3);
  EXPECT_GT(world->state().ball.position.y(), 20.5) << "it rolls on from where it was put";
  world->placeBall({-40, 500}, {0.0, 0.0});  // outside: clamped into the pitch
  EXPECT_EQ(world->state().ball.position, Eigen::Vector2d(1.5, 178.5));
}

INSTANTIATE_TEST_SUITE_P(Backends, ContactInvariants, ::testing::Values(Backend::Kinematic, Backend::Box2D),
                         [](const auto& param) { return std::string(backendName(param.param)); });

TEST(KinematicContact, ABlockedRobotReportsTheDistanceItTravelled) {
  WorldConfig config;
  const auto world = makeWorld(config);
  StartState s;
  s.robotPosition = {110, 170};
  s.robotHeadingDeg = 90;  // facing Wall 1, 10 cm away
  world->reset(s);
  for (int t = 0; t < 20; ++t) world->step({3.0, 3.0});
  EXPECT_NEAR(world->state().robot.speed, 0.0, 1e-9) << "pressed against the wall it does not move";
  EXPECT_NEAR(world->state().robot.position.y(), 180 - 3.75, 1e-9);
}

TEST(WheelSaturation, ASaturatedCommandKeepsItsTurn) {
  const WheelCommand w = saturateWheels({5.0, 6.0}, 3.0);
  EXPECT_DOUBLE_EQ(w.right - w.left, 1.0) << "the wheel difference (the turn) is kept";
  EXPECT_DOUBLE_EQ(w.right, 3.0);
  const WheelCommand spin = saturateWheels({-9.0, 9.0}, 3.0);
  EXPECT_DOUBLE_EQ(spin.left, -3.0);
  EXPECT_DOUBLE_EQ(spin.right, 3.0);
  const WheelCommand inside = saturateWheels({1.0, 2.0}, 3.0);
  EXPECT_EQ(inside.left, 1.0);
  EXPECT_EQ(inside.right, 2.0);
}

TEST(Box2DDrive, SaturatedWheelsStillTurnFromRest) {
  // From rest, wheels 0.8/1.2 saturate both motors in the first steps; the yaw must not be lost.
  WorldConfig config;
  config.backend = Backend::Box2D;
  const auto world = makeWorld(config);
  world->reset(StartState{});
  double previous = world->state().robot.headingDeg;
  for (int t = 0; t < 5; ++t) {
    world->step({0.8, 1.2});
    const double heading = world->state().robot.headingDeg;
    EXPECT_GT(normalizeDeg180(heading - previous), 0.05) << "step " << t + 1 << ": the robot turns left";
    previous = heading;
  }
  // Commanded straight after a glancing wall contact, the robot does not spin.
  StartState glance;
  glance.robotPosition = {110, 170};
  glance.robotHeadingDeg = 70;
  world->reset(glance);
  for (int t = 0; t < 60; ++t) world->step({3.0, 3.0});
  double spin = 0.0;
  for (int t = 0; t < 30; ++t) {
    const double before = world->state().robot.headingDeg;
    world->step({3.0, 3.0});
    spin = std::max(spin, std::abs(normalizeDeg180(world->state().robot.headingDeg - before)));
  }
  EXPECT_LT(spin, 1.0) << "degrees per step";
}

}  // namespace gnplab
