// Behaviour test of Algorithm 1 (thesis §3.2) on the shipped Figure 3.6 scenario: short,
// seeded runs on both backends from several starts.
#include <gtest/gtest.h>

#include "sim/episode.hpp"
#include "sim/speed_table.hpp"
#include "tests/support/scenario_support.hpp"

namespace gnplab {

namespace {

struct Outcome {
  long reachedAt = -1;
  double meanAbsAngleAfterTurn = 0.0;
  double meanSpeedNear = 0.0;  ///< while closer than 15 cm
  double meanSpeedFar = 0.0;   ///< while farther than 50 cm with the ball ahead (|angle| < 15°)
};

Outcome pursue(Scenario s, Backend backend, long steps) {
  s.world.backend = backend;
  const auto world = makeWorld(s.world);
  const auto controller = s.controller.make();
  world->reset(test::firstStart(s));
  const double contact = s.world.field.robotHalfCm() + s.world.field.ballRadiusCm() + 0.5;
  Outcome out;
  double angleSum = 0, nearSum = 0, farSum = 0;
  long angleCount = 0, nearCount = 0, farCount = 0;
  runEpisode(*world, *controller, steps, [&](const StepView& v) {
    if (out.reachedAt < 0 && v.after.ballDistanceCm <= contact) out.reachedAt = v.state.step;
    if (v.state.step > 50) angleSum += std::abs(v.after.ballAngleDeg), ++angleCount;
    const double speed = toDrive(v.command, s.world.field.wheelSeparationCm).speed;
    if (v.before.ballDistanceCm < 15) nearSum += speed, ++nearCount;
    if (v.before.ballDistanceCm > 50 && std::abs(v.before.ballAngleDeg) < 15) farSum += speed, ++farCount;
  });
  out.meanAbsAngleAfterTurn = angleSum / static_cast<double>(std::max(1L, angleCount));
  out.meanSpeedNear = nearSum / static_cast<double>(std::max(1L, nearCount));
  out.meanSpeedFar = farSum / static_cast<double>(std::max(1L, farCount));
  return out;
}

}  // namespace

class FuzzyPursuit : public ::testing::TestWithParam<Backend> {};

TEST_P(FuzzyPursuit, ReachesTheBallKeepsWithItAndControlsSpeed) {
  const Scenario base = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/fig3_6_fuzzy_pursuit.yaml");
  struct Start {
    double bx, by, vx, vy;
  };
  // Ball on the left rolling (the scenario's), ball behind, ball on the right, ball at rest far off.
  for (const Start st : {Start{60, 150, 1.6, -0.4}, Start{110, 20, 0, 0}, Start{200, 100, -0.5, 1.0}, Start{15, 15, 0, 0}}) {
    Scenario s = base;
    s.task.environments.front().start.ballPosition = {st.bx, st.by};
    s.task.environments.front().start.ballVelocity = {st.vx, st.vy};
    const Outcome o = pursue(s, GetParam(), 400);
    // 85–130 cm away at up to 3 cm/step: well within 200 steps.
    EXPECT_GT(o.reachedAt, 0) << st.bx << "," << st.by;
    EXPECT_LT(o.reachedAt, 200) << st.bx << "," << st.by;
    // After the initial turn the robot keeps the ball ahead. The bound is the thesis's
    // RL-with-fuzzified-input level (~15°) less a margin; measured 1.75° to 4° (docs/results.md, fuzzy pursuit).
    EXPECT_LT(o.meanAbsAngleAfterTurn, 10.0) << st.bx << "," << st.by;
    // Table 3.2: slow near the ball, fast when it is far and ahead.
    EXPECT_LT(o.meanSpeedNear, 0.8) << st.bx << "," << st.by;
    EXPECT_GT(o.meanSpeedFar, 1.5) << st.bx << "," << st.by;
    EXPECT_GT(o.meanSpeedFar, 2.0 * o.meanSpeedNear) << st.bx << "," << st.by;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, FuzzyPursuit, ::testing::Values(Backend::Kinematic, Backend::Box2D),
                         [](const auto& param) { return std::string(backendName(param.param)); });

}  // namespace gnplab
