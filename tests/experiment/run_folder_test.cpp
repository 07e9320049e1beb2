// A run into a folder in process, through the library alone (no gnplab command, no signals):
// a stop asked by the observer leaves a checkpoint and what was done, the resume ends with
// exactly the outputs of the uninterrupted run, the observer hears the run and the library
// prints nothing, and a scenario changed with withOverrides is the experiment that is
// checkpointed and resumed.
#include "tools/experiment/run_folder.hpp"

#include <gtest/gtest.h>

#include "tests/support/checkpoint_support.hpp"
#include "tests/support/cli_support.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/output_folder.hpp"

namespace gnplab {
namespace {

using namespace gnplab::test;

/// Plain GNP chasing the ball: 6 generations of 20 individuals, chosen on 2 held-out starts.
constexpr const char* kShortEvolution = R"(version: 2
name: short_evolution
controller:
  type: gnp
  time: {model: budget, judgment_cost: 1, processing_cost: 3, budget: 8}
  judgments:
    - {name: ball_angle, input: ball_angle_deg, thresholds: [-10, 10], nodes: 2}
    - {name: ball_distance, input: ball_distance_cm, thresholds: [20, 50], nodes: 2}
  processing:
    - {name: turn_left, turn_deg: 10, nodes: 2}
    - {name: turn_right, turn_deg: -10, nodes: 2}
    - {name: high_speed, speed: 2.0, nodes: 2}
task:
  reward: gnp_ball_pursuit
  termination: [{rule: ball_reached}]
  environments:
    - {name: start, robot: {x: 110, y: 90, heading_deg: 90, speed: 1}, ball: {x: 60, y: 150}, steps: 150}
  random_test_environments: {count: 2, seed: 7, steps: 200}
evolution: {generations: 6, elites: 2, mutants: 12, crossovers: 6, tournament: 3, fitness: {name: ball_pursuit_speed}, choose: {top: 3}}
run: {seed: 3}
output: {trace_png: false}
)";

/// Records what the run tells it; asks to stop once `stopAfter` generations are done.
class RecordingObserver final : public RunObserver {
 public:
  explicit RecordingObserver(int stopAfter = -1) : m_stopAfter(stopAfter) {}
  void folderTaken() override { ++folderTakenCalls; }
  void started(const Scenario&, const fs::path&, const fs::path& staging, const Checkpoint* resumedFrom) override {
    ++startedCalls;
    resumed = resumedFrom != nullptr;
    EXPECT_TRUE(fs::is_directory(staging));
  }
  void generationDone(const evolution::GenerationStats& g, double) override { generations.push_back(g.generation); }
  bool stopRequested() override { return m_stopAfter >= 0 && static_cast<int>(generations.size()) >= m_stopAfter; }

  int folderTakenCalls = 0, startedCalls = 0;
  bool resumed = false;
  std::vector<int> generations;

