// Checkpoints and resume, in process: the checkpoint file round-trips exactly and refuses what
// is not one; an evolution or a training run stopped and resumed ends exactly as the
// uninterrupted run (tests/cli/resume_test.cpp: the same through the gnplab command, killed).
#include <gtest/gtest.h>
#include <signal.h>

#include <iostream>

#include <chrono>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "tests/support/checkpoint_support.hpp"
#include "tests/support/cli_support.hpp"
#include "render/trace_image.hpp"
#include "tests/support/scenario_support.hpp"
#include "tools/experiment/evolution_run.hpp"
#include "tools/experiment/training_checkpoint.hpp"
#include "tools/scenario/checkpoint_file.hpp"
#include "tools/scenario/config_node.hpp"

namespace gnplab {
namespace {

using namespace gnplab::test;

const std::string kScenarios = GNPLAB_SOURCE_DIR "/scenarios/";

TEST(Checkpoint, AResumedEvolutionEndsAsTheUninterruptedOne) {
  const EvolutionResult whole = runEvolution(shortEvolution(8, 2), kNoFiles, {});
  std::optional<Checkpoint> checkpoint;
  const EvolutionResult first = interruptedAfter(shortEvolution(8, 2), 3, checkpoint);
  ASSERT_TRUE(first.interrupted);
  ASSERT_EQ(first.generations.size(), 3u);
  ASSERT_TRUE(checkpoint);
  EXPECT_EQ(checkpoint->state.generation, 3);
  // Through the file, and on another thread count: the same end.
  const Checkpoint read = [&] {
    const fs::path path = fs::temp_directory_path() / ("gnplab_checkpoint_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(path) << checkpointYaml(*checkpoint);
    Checkpoint c = readCheckpoint(path.string());
    fs::remove(path);
    return c;
  }();
  EXPECT_EQ(checkpointYaml(read), checkpointYaml(*checkpoint));
  EvolutionControl control;
  control.resumeFrom = &read;
  const EvolutionResult resumed = runEvolution(shortEvolution(8, 1), kNoFiles, {}, control);
  EXPECT_FALSE(resumed.interrupted);
  ASSERT_EQ(resumed.generations.size(), whole.generations.size());
  for (std::size_t g = 0; g < whole.generations.size(); ++g) expectSameGeneration(resumed.generations[g], whole.generations[g]);
  EXPECT_EQ(resumed.worldSteps, whole.worldSteps);
  ASSERT_EQ(resumed.tested.size(), whole.tested.size());
  for (std::size_t r = 0; r < whole.tested.size(); ++r) {
    EXPECT_EQ(resumed.tested[r].index, whole.tested[r].index);
    EXPECT_EQ(resumed.tested[r].fitness, whole.tested[r].fitness);
    EXPECT_EQ(resumed.tested[r].individual, whole.tested[r].individual);
  }
  // An interrupted run still re-tests and chooses among what it evolved.
  ASSERT_FALSE(first.tested.empty());
  for (const TestedIndividual& t : first.tested) {
    EXPECT_LE(t.fitness, first.generations.back().best);
    if (t.fitnessRank <= 3) {
      EXPECT_EQ(t.fitness, first.generations.back().top[static_cast<std::size_t>(t.fitnessRank - 1)]);
    }
  }
}

// A stop asked during the last generation is one asked during the evolution: the run ends as an
// interrupted one, every generation done, re-tested and chosen (not thrown away by a stop that the
// re-tests would otherwise see).
TEST(Checkpoint, AStopInTheLastGenerationEndsTheEvolutionWithItsOutputs) {
  std::optional<Checkpoint> checkpoint;
  const EvolutionResult r = interruptedAfter(shortEvolution(4, 1), 4, checkpoint);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.generations.size(), 4u);
  EXPECT_FALSE(r.tested.empty());
  EXPECT_FALSE(checkpoint) << "no checkpoint after the last generation";
}

TEST(Checkpoint, TheFileKeepsEveryNumberExactlyTheNonFiniteOnesIncluded) {
  std::optional<Checkpoint> checkpoint;
  (void)interruptedAfter(shortEvolution(4, 2), 1, checkpoint);
  ASSERT_TRUE(checkpoint);
  Checkpoint c = *checkpoint;
  c.generations.front().worst = evolution::kSkippedFitness;
  c.generations.front().top[2] = std::numeric_limits<double>::quiet_NaN();
  c.state.known[7] = true;
  c.state.knownFitness[7] = evolution::kSkippedFitness;
  ASSERT_GE(c.state.population[3].q.size(), 3u);
  c.state.population[3].q[0] = 0.1;
  c.state.population[3].q[1] = -1e-300;
  c.state.population[3].q[2] = 1.0 / 3.0;
  c.faults.push_back({1, 7, false, "environment 'wall1': physics fault at step 3: \"quoted\"\nsecond line"});
  const std::string text = checkpointYaml(c);
  const fs::path path = fs::temp_directory_path() / ("gnplab_checkpoint_nf_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  const Checkpoint read = readCheckpoint(path.string());
  fs::remove(path);
  EXPECT_EQ(checkpointYaml(read), text);
  EXPECT_EQ(read.generations.front().worst, evolution::kSkippedFitness);
  EXPECT_TRUE(std::isnan(read.generations.front().top[2]));
  EXPECT_EQ(read.state.knownFitness[7], evolution::kSkippedFitness);
  EXPECT_EQ(read.state.population[3].q, c.state.population[3].q);
  EXPECT_EQ(read.faults.back().message, c.faults.back().message);
  EXPECT_EQ(read.scenarioYaml, c.scenarioYaml);
}

/// Everything two runs measured, episode by episode, and what they learned.
void expectSameRun(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    const EpisodeResult &x = a.episodes[i], &y = b.episodes[i];
    EXPECT_EQ(x.environment, y.environment);
    EXPECT_EQ(x.end.steps, y.end.steps) << x.environment;
    EXPECT_TRUE(test::sameMetrics(metricValues(x.total), metricValues(y.total))) << x.environment;
    EXPECT_TRUE(test::sameMetrics(metricValues(x.late), metricValues(y.late))) << x.environment;
    ASSERT_EQ(x.windows.size(), y.windows.size()) << x.environment;
    for (std::size_t w = 0; w < x.windows.size(); ++w) {
      EXPECT_EQ(x.windows[w].startStep, y.windows[w].startStep);
      EXPECT_TRUE(test::sameMetrics(metricValues(x.windows[w]), metricValues(y.windows[w]))) << x.environment << " window " << w;
    }
  }
  ASSERT_EQ(a.artefacts.size(), 1u);
  ASSERT_EQ(b.artefacts.size(), 1u);
  const auto& p = std::get<QTableArtefact>(a.artefacts[0].content);
  const auto& q = std::get<QTableArtefact>(b.artefacts[0].content);
  EXPECT_EQ(p.q, q.q);
  EXPECT_EQ(p.visits, q.visits);
}

TEST(Checkpoint, AResumedTrainingRunEndsAsTheUninterruptedOne) {
  for (const std::string backend : {"kinematic", "box2d"}) {
    SCOPED_TRACE(backend);
    const Scenario s = parseScenario(shortTrainingText(12, backend), "short_ch4.yaml");
    const RunResult whole = runScenario(s, kNoFiles);
    // The stop is asked before each episode and at its step 256: the 12th time is inside
    // episode 6, which is cut short; the checkpoint written then holds episodes 1 to 5.
    int asked = 0;
    RunRecording stopping = kNoFiles;
    stopping.stopRequested = [&] { return ++asked == 12; };
    std::vector<std::size_t> checkpointed;
    std::optional<Checkpoint> last;
    TrainingControl control;
    control.checkpointSteps = 1000;
    control.writeCheckpoint = [&](const TrainingProgress& p, std::span<const EpisodeResult> episodes, double wallTimeS) {
      EXPECT_EQ(episodes.size(), p.episodes.size());
      checkpointed.push_back(p.episodes.size());
      last = Checkpoint{s.sourcePath, s.resolvedYaml, {}, {}, {}, 0, wallTimeS, p, s.inputs};
    };
    const RunResult first = runScenario(s, stopping, control);
    EXPECT_TRUE(first.interrupted);
    EXPECT_EQ(first.episodes.size(), 6u + s.task.testEnvironments.size()) << "the episode cut short, then the tests";
    EXPECT_EQ(checkpointed, (std::vector<std::size_t>{2, 4, 5})) << "every 1000 steps, and on the stop";
    // Through the file, then resumed.
    ASSERT_TRUE(last);
    const fs::path file = fs::temp_directory_path() / ("gnplab_training_checkpoint_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << checkpointYaml(*last);
    Checkpoint back = readCheckpoint(file.string());
    fs::remove(file);
    ASSERT_TRUE(back.training);
    EXPECT_EQ(back.training->learned, last->training->learned);
    TrainingControl resume;
    resume.resumeFrom = &back;
    expectSameRun(whole, runScenario(s, kNoFiles, resume));
  }
}

TEST(RunRecording, OnlyDrawnTracesKeepsTheTrainingTracesATraceImageDrawsAndEveryTest) {
  const Scenario s = parseScenario(shortTrainingText(12, "kinematic"), "short_ch4.yaml");
  RunRecording recording;
  recording.onlyDrawnTraces = true;
  const RunResult thin = runScenario(s, recording);
  const RunResult all = runScenario(s);
  const std::vector<std::size_t> drawn = shownLayers(12);
  ASSERT_EQ(drawn.size(), 8u);
  for (std::size_t i = 0; i < thin.episodes.size(); ++i) {
    const bool kept = thin.episodes[i].test || std::find(drawn.begin(), drawn.end(), i) != drawn.end();
    EXPECT_EQ(thin.episodes[i].trace.rows.empty(), !kept) << i;
    if (kept) {
      EXPECT_EQ(traceToCsv(thin.episodes[i].trace), traceToCsv(all.episodes[i].trace)) << i;
    }
  }
}

TEST(Checkpoint, WhatDoesNotFitTheRunIsRefused) {
  std::optional<Checkpoint> checkpoint;
  (void)interruptedAfter(shortEvolution(4, 1), 2, checkpoint);
  ASSERT_TRUE(checkpoint);
  const auto refused = [&](Checkpoint c, const std::string& says) {
    EvolutionControl control;
    control.resumeFrom = &c;
    try {
      (void)runEvolution(shortEvolution(4, 1), kNoFiles, {}, control);
      ADD_FAILURE() << "accepted; expected: " << says;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  Checkpoint fewer = *checkpoint;
  fewer.state.population.pop_back();
  refused(fewer, "the checkpoint holds 199 individuals; the population has 200");
  Checkpoint wrongTarget = *checkpoint;
  wrongTarget.state.population[5].connections[0] = 9999;
  refused(wrongTarget, "individual 5 of the checkpoint");
  Checkpoint late = *checkpoint;
  late.state.generation = 4;
  refused(late, "after generation 4 of a run of 4");
}

}  // namespace
}  // namespace gnplab
