// GNP scenarios end to end: the gnp reader's errors, individual files, and that an evolution
// run chooses an individual that pursues the ball on held-out tests far better than chance.
#include <gtest/gtest.h>

#include <fstream>
#include <numeric>

#include "tests/support/cli_support.hpp"
#include "tests/support/scenario_support.hpp"
#include "tools/experiment/report/evolution_report.hpp"
#include "tools/experiment/evolution_run.hpp"
#include "tools/scenario/gnp_individual_file.hpp"

namespace gnplab {

using test::fs::path;
namespace fs = std::filesystem;
using test::runGnplab;

namespace {

const std::string kScenarios = GNPLAB_SOURCE_DIR "/scenarios/";

std::string errorOf(const std::string& text) {
  try {
    (void)parseScenario(text, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// The scenario's text with `evolution.generations` set.
std::string withGenerations(const std::string& file, int generations) {
  std::string text = test::readFile(kScenarios + file);
  const std::string key = "  generations: ";
  const std::size_t at = text.find(key);
  text.replace(at, text.find('\n', at) - at, key + std::to_string(generations));
  return text;
}

}  // namespace

TEST(GnpScenario, TheNodeListIsCheckedWhereItIsWritten) {
  const std::string head = "version: 2\ncontroller:\n  type: gnp\n";
  EXPECT_NE(errorOf(head + "  processing: [{name: a, turn_deg: 5, speed: 1}]\n").find("give exactly one of turn_deg, speed"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  judgments: [{name: j, input: ball_angle_deg, thresholds: [10, -10]}]\n  processing: [{name: a, turn_deg: 5}]\n")
                .find("expected ascending thresholds"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  judgments: [{name: j, input: bogus, thresholds: [0]}]\n  processing: [{name: a, turn_deg: 5}]\n")
                .find("s.yaml:4:32: error: controller.judgments[0].input: the judgment input 'bogus' is not an observation quantity"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  sub_nodes: 3\n  processing: [{name: a, turn_deg: 5}, {name: b, speed: 1}]\n").find("more than the 2 functions"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  processing: [{name: a, turn_deg: 5}, {name: a, speed: 1}]\n").find("two functions are named 'a'"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 2\nevolution: {generations: 3}\n").find("the controller must be of type gnp"), std::string::npos);
  // A processing node may run any controller of the registry.
  EXPECT_EQ(errorOf(head + "  processing: [{name: chase, controller: {type: chase, speed: 1}, execution_steps: 3}]\n"), "");
}

TEST(GnpScenario, AnIndividualFileRoundTripsAndAForeignOneIsRefused) {
  const Scenario s = loadScenario(kScenarios + "sec3_4_gnp_rl.yaml");
  const gnp::NodeLibrary& lib = *s.controller.gnp->library;
  Rng rng(9);
  gnp::Individual ind = gnp::randomIndividual(lib, rng);
  for (std::size_t i = 0; i < ind.q.size(); ++i) ind.q[i] = 0.1 * static_cast<double>(i) - 1.0 / 3.0;
  const std::string dir = testing::TempDir();
  const std::string path = dir + "/gnp_individual.yaml";
  std::ofstream(path) << gnpIndividualYaml(ind, lib, 123.5);
  EXPECT_EQ(readGnpIndividual(path, lib), ind) << "connections and values exactly";
  const Scenario plain = loadScenario(kScenarios + "sec3_4_gnp.yaml");
  try {
    (void)readGnpIndividual(path, *plain.controller.gnp->library);
    ADD_FAILURE() << "an individual of another node list was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sub_nodes: the node list of this scenario has 1 sub-nodes"), std::string::npos) << e.what();
  }
  std::string text = test::readFile(path);
  text.replace(text.find("functions: [turn_left"), 21, "functions: [jump_left");
  std::ofstream(path) << text;
  try {
    (void)readGnpIndividual(path, lib);
    ADD_FAILURE() << "a renamed function was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the node list has 'turn_left' here"), std::string::npos) << e.what();
  }
}

TEST(GnpScenario, TheChosenIndividualPursuesFarBetterThanRandomOnes) {
  const Scenario s = parseScenario(withGenerations("sec3_4_gnp_rl_multi_start.yaml", 40), kScenarios + "ms.yaml");
  const EvolutionResult r = runEvolution(s, RunRecording{.keepTraces = false, .traceFolder = {}}, {});
  ASSERT_EQ(r.generations.size(), 40u);
  EXPECT_GT(r.generations.back().mean, r.generations.front().mean);
  const MetricValues chosen = r.tested.front().test;
  // Random individuals of the same node list on the same tests.
  double randomAngle = 0.0;
  Rng rng(11);
  for (int k = 0; k < 5; ++k) {
    gnp::GnpConfig config = *s.controller.gnp;
    config.individual = gnp::randomIndividual(*config.library, rng);
    gnp::GnpController random(config);
    randomAngle += runController(s, random, RunRecording{.keepTraces = false, .traceFolder = {}}, false).meanTotal(true)[kBallAngleMetric] / 5;
  }
  EXPECT_GT(randomAngle, 60.0) << "a random graph does not pursue";
  EXPECT_LT(chosen[kBallAngleMetric], randomAngle - 30.0) << "chosen " << chosen[kBallAngleMetric] << " deg, random " << randomAngle;
  for (std::size_t i = 1; i < r.tested.size(); ++i) EXPECT_GE(r.tested.front().score, r.tested[i].score) << "ranked by the test";
}

TEST(ChapterFiveScenarios, TheNodeLogCountsNearAWallWithinItsOwnDistance) {
  // A random individual of the chapter 5 node set on the held-out tests, the node log's
  // distance 0, 20 (the scenario's) and more than the pitch: the steps move from "near no wall"
  // to the walls and none are lost.
  std::string text = test::readFile(kScenarios + "ch5_gnp_fuzzy_rl.yaml");
  const std::string key = "  in_charge_near_wall_cm: 20";
  ASSERT_NE(text.find(key), std::string::npos);
  std::array<std::array<long, 1 + kWallCount>, 3> byDistance{};
  const std::array<const char*, 3> distances{"0", "20", "1000"};
  for (std::size_t d = 0; d < distances.size(); ++d) {
    std::string variant = text;
    variant.replace(variant.find(key), key.size(), std::string("  in_charge_near_wall_cm: ") + distances[d]);
    const Scenario s = parseScenario(variant, kScenarios + "ch5.yaml");
    gnp::GnpConfig config = *s.controller.gnp;
    Rng rng(3);
    config.individual = gnp::randomIndividual(*config.library, rng);
    gnp::GnpController controller(config);
    const RunResult r = runController(s, controller, RunRecording{.keepTraces = false, .traceFolder = {}}, false);
    for (const auto& node : r.partStepsByWall(true)) {
      for (std::size_t w = 0; w < node.size(); ++w) byDistance[d][w] += node[w];
    }
  }
  const auto total = [](const std::array<long, 1 + kWallCount>& c) { return std::accumulate(c.begin(), c.end(), 0L); };
  EXPECT_EQ(total(byDistance[0]), byDistance[0][0]) << "nothing is within 0 cm";
  EXPECT_EQ(byDistance[2][0], 0) << "everything is within 1000 cm of some wall";
  EXPECT_EQ(total(byDistance[1]), total(byDistance[0]));
  EXPECT_EQ(total(byDistance[2]), total(byDistance[0]));
  EXPECT_GT(total(byDistance[1]) - byDistance[1][0], 0) << "a random graph comes within 20 cm of a wall";
  for (std::size_t w = 1; w <= kWallCount; ++w) EXPECT_LE(byDistance[1][w], byDistance[2][w]);
}

class GnpCli : public test::Cli {};

// Into a log (stderr not a terminal) an evolution prints a progress line per 10 % of its
// generations (or per 10 s), not one per generation: 11 lines for 200 generations.
TEST_F(GnpCli, AnEvolutionLogsProgressPerTenthNotPerGeneration) {
  const fs::path scenario = write("gnp.yaml", withGenerations("sec3_4_gnp.yaml", 200));
  const test::Result r = runGnplab("run " + scenario.string() + " --out " + (dir / "o").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::size_t lines = 0;
  for (std::size_t at = 0; (at = r.output.find("gnplab: generation ", at)) != std::string::npos; ++at) ++lines;
  EXPECT_GE(lines, 11u) << r.output;
  EXPECT_LE(lines, 25u) << r.output;  // a slow machine may add one per 10 s
  EXPECT_NE(r.output.find("gnplab: generation 200/200"), std::string::npos) << r.output;
}

TEST_F(GnpCli, AnEvolutionRunWritesItsNumbersPicturesAndIndividual) {
  const fs::path scenario = write("gnp.yaml", withGenerations("sec3_4_gnp_rl.yaml", 5));
  const fs::path out = dir / "o";
  const test::Result r = runGnplab("run " + scenario.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("generation 5/5"), std::string::npos) << r.output;
  for (const char* file : {"generations.csv", "fitness.png", "fitness.csv", "individual.yaml", "individual.dot", "individual.png",
                           "tested_individuals.csv", "trace.png", "test_traces.png", "trace_start.csv", "nodes_start.csv",
                           "test_trace_random3.csv", "test_nodes_random3.csv", "summary.json", "scenario.resolved.yaml"}) {
    if (test::writesFile(file)) {
      EXPECT_TRUE(fs::exists(out / file)) << file;
    }
  }
  const std::string generations = test::readFile(out / "generations.csv");
  EXPECT_EQ(std::count(generations.begin(), generations.end(), '\n'), 6) << generations;
  EXPECT_EQ(generations.substr(0, generations.find('\n')), std::string(kGenerationsCsvHeader));
  EXPECT_NE(test::readFile(out / "nodes_start.csv").find("step,node,function,kind\n1,"), std::string::npos);
  EXPECT_NE(test::readFile(out / "tested_individuals.csv").find(",yes\n"), std::string::npos);
  if (test::kWithPictures) {
    EXPECT_GT(test::readPng(out / "individual.png").width, 100);
  }
  // The chosen individual runs again as an ordinary controller, from its file.
  std::string text = test::readFile(scenario);
  text.replace(text.find("evolution:"), text.find("run:") - text.find("evolution:"), "");
  text.replace(text.find("  sub_nodes: 2"), 14, "  sub_nodes: 2\n  individual: " + (out / "individual.yaml").string());
  const test::Result again = runGnplab("run " + write("again.yaml", text).string() + " --out " + (dir / "again").string() + " --quiet");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(test::readFile(dir / "again" / "trace_start.csv"), test::readFile(out / "trace_start.csv"))
      << "the same individual, the same seed: the same trace";
}

TEST(ChapterFiveScenarios, TheMainJobAndTheVariantsAreTheChapterFiveScenario) {
  // default.yaml is the eight-environment variant under another name with the wide variant's
  // hill climbing; the variants differ from ch5_gnp_fuzzy_rl.yaml only in hill climbing or in
  // the extra training environments. Compare
  // the files' settings (comments and the differing lines aside).
  const auto settings = [](const std::string& file, const std::vector<std::string>& skip) { return test::scenarioSettings(file, skip); };
  const std::string ch5 = settings("ch5_gnp_fuzzy_rl.yaml", {"name:"});
  EXPECT_EQ(settings("default.yaml", {"name:", "  hill_climbing:"}), settings("ch5_gnp_fuzzy_rl_eight_environments.yaml", {"name:", "  hill_climbing:"}));
  const auto hillClimbing = [&](const std::string& file) {
    const std::string all = settings(file, {}), key = "  hill_climbing:";
    const std::size_t at = all.find(key);
    return all.substr(at, all.find('\n', at) - at);
  };
  EXPECT_EQ(hillClimbing("default.yaml"), hillClimbing("ch5_gnp_fuzzy_rl_wide_hill_climbing.yaml"));
  for (const char* variant : {"ch5_gnp_fuzzy_rl_no_hill_climbing.yaml", "ch5_gnp_fuzzy_rl_wide_hill_climbing.yaml",
                              "ch5_gnp_fuzzy_rl_text_schedule.yaml"}) {
    EXPECT_EQ(settings(variant, {"name:", "  hill_climbing:"}), settings("ch5_gnp_fuzzy_rl.yaml", {"name:", "  hill_climbing:"})) << variant;
  }
  for (const char* variant : {"ch5_gnp_fuzzy_rl_no_penalties.yaml", "ch5_gnp_fuzzy_rl_avoidance_reward.yaml"}) {
    EXPECT_EQ(settings(variant, {"name:", "  fitness:"}), settings("ch5_gnp_fuzzy_rl.yaml", {"name:", "  fitness:"})) << variant;
  }
  EXPECT_EQ(settings("ch5_gnp_fuzzy_rl_online_learning.yaml", {"name:", "        test_learn:", "  reward:", "  test_reward:"}), ch5);
  std::string oneOfEach = settings("ch5_gnp_fuzzy_rl_one_of_each.yaml", {"name:"});
  for (std::size_t at; (at = oneOfEach.find("nodes: 1")) != std::string::npos;) oneOfEach.replace(at, 8, "nodes: 2");
  EXPECT_EQ(oneOfEach, ch5) << "one node of each type, else the same";
  EXPECT_EQ(loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl_one_of_each.yaml").controller.gnp->library->size(), 1 + 2 + 6);
  const Scenario text = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl_text_schedule.yaml");
  EXPECT_FALSE(text.evolution->generation.hillClimbs(1));
  EXPECT_TRUE(text.evolution->generation.hillClimbs(10)) << "§5.4's text: the first hill climbing at generation 10";
  EXPECT_EQ(settings("ch5_gnp_fuzzy_rl_eight_environments.yaml", {"name:", "    - {name: wall1b", "    - {name: wall2b", "    - {name: wall3b",
                                                                  "    - {name: wall4b"}),
            ch5);
  const Scenario none = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl_no_hill_climbing.yaml");
  EXPECT_EQ(none.evolution->generation.hillClimbEvery, 0);
  const Scenario with = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  EXPECT_EQ(with.evolution->generation.hillClimbEvery, 5);
  EXPECT_EQ(with.evolution->generation.hillClimbElites, 3);
  EXPECT_FALSE(with.evolution->generation.hillClimbDistinct) << "the thesis climbs its 3 elites";
  const Scenario wide = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl_wide_hill_climbing.yaml");
  EXPECT_EQ(wide.evolution->generation.hillClimbElites, 10);
  EXPECT_TRUE(wide.evolution->generation.hillClimbDistinct);
  EXPECT_EQ(with.evolution->generation.populationSize(), 200);
  EXPECT_EQ(with.controller.gnp->library->size(), 1 + 2 * 2 + 2 * 6) << "a start node and two of each node type";
  ASSERT_EQ(with.task.testEnvironments.size(), 10u);
  for (const Environment& e : with.task.testEnvironments) EXPECT_EQ(e.start.robotSpeed, 1.5) << e.name << ": moving, as in training";
}

}  // namespace gnplab

namespace gnplab {
namespace {

// The trained pursuit node, frozen while the GNP evolves, learns online in the held-out tests
// only where the scenario says so (test_learn, with the reward delivered in tests): the
// evolution's fitness is the frozen scenario's, the tests' trajectories are not.
TEST(ChapterFiveScenarios, ThePursuitNodeLearnsOnlineInTheTestsOnlyWhereTheScenarioSaysSo) {
  const Scenario frozen = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  const Scenario online = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl_online_learning.yaml");
  const gnp::NodeLibrary& library = *frozen.controller.gnp->library;
  ASSERT_EQ(library.functionName(15, 0), "fuzzy_rl_pursuit");
  gnp::Individual pursuer;  // the pursuit node in charge of every step
  pursuer.connections.assign(static_cast<std::size_t>(library.connectionCount()), 15);
  pursuer.q.assign(static_cast<std::size_t>(library.size() * library.subNodes()), 0.0);
  const auto testEnds = [&](const Scenario& s) {
    gnp::GnpConfig config = *s.controller.gnp;
    config.individual = pursuer;
    gnp::GnpController controller(config);
    const RunResult r = runController(s, controller, RunRecording{.keepTraces = true, .traceFolder = {}}, false);
    std::vector<std::pair<double, double>> ends;
    for (const EpisodeResult& e : r.episodes) ends.emplace_back(e.trace.rows.back().robotX, e.trace.rows.back().robotY);
    return ends;
  };
  const auto frozenEnds = testEnds(frozen), onlineEnds = testEnds(online);
  ASSERT_EQ(frozenEnds.size(), 10u);
  ASSERT_EQ(onlineEnds.size(), 10u);
  int differ = 0;
  for (std::size_t i = 0; i < frozenEnds.size(); ++i) differ += frozenEnds[i] != onlineEnds[i];
  EXPECT_GE(differ, 5) << "the node learning in the tests steers otherwise";
  const auto fitness = [&](const Scenario& s) {
    evolution::GnpEvaluator evaluator(evolution::Problem{s.world, s.task, s.evolution->fitness}, *s.controller.gnp, 1);
    gnp::Individual ind = pursuer;
    return evaluator.evaluateOne(ind, 1, 0, 0);
  };
  EXPECT_EQ(fitness(frozen), fitness(online)) << "frozen while evolving";
}

}  // namespace
}  // namespace gnplab
