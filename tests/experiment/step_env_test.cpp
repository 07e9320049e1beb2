// The step-at-a-time env the Python module is built on: the same episode as a run, seeded starts,
// refused actions that change nothing, next-step autoreset. (The Python tests check the module;
// these run under the sanitizers too.)
#include <gtest/gtest.h>

#include <vector>

#include "sim/sensors.hpp"
#include "tools/experiment/run.hpp"
#include "tools/experiment/step_env.hpp"

namespace gnplab {
namespace {

const std::string kScenarios = GNPLAB_SOURCE_DIR "/scenarios/";

TEST(StepEnv, StepsTheEpisodeARunStepsToTheLastBit) {
  const Scenario s = loadScenario(kScenarios + "constant_circle.yaml");
  const RunResult run = runScenario(s);
  const Trace& trace = run.episodes.front().trace;
  StepEnv env(s, {.environment = run.episodes.front().environment});
  env.reset();
  const std::unique_ptr<Controller> constant = s.controller.make();
  for (std::size_t i = 1; i < trace.rows.size(); ++i) {
    const StepOutcome o = env.step(constant->act(env.observation()));
    const TraceRow row = traceRow(env.state(), {});
    ASSERT_EQ(row.robotX, trace.rows[i].robotX) << i;
    ASSERT_EQ(row.robotY, trace.rows[i].robotY) << i;
    ASSERT_EQ(row.headingDeg, trace.rows[i].headingDeg) << i;
    ASSERT_EQ(o.truncated, i + 1 == trace.rows.size());
  }
}

TEST(StepEnv, TheSameSeedGivesTheSameStartAndUnseededResetsGoOnDrawing) {
  const Scenario s = loadScenario(kScenarios + "sec3_3_fuzzy_rl.yaml");
  StepEnv a(s, {}), b(s, {});
  EXPECT_EQ(a.actionKind(), ActionKind::Steering);
  a.seed(5);
  b.seed(5);
  const Eigen::Vector2d start = a.reset().robotPosition;
  EXPECT_EQ(b.reset().robotPosition, start);
  EXPECT_NE(a.reset().robotPosition, start);  // goes on drawing
  a.seed(6);
  EXPECT_NE(a.reset().robotPosition, start);
  const Field& f = a.field();
  const auto low = observationLow(f), high = observationHigh(f);
  std::array<float, kObservationSize> flat{};
  for (int t = 0; t < 500; ++t) {
    a.stepAction(t % 7);
    flattenObservation(a.observation(), flat);
    for (std::size_t i = 0; i < kObservationSize; ++i) {
      ASSERT_GE(flat[i], floatBelow(low[i])) << kObservationNames[i];
      ASSERT_LE(flat[i], floatAbove(high[i])) << kObservationNames[i];
    }
  }
}

TEST(StepEnv, ARefusedActionChangesNothing) {
  const Scenario s = loadScenario(kScenarios + "chase_baseline.yaml");
  StepEnv env(s, {});
  EXPECT_THROW(env.step({0, 0}), std::logic_error);  // before reset
  env.reset();
  const WorldState before = env.state();
  EXPECT_THROW(env.step({std::nan(""), 0}), std::invalid_argument);
  EXPECT_THROW(env.step({0, 3.5}), std::invalid_argument);
  EXPECT_THROW(env.stepWith(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(StepEnv(s, {.action = ActionKind::Steering}), std::invalid_argument);
  EXPECT_THROW(StepEnv(s, {.environment = "nowhere"}), std::invalid_argument);
  EXPECT_EQ(env.state().robot.position, before.robot.position);
  EXPECT_EQ(env.episodeSteps(), 0);
}

TEST(StepEnvBatch, TheStepAfterAnEndResetsThatEnvAndIgnoresItsAction) {
  const Scenario s = loadScenario(kScenarios + "chase_baseline.yaml");
  StepEnvBatch batch(s, {.maxEpisodeSteps = 2}, 2);
  std::vector<float> obs(2 * kObservationSize);
  std::vector<double> rewards(2);
  bool terminated[2], truncated[2];
  const std::vector<std::optional<std::uint64_t>> seeds{3, 4};
  batch.reset(seeds, obs);
  std::vector<double> actions{1, 1, 1, 1};
  batch.step(actions, obs, rewards, terminated, truncated);
  batch.step(actions, obs, rewards, terminated, truncated);
  EXPECT_TRUE(truncated[0] && truncated[1]);
  std::vector<double> ignored{std::nan(""), 0, 9, 9};
  batch.step(ignored, obs, rewards, terminated, truncated);  // both reset: their actions are not read
  EXPECT_FALSE(truncated[0] || truncated[1] || terminated[0] || terminated[1]);
  EXPECT_EQ(batch.env(0).episodeSteps(), 0);
  std::vector<double> bad{1, 1, 1, 9};
  EXPECT_THROW(batch.step(bad, obs, rewards, terminated, truncated), std::invalid_argument);
  EXPECT_EQ(batch.env(0).episodeSteps(), 0);  // refused before any env stepped
}

}  // namespace
}  // namespace gnplab
