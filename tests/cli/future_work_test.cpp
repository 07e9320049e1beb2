// The thesis's future work (chapter 6) from the command line: every future_*.yaml scenario runs
// on both backends and writes its pictures (shortened here), and an evolution of node lists
// killed after a checkpoint resumes on another thread count to the uninterrupted outputs.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "tests/support/checkpoint_support.hpp"
#include "tests/support/cli_support.hpp"
#include "tests/support/scenario_support.hpp"
#include "tools/scenario/checkpoint_file.hpp"

namespace gnplab {
namespace {

using namespace gnplab::test;

/// A scenario of the future work, shortened: 3 generations of 12 individuals, one climbed, no
/// test traces.
std::string shortened(const std::string& name) {
  std::string text = loadScenario(kShippedScenarios + name).resolvedYaml;
  text = withValue(text, "  generations", "3");
  text = withValue(text, "  elites", "2");
  text = withValue(text, "  mutants", "5");
  text = withValue(text, "  crossovers", "5");
  text = std::regex_replace(text, std::regex("hill_climbing: \\{every: 5, elites: 3"), "hill_climbing: {every: 5, elites: 1");
  text = std::regex_replace(text, std::regex("choose: \\{top: [0-9]+"), "choose: {top: 3");
  text = withValue(text, "  test_trace_images", "false");
  return text;
}

TEST_F(Cli, EveryFutureWorkScenarioRunsOnBothBackendsAndWritesItsPictures) {
  GNPLAB_REQUIRE_PICTURES();
  for (const char* name : {"future_other_nodes.yaml", "future_other_nodes_ch4.yaml", "future_other_nodes_gnp.yaml",
                           "future_variable_size.yaml", "future_variable_size_17.yaml", "future_evolved_attributes.yaml",
                           "future_smooth.yaml"}) {
    const fs::path scenario = write(std::string("short_") + name, shortened(name));
    for (const char* backend : {"kinematic", "box2d"}) {
      const fs::path out = dir / (std::string(name) + "." + backend);
      const Result r = runGnplab("run " + scenario.string() + " --out " + out.string() + " --backend " + backend + " --quiet");
      ASSERT_EQ(r.status, 0) << name << " " << backend << ": " << r.output;
      for (const char* file : {"fitness.png", "individual.png", "trace.png", "individual.yaml", "summary.json"}) {
        EXPECT_TRUE(fs::exists(out / file)) << name << " " << backend << ": " << file;
      }
      const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
      const auto& metrics = summary["chosen"]["test_metrics"];
      EXPECT_GT(metrics["mean_abs_heading_change_deg"].get<double>(), 0.0) << name << ": the smoothness metrics in every summary";
      EXPECT_GT(metrics["mean_abs_wheel_change"].get<double>(), 0.0) << name;
      const bool sized = std::string(name).find("variable_size") != std::string::npos;
      EXPECT_EQ(fs::exists(out / "front.png"), sized) << name;
      EXPECT_EQ(fs::exists(out / "front.csv"), sized) << name;
      if (std::string(name) == "future_variable_size.yaml") {  // from 3 random nodes: never the scenario's list
        EXPECT_NE(readFile(out / "individual.yaml").find("own_nodes: true"), std::string::npos) << name;
      }
    }
  }
}

// The chosen individual of a node-list evolution, saved, runs again as a scenario's individual.
TEST_F(Cli, AnEvolvedNodeListIsSavedAndRunsAgainFromItsFile) {
  const fs::path scenario = write("sized.yaml", shortened("future_variable_size.yaml"));
  const fs::path out = dir / "sized";
  ASSERT_EQ(runGnplab("run " + scenario.string() + " --out " + out.string() + " --quiet").status, 0);
  // The same node functions without evolution, running the saved individual.
  std::string text = loadScenario(kShippedScenarios + "future_variable_size.yaml").resolvedYaml;
  text = text.substr(0, text.find("\nevolution:")) + "\n";
  text = withValue(text, "  individual_seed", "0\n  individual: " + (out / "individual.yaml").string());
  text = std::regex_replace(text, std::regex("  individual_seed: 0\n"), "");
  const fs::path again = write("again.yaml", text);
  const Result r = runGnplab("run " + again.string() + " --out " + (dir / "again").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto chosen = nlohmann::json::parse(readFile(out / "summary.json"))["chosen"]["test_metrics"];
  const auto rerun = nlohmann::json::parse(readFile(dir / "again" / "summary.json"));
  EXPECT_EQ(rerun["test_metrics"]["mean_abs_ball_angle_deg"], chosen["mean_abs_ball_angle_deg"]) << rerun.dump(1);
}

// Killed after a checkpoint on 2 threads and resumed on 1: the outputs of the uninterrupted run.
TEST_F(Cli, ANodeListEvolutionKilledResumesOnOneThreadToTheUninterruptedOutputs) {
  std::string text = shortened("future_variable_size.yaml");
  text = withValue(text, "  generations", "9");
  text = withValue(text, "    attribute_probability", "0.1");
  text = withValue(text, "    function_probability", "0.05");
  text = withValue(text, "    hill_climb_attributes", "true");
  const fs::path scenario = write("resumed.yaml", text);
  const fs::path reference = dir / "reference", out = dir / "killed";
  const Result first = runGnplab("run " + scenario.string() + " --out " + reference.string() + " --quiet --threads 2 --checkpoint-every 0");
  ASSERT_EQ(first.status, 0) << first.output;
  const pid_t pid = spawnGnplab({"run", scenario.string(), "--out", out.string(), "--checkpoint-every", "3", "--threads", "2"}, dir / "k.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 3)) << readFile(dir / "k.log");
  ::kill(pid, SIGKILL);
  waitGnplab(pid);
  EXPECT_NE(readFile(checkpointPathFor(out)).find("nodes: [{kind: 0"), std::string::npos) << "the checkpoint holds the node lists";
  const Result r = runGnplab("run --resume " + out.string() + " --threads 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  expectSameOutputs(reference, out);
}

}  // namespace
}  // namespace gnplab
