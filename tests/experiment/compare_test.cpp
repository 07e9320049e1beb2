// gnplab compare: the same episodes on both backends, closed and open loop.
#include "tools/experiment/compare.hpp"

#include <gtest/gtest.h>

#include "tests/support/scenario_support.hpp"

namespace gnplab {
namespace {

const std::string kScenarios = GNPLAB_SOURCE_DIR "/scenarios/";

/// Two held-out tests for a scenario that has none.
void addTests(Scenario& s) {
  Environment a;
  a.name = "left";
  a.start.robotPosition = {60, 90};
  a.start.ballPosition = {150, 120};
  a.steps = 200;
  Environment b = a;
  b.name = "right";
  b.start.robotPosition = {170, 60};
  b.start.robotHeadingDeg = 180;
  b.start.ballPosition = {40, 40};
  s.task.testEnvironments = {a, b};
}

TEST(Compare, AKinematicReplayReproducesItsRecordingExactlyAndBox2DStartsTheSame) {
  const Scenario s = loadScenario(kScenarios + "fig3_6_fuzzy_pursuit.yaml");  // a rolling ball
  const RunResult recorded = runScenario(s);
  const CompareResult c = compareReplay(s, recorded.episodes.front().trace, "my_trace", CompareConfig{});
  ASSERT_TRUE(c.recording.has_value());
  for (const RunResult& run : c.runs) {  // the replay runs the trace's own environment, on both backends
    ASSERT_EQ(run.episodes.size(), 1u);
    EXPECT_EQ(run.episodes.front().environment, "my_trace");
  }
  EXPECT_EQ(c.fromRecording[0].steps, 601);
  EXPECT_EQ(c.fromRecording[0].robotMaxCm, 0.0);  // the start state (ball velocity too) and every command
  ASSERT_EQ(c.deviations.size(), 1u);
  const std::vector<StepDeviation>& d = c.deviations.front();
  EXPECT_EQ(d.front().robotCm, 0.0);
  EXPECT_LT(d[1].robotCm, 1.5);     // one step: Box2D's acceleration limit, no more
  EXPECT_GT(c.summaries.front().robotMaxCm, 1.0);  // but the backends do differ
  EXPECT_EQ(c.runs[1].episodes.front().end.steps, 600);
  EXPECT_NE(c.basis.find("(environment start of the scenario)"), std::string::npos) << c.basis;

  // A Box2D recording (its start in single precision) is matched to its environment too, and
  // the Box2D replay of it is the recording again.
  Scenario onBox2D = s;
  onBox2D.world.backend = Backend::Box2D;
  const CompareResult b = compareReplay(s, runScenario(onBox2D).episodes.front().trace, "trace", CompareConfig{});
  EXPECT_NE(b.basis.find("(environment start of the scenario)"), std::string::npos) << b.basis;
  EXPECT_LT(b.fromRecording[1].robotMaxCm, 1e-3);
}

TEST(Compare, ATrainedControllerRunsTheSameTestsUnchangedOnBothBackends) {
  ScenarioOverrides shorter;
  shorter.steps = 1500;
  Scenario s = loadScenario(kScenarios + "sec3_3_fuzzy_rl.yaml", shorter);
  addTests(s);
  const CompareResult c = compareController(s, CompareConfig{});
  for (const RunResult& run : c.runs) {
    ASSERT_EQ(run.episodes.size(), 2u);
    EXPECT_EQ(run.episodes[0].environment, "left");
    EXPECT_EQ(run.episodes[1].environment, "right");
    for (const EpisodeResult& e : run.episodes) EXPECT_TRUE(e.test);
  }
  // The source side is exactly `gnplab run`'s tests: learned on kinematic first.
  const RunResult plain = runScenario(s);
  EXPECT_TRUE(test::sameMetrics(metricValues(c.runs[0].episodes[1].total), metricValues(plain.episodes.back().total)));
  EXPECT_EQ(c.summaries.size(), 2u);
  EXPECT_EQ(c.deviations[0].front().robotCm, 0.0);  // the same start
  EXPECT_NE(c.basis.find("unchanged"), std::string::npos);
}

TEST(Compare, WithoutTestsBothBackendsRunTheEnvironmentsFromAFreshController) {
  const Scenario s = loadScenario(kScenarios + "fig3_6_fuzzy_pursuit.yaml");
  const CompareResult c = compareController(s, CompareConfig{});
  Scenario onBox2D = s;
  onBox2D.world.backend = Backend::Box2D;
  EXPECT_TRUE(test::sameMetrics(metricValues(c.runs[0].episodes[0].total), metricValues(runScenario(s).episodes[0].total)));
  EXPECT_TRUE(test::sameMetrics(metricValues(c.runs[1].episodes[0].total), metricValues(runScenario(onBox2D).episodes[0].total)));
}

}  // namespace
}  // namespace gnplab
