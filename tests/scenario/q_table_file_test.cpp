#include "tools/scenario/q_table_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/episode.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/experiment/run.hpp"
#include "tools/experiment/sweep.hpp"
#include "tools/experiment/report/run_report.hpp"
#include "tests/support/scenario_support.hpp"

namespace fs = std::filesystem;

namespace gnplab {

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gnplab_q_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string kScenario = GNPLAB_SOURCE_DIR "/scenarios/sec3_3_fuzzy_rl.yaml";

}  // namespace

TEST(QTableFile, ATrainedTableLoadsIntoALaterScenarioExactly) {
  const fs::path dir = tempDir("roundtrip");
  Scenario train = loadScenario(kScenario);
  const auto world = makeWorld(train.world);
  const auto learner = test::makeControllerAs<FuzzyRlController>(train);
  world->reset(test::firstStart(train));
  learner->reset(train.seed);
  runEpisode(*world, *learner, 800, train.task.reward, [](const StepView&) {});
  const std::vector<Artefact> artefacts = learner->artefacts();
  ASSERT_EQ(artefacts.size(), 1u);
  EXPECT_EQ(artefacts[0].name, "q_table");
  std::ofstream(dir / "q_table.yaml") << qTableYaml(std::get<QTableArtefact>(artefacts[0].content));

  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("  policy: epsilon_greedy"), 24, "  policy: greedy\n  learn: false\n  q_table: q_table.yaml");
  std::ofstream(dir / "greedy.yaml") << text;
  const Scenario greedy = loadScenario((dir / "greedy.yaml").string());
  const FuzzyRlConfig loaded = test::makeControllerAs<FuzzyRlController>(greedy)->params();
  ASSERT_TRUE(loaded.initialTable);
  EXPECT_EQ(*loaded.initialTable, learner->learner().table()) << "the table reads back to the last bit";
  EXPECT_NE(greedy.resolvedYaml.find("q_table: " + fs::absolute(dir / "q_table.yaml").lexically_normal().string()),
            std::string::npos)
      << "the resolved scenario names the table by its absolute path";
  EXPECT_FALSE(loaded.learn);
  EXPECT_EQ(loaded.policy.kind, PolicyKind::Greedy);
  const RunResult greedyRun = runScenario(greedy);
  EXPECT_TRUE(greedyRun.artefacts.empty()) << "a frozen controller writes no table";
  // A greedy run of the trained table pursues better than the untrained start.
  EXPECT_LT(greedyRun.episodes.front().total.meanAbsBallAngleDeg, 20.0);
  fs::remove_all(dir);
}

