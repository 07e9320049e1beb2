// gnplab sweep --transfer: trained on one backend, tested on both; scenarios that evolve.
#include <gtest/gtest.h>

#include <filesystem>

#include "tools/experiment/evolution_run.hpp"
#include "tools/experiment/methods.hpp"
#include "tools/experiment/sweep.hpp"
#include "tools/experiment/report/evolution_report.hpp"
#include "tools/experiment/report/sweep_report.hpp"
#include "tools/scenario/config_node.hpp"
#include "tests/support/cli_support.hpp"
#include "tests/support/scenario_support.hpp"

namespace gnplab {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = GNPLAB_SOURCE_DIR "/scenarios/";

/// A fresh temporary folder per test, `write` files into it (the CLI tests' fixture).
class Transfer : public test::Cli {
 protected:
  std::string write(const std::string& name, const std::string& text) { return test::Cli::write(name, text).string(); }
};

TEST_F(Transfer, AControllerThatDoesNotLearnTestsOnTheOtherBackendAsItsOwnRunThere) {
  const std::string path = write("chase.yaml", R"(version: 2
name: chase_tests
controller: {type: chase, gain: 0.5, max_turn_deg: 25, speed: 1.0}
task:
  random_environments: {count: 2, seed: 3, steps: 150}
  test_environments:
    - {name: a, robot: {x: 60, y: 90, heading_deg: 0}, ball: {x: 160, y: 130}, steps: 200}
    - {name: b, robot: {x: 170, y: 40, heading_deg: 180}, ball: {x: 30, y: 20}, steps: 200}
)");
  SweepConfig options;
  options.scenarios = loadSweepScenarios({path});
  options.backends = {Backend::Kinematic, Backend::Box2D};
  options.seeds = 2;
  options.transfer = true;
  const SweepResult r = runSweep(options);
  ASSERT_EQ(r.runs.size(), 4u);
  for (std::size_t k = 0; k < 2; ++k) {
    const SweepRun& kinematic = r.runs[k];
    const SweepRun& box2d = r.runs[2 + k];
    ASSERT_TRUE(kinematic.transferTest && box2d.test && box2d.transferTest && kinematic.test);
    EXPECT_TRUE(test::sameMetrics(*kinematic.transferTest, *box2d.test));
    EXPECT_TRUE(test::sameMetrics(*box2d.transferTest, *kinematic.test));
    EXPECT_FALSE(test::sameMetrics(*kinematic.test, *box2d.test)) << "the backends differ";
  }
  const auto written = writeSweepOutputs(r, dir / "out");
  std::ifstream md(dir / "out" / "transfer.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| chase_tests | kinematic | **box2d** | 2 |"), std::string::npos) << text;
  EXPECT_NE(text.find("\\|angle\\|"), std::string::npos) << "a | in a label would break the table";
}

TEST_F(Transfer, ASweepEvolvesAScenarioThatEvolvesAsGnplabRunDoes) {
  GNPLAB_REQUIRE_PICTURES();
  std::string text = test::readFile(kScenarios + "sec3_4_gnp.yaml");
  const std::string key = "  generations: ";
  const std::size_t at = text.find(key);
  text.replace(at, text.find('\n', at) - at, key + "3");
  const std::string path = write("gnp.yaml", text);
  SweepConfig options;
  options.scenarios = loadSweepScenarios({path}, 150);
  options.seeds = 1;
  const SweepResult r = runSweep(options);
  ScenarioOverrides shorter;
  shorter.steps = 150;
  const EvolutionResult evolved = runEvolution(loadScenario(path, shorter), RunRecording{.keepTraces = false, .traceFolder = {}}, {});
  ASSERT_TRUE(r.runs.front().test.has_value());
  EXPECT_TRUE(test::sameMetrics(*r.runs.front().test, evolved.chosenRun.meanTotal(true)));
  EXPECT_FALSE(r.runs.front().transferTest.has_value());  // not asked for
  // Its fitness per generation, as the run's, summarised at the last generation.
  const std::vector<evolution::GenerationStats>& generations = r.runs.front().generations;
  ASSERT_EQ(generations.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(generations[k].best, evolved.generations[k].best);
    EXPECT_EQ(generations[k].top, evolved.generations[k].top);
  }
  const SweepGroup& g = r.groups.front();
  EXPECT_EQ(g.bestFitness.n, 1);
  EXPECT_EQ(g.bestFitness.mean, evolved.generations.back().best);
  EXPECT_DOUBLE_EQ(g.top3Fitness.mean, (generations[2].top[0] + generations[2].top[1] + generations[2].top[2]) / 3);
  (void)writeSweepOutputs(r, dir / "out");
  EXPECT_NE(test::readFile(dir / "out" / "sweep.csv").find(",best_fitness,top3_fitness,"), std::string::npos);
  EXPECT_NE(test::readFile(dir / "out" / "sweep.json").find("\"top3_fitness\""), std::string::npos);
  (void)writeSweepPictures(r, dir / "out");
  EXPECT_GT(test::readPng(dir / "out" / "fitness.png").width, 0);
  EXPECT_NE(test::readFile(dir / "out" / "fitness.csv").find("(kinematic, 1 seed)\",3,"), std::string::npos);
}

