#include "tools/gnplab/q_table_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/episode.hpp"
#include "tools/gnplab/config_node.hpp"
#include "tools/gnplab/run_scenario.hpp"
#include "tools/gnplab/sweep.hpp"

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
  FuzzyRlController learner(train.controller.fuzzyRl);
  world->reset(train.start);
  learner.reset(train.seed);
  runEpisode(*world, learner, 800, train.reward, [](const StepView&) {});
  std::ofstream(dir / "q_table.yaml") << qTableYaml(learner);

  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("  policy: epsilon_greedy"), 24, "  policy: greedy\n  learn: false\n  q_table: q_table.yaml");
  std::ofstream(dir / "greedy.yaml") << text;
  const Scenario greedy = loadScenario((dir / "greedy.yaml").string());
  ASSERT_TRUE(greedy.controller.fuzzyRl.initialTable);
  EXPECT_EQ(*greedy.controller.fuzzyRl.initialTable, learner.learner().table()) << "the table reads back to the last bit";
  EXPECT_EQ(greedy.controller.qTablePath, (dir / "q_table.yaml").string());
  EXPECT_FALSE(greedy.controller.fuzzyRl.learn);
  EXPECT_EQ(greedy.controller.fuzzyRl.policy.kind, PolicyKind::Greedy);
  const RunResult greedyRun = runScenario(greedy);
  EXPECT_TRUE(greedyRun.qTableYaml.empty()) << "a frozen controller writes no table";
  // A greedy run of the trained table pursues better than the untrained start.
  EXPECT_LT(greedyRun.total.meanAbsBallAngleDeg, 20.0);
  fs::remove_all(dir);
}

TEST(QTableFile, AMismatchedTableIsALocatedError) {
  const fs::path dir = tempDir("mismatch");
  std::ofstream(dir / "q.yaml") << "format: gnplab-q-table\nversion: 1\nstates: [A, B]\nactions_deg: [0]\nq:\n  - [1]\n  - [2]\n";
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
    EXPECT_NE(what.find("q.yaml:3:9: error: states: the table has 2 states"), std::string::npos) << what;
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

TEST(Sweep, ResultsDoNotDependOnTheThreadCount) {
  SweepOptions options;
  options.scenarioPaths = {kScenario};
  options.backends = {Backend::Kinematic, Backend::Box2D};
  options.seeds = 4;
  options.steps = 300;
  options.quiet = true;
  options.threads = 1;
  const SweepResult one = runSweep(options);
  options.threads = 2;
  const SweepResult two = runSweep(options);
  ASSERT_EQ(one.runs.size(), 8u);
  ASSERT_EQ(two.runs.size(), 8u);
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].seed, two.runs[i].seed);
    EXPECT_EQ(one.runs[i].backend, two.runs[i].backend);
    EXPECT_EQ(one.runs[i].total.meanAbsBallAngleDeg, two.runs[i].total.meanAbsBallAngleDeg) << i;
    EXPECT_EQ(one.runs[i].total.finalBallDistanceCm, two.runs[i].total.finalBallDistanceCm) << i;
  }
  ASSERT_EQ(one.groups.size(), 2u);
  EXPECT_EQ(one.groups[0].runs.size(), 4u);
  EXPECT_NE(one.runs[0].total.meanAbsBallAngleDeg, one.runs[1].total.meanAbsBallAngleDeg) << "seeds differ";
  const MeanSd m = meanSd({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.sd, std::sqrt(5.0 / 3.0));
}

}  // namespace gnplab