 private:
  int m_stopAfter;
};

class RunFolder : public Cli {};

TEST_F(RunFolder, AnEvolutionStoppedByItsObserverResumesToTheUninterruptedOutputs) {
  const Scenario scenario = parseScenario(kShortEvolution, (dir / "short.yaml").string());
  RecordingObserver whole;
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  const FolderRun complete = runIntoFolder(scenario, dir / "whole", whole);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "") << "the library prints nothing";
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "the library prints nothing";
  EXPECT_EQ(complete.outcome, FolderRun::Outcome::Complete);
  EXPECT_EQ(whole.generations, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(whole.folderTakenCalls, 1);
  EXPECT_EQ(whole.startedCalls, 1);
  ASSERT_TRUE(complete.evolution.has_value());
  EXPECT_FALSE(fs::exists(checkpointPathFor(dir / "whole")));
  EXPECT_TRUE(fs::exists(dir / "whole" / "individual.yaml"));
  for (const fs::path& f : complete.outputs.written) EXPECT_TRUE(fs::exists(f)) << f;

  RecordingObserver stopping(2);
  const FolderRun stopped = runIntoFolder(scenario, dir / "parts", stopping, {.checkpointEvery = 0});
  EXPECT_EQ(stopped.outcome, FolderRun::Outcome::Interrupted);
  EXPECT_EQ(stopped.evolution->generations.size(), 2u);
  ASSERT_TRUE(fs::exists(checkpointPathFor(dir / "parts")));

  RecordingObserver going(-1);
  const FolderRun resumed = resumeIntoFolder(dir / "parts", going);
  EXPECT_EQ(resumed.outcome, FolderRun::Outcome::Complete);
  EXPECT_TRUE(going.resumed);
  EXPECT_EQ(going.generations, (std::vector<int>{3, 4, 5, 6}));
  EXPECT_FALSE(fs::exists(checkpointPathFor(dir / "parts")));
  expectSameOutputs(dir / "whole", dir / "parts");
}

TEST_F(RunFolder, AScenarioChangedWithOverridesIsTheExperimentCheckpointedAndResumed) {
  const Scenario file = parseScenario(kShortEvolution, (dir / "short.yaml").string());
  const Scenario edited = withOverrides(file, {.seed = 11});
  ASSERT_EQ(edited.seed, 11u);
  EXPECT_NE(edited.resolvedYaml.find("seed: 11"), std::string::npos) << "the resolved YAML says what runs";
  EXPECT_EQ(withOverrides(file, {}).resolvedYaml, file.resolvedYaml) << "no override, the same experiment";

  RecordingObserver stopping(2);
  ASSERT_EQ(runIntoFolder(edited, dir / "edited", stopping).outcome, FolderRun::Outcome::Interrupted);
  Scenario checkpointed;
  (void)readCheckpoint(checkpointPathFor(dir / "edited").string(), &checkpointed);
  EXPECT_EQ(checkpointed.seed, 11u) << "the checkpoint holds the edited experiment";
  RecordingObserver going;
  const FolderRun resumed = resumeIntoFolder(dir / "edited", going);
  EXPECT_EQ(resumed.scenario.seed, 11u);

  RecordingObserver direct, original;
  (void)runIntoFolder(edited, dir / "direct", direct);
  (void)runIntoFolder(file, dir / "original", original);
  expectSameOutputs(dir / "direct", dir / "edited");
  EXPECT_NE(readFile(dir / "original" / "individual.yaml"), readFile(dir / "edited" / "individual.yaml"))
      << "another seed, another individual: the resume ran the edited experiment";
}

TEST_F(RunFolder, ATrainingRunStoppedBetweenEpisodesResumesToTheUninterruptedOutputs) {
  const Scenario scenario = parseScenario(shortTrainingText(4, "kinematic"), (dir / "training.yaml").string());
  RecordingObserver whole;
  ASSERT_EQ(runIntoFolder(scenario, dir / "whole", whole).outcome, FolderRun::Outcome::Complete);

  // Stop once the second training episode's checkpoint is written (each episode is 500 steps).
  struct StopAtSecondEpisode final : RunObserver {
    explicit StopAtSecondEpisode(fs::path checkpoint) : path(std::move(checkpoint)) {}
    bool stopRequested() override { return fs::exists(path) && readFile(path).find("episodes_done: 2") != std::string::npos; }
    fs::path path;
  } stopping(checkpointPathFor(dir / "parts"));
  const FolderRun stopped = runIntoFolder(scenario, dir / "parts", stopping, {.checkpointSteps = 500});
  ASSERT_EQ(stopped.outcome, FolderRun::Outcome::Interrupted);
  ASSERT_TRUE(fs::exists(checkpointPathFor(dir / "parts")));
  RecordingObserver going;
  const FolderRun resumed = resumeIntoFolder(dir / "parts", going);
  EXPECT_EQ(resumed.outcome, FolderRun::Outcome::Complete);
  EXPECT_TRUE(going.resumed);
  expectSameOutputs(dir / "whole", dir / "parts");
}

TEST_F(RunFolder, AFolderThatIsNotGnplabsIsRefusedBeforeAnythingRuns) {
  std::ofstream(dir / "mine.txt") << "a user's file";
  RecordingObserver observer;
  EXPECT_THROW((void)runIntoFolder(parseScenario(kShortEvolution, "short.yaml"), dir, observer), OutputRefused);
  EXPECT_TRUE(observer.generations.empty());
  EXPECT_EQ(readFile(dir / "mine.txt"), "a user's file");
  EXPECT_THROW((void)resumeIntoFolder(dir / "never_ran", observer), ConfigError);
}

}  // namespace
}  // namespace gnplab