TEST_F(Transfer, ASuiteMustHaveTestsAndThePitchOfEveryScenario) {
  SweepConfig options;
  options.scenarios = loadSweepScenarios({kScenarios + "chase_baseline.yaml"});
  options.testsFrom = loadScenario(kScenarios + "fig3_6_fuzzy_pursuit.yaml");
  try {
    (void)runSweep(options);
    ADD_FAILURE() << "a suite without tests was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("fig3_6_fuzzy_pursuit.yaml: error: it has no test environments"), std::string::npos) << e.what();
  }
  options.testsFrom = loadScenario(write("small.yaml", "version: 2\nfield: {width_cm: 120, height_cm: 100}\nstart: {robot: {x: 60, y: 50}, ball: {x: 20, y: 50}}\n"
                                                       "task:\n  random_test_environments: {count: 2}\n"));
  try {
    (void)runSweep(options);
    ADD_FAILURE() << "a suite on another pitch was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("small.yaml: error: its pitch is not the pitch of"), std::string::npos) << e.what();
  }
  options.testsFrom = loadScenario(kScenarios + "suites/held_out.yaml", {.steps = 50});
  options.scenarios = loadSweepScenarios({kScenarios + "chase_baseline.yaml"}, 50);
  options.seeds = 1;
  const SweepResult r = runSweep(options);
  ASSERT_TRUE(r.runs.front().test.has_value());  // chase_baseline has no tests of its own
}

TEST_F(Transfer, TheThesisMethodsFileNamesEveryMethodAndItsSuite) {
  const MethodsFile m = readMethodsFile(kScenarios + "suites/thesis_methods.yaml");
  ASSERT_EQ(m.methods.size(), 9u);
  for (const MethodEntry& e : m.methods) EXPECT_NO_THROW((void)loadScenario(e.scenario)) << e.scenario;
  ASSERT_TRUE(m.testsFrom.has_value());
  EXPECT_FALSE(loadScenario(*m.testsFrom).task.testEnvironments.empty());
  const std::string dup = write("dup.yaml", "format: gnplab-methods\nversion: 1\nmethods:\n  - {key: a, scenario: x.yaml}\n  - {key: a, scenario: y.yaml}\n");
  try {
    (void)readMethodsFile(dup);
    ADD_FAILURE() << "two methods with one key";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dup.yaml:5:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("two methods have the key 'a'"), std::string::npos) << e.what();
  }
}

TEST_F(Transfer, CompareMethodsTablesAndChartsEachMethodOnEachBackend) {
  GNPLAB_REQUIRE_PICTURES();
  const std::string methods = write("m.yaml", "format: gnplab-methods\nversion: 1\ntests_from: " + kScenarios +
                                                  "suites/held_out.yaml\nmethods:\n  - {key: Alg1, label: fuzzy, scenario: " + kScenarios +
                                                  "fig3_6_fuzzy_pursuit.yaml}\n  - {key: chase, scenario: " + kScenarios + "chase_baseline.yaml}\n");
  const test::Result r = test::runGnplab("compare-methods " + methods + " --seeds 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string md = test::readFile(dir / "out" / "methods.md");
  for (const char* row : {"| fuzzy | kinematic | 2 |", "| fuzzy | box2d | 2 |", "| chase | kinematic | 2 |", "| chase | box2d | 2 |"}) {
    EXPECT_NE(md.find(row), std::string::npos) << row << " in " << md;
  }
  EXPECT_GT(test::readPng(dir / "out" / "methods.png").height, 2000);  // five charts
  EXPECT_EQ(test::runGnplab("compare-methods " + write("bad.yaml", "format: gnplab-methods\nversion: 1\n") + " --out " +
                            (dir / "bad").string()).status,
            2);
}

}  // namespace
}  // namespace gnplab