TEST(QTableFile, AMismatchedTableIsALocatedError) {
  const fs::path dir = tempDir("mismatch");
  std::ofstream(dir / "q.yaml") << "format: gnplab-q-table\nversion: 1\nalgorithm: sarsa_lambda\nstate_variable: ball_angle_deg\n"
                                  "states: [A, B]\nactions_deg: [0]\nq:\n  - [1]\n  - [2]\n";
  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("  policy: epsilon_greedy"), 24, "  q_table: q.yaml");
  std::ofstream(dir / "s.yaml") << text;
  try {
    (void)loadScenario((dir / "s.yaml").string());
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controller.q_table: cannot use the trained table"), std::string::npos) << what;
    EXPECT_NE(what.find("q.yaml:5:9: error: states: the table has 2 states"), std::string::npos) << what;
  }
  // A table learned by another algorithm, or over another state variable, is refused.
  for (const auto& [line, expected] : {std::pair<std::string, std::string>{"algorithm: q_learning", "q.yaml:3:12: error: algorithm: the table was learned by 'q_learning'"},
                                      {"state_variable: wall_angle_deg", "q.yaml:4:17: error: state_variable: the table's states fuzzify 'wall_angle_deg'"}}) {
    std::string table = "format: gnplab-q-table\nversion: 1\nalgorithm: sarsa_lambda\nstate_variable: ball_angle_deg\nstates: [A]\n";
    const std::string key = line.substr(0, line.find(':') + 1);
    const std::size_t at = table.find(key);
    table.replace(at, table.find('\n', at) - at, line);
    std::ofstream(dir / "q.yaml") << table;
    try {
      (void)loadScenario((dir / "s.yaml").string());
      FAIL() << line;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  text.replace(text.find("  q_table: q.yaml"), 17, "  q_table: missing.yaml");
  std::ofstream(dir / "s.yaml") << text;
  try {
    (void)loadScenario((dir / "s.yaml").string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml: error: cannot open file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(QTableFile, AMultiInputTableRoundTripsAndNamesItsInputs) {
  const fs::path dir = tempDir("multi");
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml");
  const auto world = makeWorld(s.world);
  const auto learner = test::makeControllerAs<FuzzyRlController>(s);
  world->reset(test::firstStart(s));
  learner->reset(s.seed);
  runEpisode(*world, *learner, 2000, s.task.reward, [](const StepView&) {});
  const std::string yaml = qTableYaml(std::get<QTableArtefact>(learner->artefacts().front().content));
  EXPECT_NE(yaml.find("state_variables: [wall_distance_cm, wall_angle_deg, ball_angle_deg]"), std::string::npos);
  EXPECT_NE(yaml.find("\"NEAR.SMALL.ZE\""), std::string::npos);
  // The model's coverage: the steps spent in each state add up to the steps learned.
  long visits = 0;
  for (long v : learner->visits()) visits += v;
  EXPECT_EQ(visits, 2000);
  EXPECT_NE(yaml.find("visits:  # steps spent in each state while learning"), std::string::npos);
  EXPECT_NE(stateVisitsCsv(std::get<QTableArtefact>(learner->artefacts().front().content)).find("state,name,visits,fraction\n0,NEAR.PL.PL,"),
            std::string::npos);
  std::ofstream(dir / "q.yaml") << yaml;
  EXPECT_EQ(readQTable((dir / "q.yaml").string(), learner->params()), learner->learner().table());
  // A chapter 3 controller (one input) refuses it, naming both sides.
  const auto one = test::makeControllerAs<FuzzyRlController>(loadScenario(kScenario));
  try {
    (void)readQTable((dir / "q.yaml").string(), one->params());
    ADD_FAILURE() << "a 105-state table loaded into a 7-state controller";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the table's states fuzzify 'wall_distance_cm', 'wall_angle_deg', 'ball_angle_deg', "
                                         "the controller's 'ball_angle_deg'"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(Sweep, ResultsDoNotDependOnTheThreadCount) {
  SweepConfig options;
  options.scenarios = loadSweepScenarios({kScenario}, 1100);  // past the scenario's late_from_step (1001)
  options.backends = {Backend::Kinematic, Backend::Box2D};
  options.seeds = 4;
  options.threads = 1;
  const SweepResult one = runSweep(options);
  options.threads = 2;
  const SweepResult two = runSweep(options);
  ASSERT_EQ(one.runs.size(), 8u);
  ASSERT_EQ(two.runs.size(), 8u);
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].seed, two.runs[i].seed);
    EXPECT_EQ(one.runs[i].backend, two.runs[i].backend);
    for (std::size_t m = 0; m < kSpanMetrics.size(); ++m) {
      if (std::isnan(one.runs[i].total[m])) {
        EXPECT_TRUE(std::isnan(two.runs[i].total[m])) << i << " " << kSpanMetrics[m].name;
      } else {
        EXPECT_EQ(one.runs[i].total[m], two.runs[i].total[m]) << i << " " << kSpanMetrics[m].name;
      }
    }
  }
  ASSERT_EQ(one.groups.size(), 2u);
  EXPECT_EQ(one.groups[0].runCount, 4u);
  EXPECT_NE(one.runs[0].total[0], one.runs[1].total[0]) << "seeds differ";
  const MeanSd m = meanSd({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.sd, std::sqrt(5.0 / 3.0));
}

}  // namespace gnplab
