// Checkpoints and resume: the checkpoint file round-trips exactly and refuses what is not one;
// an evolution or a training run stopped and resumed (in process, and as a `gnplab run` killed
// with SIGKILL between checkpoints, killed inside a checkpoint write, or stopped with SIGTERM)
// ends exactly as the uninterrupted run, in every output but the wall times.
#include <gtest/gtest.h>
#include <signal.h>

#include <iostream>

#include <chrono>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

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

/// A scenario's text with `key: value` replaced at its first occurrence.
std::string withValue(std::string text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find(key + ": ");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t from = at + key.size() + 2;
  return text.replace(from, text.find('\n', from) - from, value);
}

/// Chapter 5's scenario cut to `generations` (hill climbing at 1, 6, ...), with `threads`.
Scenario shortEvolution(int generations, int threads) {
  const std::string text = withValue(readFile(kScenarios + "ch5_gnp_fuzzy_rl.yaml"), "  generations", std::to_string(generations));
  ScenarioOverrides o;
  o.threads = threads;
  return parseScenario(text, kScenarios + "ch5_gnp_fuzzy_rl.yaml", o);
}

const RunRecording kNoFiles{.keepTraces = false, .traceFolder = {}};

/// Everything of two generations' figures but their wall time.
void expectSameGeneration(const evolution::GenerationStats& a, const evolution::GenerationStats& b) {
  EXPECT_EQ(a.generation, b.generation);
  EXPECT_EQ(a.best, b.best) << a.generation;
  EXPECT_EQ(a.mean, b.mean) << a.generation;
  EXPECT_EQ(a.worst, b.worst) << a.generation;
  for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(a.top[k] == b.top[k] || (std::isnan(a.top[k]) && std::isnan(b.top[k])));
  EXPECT_EQ(a.hillClimbed, b.hillClimbed);
  EXPECT_EQ(a.bestBeforeHillClimbing, b.bestBeforeHillClimbing);
  EXPECT_EQ(a.hillClimbEvaluations, b.hillClimbEvaluations);
  EXPECT_EQ(a.hillClimbSkipped, b.hillClimbSkipped);
  EXPECT_EQ(a.skipped, b.skipped);
}

/// Stop after `after` generations; keep the checkpoint written then.
EvolutionResult interruptedAfter(const Scenario& s, int after, std::optional<Checkpoint>& written) {
  int done = 0;
  EvolutionControl control;
  control.stopRequested = [&] { return done >= after; };
  control.writeCheckpoint = [&](const Checkpoint& c) { written = c; };
  return runEvolution(s, kNoFiles, [&](const evolution::GenerationStats&) { ++done; }, control);
}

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
  EXPECT_FALSE(first.tested.empty());
  EXPECT_EQ(first.tested.front().fitness, first.generations.back().top[static_cast<std::size_t>(first.tested.front().fitnessRank - 1)]);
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

/// Chapter 4's training cut to `episodes` random episodes of 500 steps (resolved: absolute
/// paths), on `backend`, with `output` for its output section's flags.
std::string shortTrainingText(int episodes, const std::string& backend, const std::string& traceCsv = "true") {
  std::string text = loadScenario(kScenarios + "ch4_fuzzy_rl_walls.yaml").resolvedYaml;
  text = withValue(text, "  backend", backend);
  text = withValue(text, "  random_environments", "{count: " + std::to_string(episodes) + ", seed: 11, steps: 500, robot_speed: 0}");
  text = withValue(text, "  trace_csv", traceCsv);
  for (const char* key : {"  test_trace_images", "  window_plot"}) text = withValue(text, key, "false");
  return text;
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

// An evolution's checkpoints append their generations to DIR.checkpoint.generations.csv instead
// of rewriting them all each time (quadratic in the run's length: 2000 tiny generations took 30 s
// instead of 0.5 s). The checkpoint itself holds no generation, reads back exactly, and ignores
// lines appended after it (a kill between the append and its rename).
TEST_F(Cli, EvolutionCheckpointsAppendTheirGenerationsAndReadBackExactly) {
  std::vector<Checkpoint> written;
  EvolutionControl control;
  control.checkpointEvery = 2;
  control.writeCheckpoint = [&](const Checkpoint& c) { written.push_back(c); };
  (void)runEvolution(shortEvolution(8, 1), kNoFiles, {}, control);
  ASSERT_EQ(written.size(), 3u);  // after generations 2, 4 and 6
  const fs::path out = dir / "run";
  EvolutionCheckpointWriter writer(out);
  std::string before;
  for (const Checkpoint& c : written) {
    writer.write(c);
    const std::string generations = readFile(checkpointGenerationsFor(out));
    EXPECT_EQ(generations.rfind(before, 0), 0u) << "appended, never rewritten";
    before = generations;
    const std::string text = readFile(checkpointPathFor(out));
    EXPECT_EQ(text.find("best_before_hill_climbing"), std::string::npos) << "no generation in the checkpoint itself";
    const Checkpoint read = readCheckpoint(checkpointPathFor(out).string());
    ASSERT_EQ(read.generations.size(), c.generations.size());
    for (std::size_t g = 0; g < c.generations.size(); ++g) expectSameGeneration(read.generations[g], c.generations[g]);
    EXPECT_EQ(checkpointYaml(read), checkpointYaml(c));
  }
  // Lines past what the checkpoint holds are ignored; a file cut short is named.
  std::ofstream(checkpointGenerationsFor(out), std::ios::app) << "7,1,1,1,1,1,1,1,0.1,false,0,0,0\n";
  EXPECT_EQ(readCheckpoint(checkpointPathFor(out).string()).generations.size(), 6u);
  fs::resize_file(checkpointGenerationsFor(out), 100);
  try {
    (void)readCheckpoint(checkpointPathFor(out).string());
    ADD_FAILURE() << "a generations file cut short was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("run.checkpoint.generations.csv: error: is 100 bytes, shorter than the"), std::string::npos) << e.what();
  }
}

/// readCheckpoint refuses the file with an error located in it that says `says`.
void expectRefusedAt(const fs::path& path, const std::string& says) {
  try {
    (void)readCheckpoint(path.string());
    ADD_FAILURE() << "accepted; expected: " << says;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path.string() + ":", 0), 0u) << what;
    EXPECT_NE(what.find(says), std::string::npos) << what;
  }
}

// Each malformed checkpoint is refused with the file, line and column and the key.
TEST_F(Cli, AMalformedCheckpointIsALocatedError) {
  std::optional<Checkpoint> checkpoint;
  (void)interruptedAfter(shortEvolution(4, 1), 1, checkpoint);
  ASSERT_TRUE(checkpoint);
  const std::string good = checkpointYaml(*checkpoint);
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  const std::pair<std::string, std::string> cases[] = {
      {replaced("format: gnplab-checkpoint", "format: gnplab-q-table"), "format: expected 'gnplab-checkpoint'"},
      {replaced("generations_done: 1", "generations_done: 2"), "generations: expected the figures of the 2 generations done"},
      {replaced("connections: [", "connections: [x, "), "population[0].connections[0]: expected a number"},
      {replaced("{generation: 1, best:", "{generation: 1, colour: 3, best:"), "generations[0].colour: unknown key"},
      {replaced("world_steps: ", "world_steps: -"), "world_steps: expected an integer"},
  };
  for (const auto& [text, says] : cases) {
    const fs::path path = write("c.checkpoint.yaml", text);
    expectRefusedAt(path, says);
  }
}

/// `text` with the value of the first `key: ` after `from` replaced by `value` (up to the next
/// ',', '}', ']' or line end).
std::string withFirstValue(std::string text, const std::string& key, const std::string& value, std::size_t from = 0) {
  const std::size_t at = text.find(key + ": ", from);
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return text;
  const std::size_t begin = at + key.size() + 2;
  const std::size_t end = text.find_first_of(",}]\n", begin);
  return text.replace(begin, end - begin, value);
}

/// Readable, but not a checkpoint of its own scenario, or with numbers no run writes: each is a
/// located error (exit 2 from the command), where it was an unlocated exit 1, or accepted.
TEST_F(Cli, ACheckpointThatDoesNotFitItsScenarioOrHoldsImpossibleNumbersIsALocatedError) {
  std::optional<Checkpoint> evolutionCheckpoint;
  (void)interruptedAfter(shortEvolution(4, 1), 1, evolutionCheckpoint);
  ASSERT_TRUE(evolutionCheckpoint);
  const std::string evo = checkpointYaml(*evolutionCheckpoint);
  const std::size_t population = evo.find("population:");
  const std::size_t firstIndividual = evo.find("  - {", population);
  const std::size_t secondIndividual = evo.find("  - {", firstIndividual + 1);
  std::string oneLess = evo;
  oneLess.erase(firstIndividual, secondIndividual - firstIndividual);
  std::string connection = evo;
  const std::size_t first = connection.find("connections: [", population) + 14;
  connection.replace(first, connection.find(',', first) - first, "9999");
  // A training checkpoint of chapter 4 cut to 3 episodes.
  const Scenario training = parseScenario(shortTrainingText(3, "kinematic"), "short_ch4.yaml");
  std::optional<Checkpoint> trainingCheckpoint;
  TrainingControl control;
  control.checkpointSteps = 1;
  control.writeCheckpoint = [&](const TrainingProgress& p, std::span<const EpisodeResult>, double wallTimeS) {
    if (p.episodes.size() == 2) trainingCheckpoint = Checkpoint{training.sourcePath, training.resolvedYaml, {}, {}, {}, 0, wallTimeS, p, training.inputs};
  };
  (void)runScenario(training, kNoFiles, control);
  ASSERT_TRUE(trainingCheckpoint);
  const std::string tr = checkpointYaml(*trainingCheckpoint);
  std::string moreEpisodes = withFirstValue(tr, "training_episodes_done", "4");
  const std::size_t episodes = moreEpisodes.find("\n  - {environment:");
  const std::string line = moreEpisodes.substr(episodes, moreEpisodes.find('\n', episodes + 1) - episodes);
  moreEpisodes.insert(episodes, line + line);
  std::string shortTable = tr;
  shortTable.replace(shortTable.find("values: [") + 9, shortTable.find(", ", shortTable.find("values: [")) + 2 - shortTable.find("values: [") - 9, "");
  const std::pair<std::string, std::string> cases[] = {
      {connection, "population[0]: does not fit the scenario's node list: connection 0 points at node 9999"},
      {oneLess, "population: holds 199 individuals; the scenario's population has 200"},
      {withFirstValue(evo, "generations_done", "4"), "generations_done: expected an integer in [1, 3], got 4"},
      {withFirstValue(evo, "world_steps", "9223372036854775807"), "world_steps: expected an integer in [0, 9007199254740992]"},
      {withFirstValue(evo, "fitness", ".nan", population), "fitness: expected a number"},
      {withFirstValue(evo, "fitness", ".inf", population), "fitness: expected a number"},
      {withFirstValue(evo, "kind", "training"), "kind: a training checkpoint, but its scenario evolves"},
      {withFirstValue(tr, "kind", "evolution"), "kind: an evolution checkpoint, but its scenario does not evolve"},
      {moreEpisodes, "training_episodes_done: expected an integer in [0, 3], got 4"},
      {withFirstValue(tr, "steps", "9223372036854775807", tr.find("episodes:")), "steps: expected an integer in [0, 100000000]"},
      {withFirstValue(tr, "values", "[.nan", tr.find("learned:")), "learned.values[0]: expected a number"},
      {shortTable, "learned: holds"},
  };
  for (const auto& [text, says] : cases) {
    const fs::path out = dir / "run";
    const fs::path path = write("run.checkpoint.yaml", text);
    expectRefusedAt(path, says);
    const Result r = runGnplab("run --resume " + out.string() + " --quiet", 60);
    EXPECT_EQ(r.status, 2) << says << "\n" << r.output;
    EXPECT_EQ(r.output.rfind(path.string() + ":", 0), 0u) << r.output;
  }
}

// --- gnplab run --resume ------------------------------------------------------------------------

/// An output folder's files, each as text, with how the run ran taken out: the last column of
/// generations.csv (each generation's wall time) and summary.json's `execution` (wall times,
/// rates, threads: a run may be resumed on another thread count). Nothing else may differ.
std::map<std::string, std::string> outputsWithoutTimes(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    std::string text = readFile(e.path());
    if (name == "generations.csv") {
      std::string cut;
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);) cut += line.substr(0, line.rfind(',')) + "\n";
      text = cut;
    } else if (name == "summary.json") {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
      EXPECT_EQ(j.erase("execution"), 1u);
      text = j.dump(1);
    }
    files[name] = text;
  }
  return files;
}

void expectSameOutputs(const fs::path& a, const fs::path& b) {
  const auto x = outputsWithoutTimes(a), y = outputsWithoutTimes(b);
  ASSERT_GE(x.size(), 5u);
  EXPECT_EQ(x.size(), y.size());
  for (const auto& [name, text] : x) {
    const auto other = y.find(name);
    if (other == y.end()) {
      ADD_FAILURE() << name << " is missing from " << b;
    } else {
      const auto at = std::mismatch(text.begin(), text.end(), other->second.begin(), other->second.end());
      EXPECT_TRUE(text == other->second) << name << " differs between " << a << " and " << b << " at byte "
                                         << (at.first - text.begin()) << ": "
                                         << text.substr(static_cast<std::size_t>(std::max<long>(0, at.first - text.begin() - 80)), 160);
    }
  }
}

/// The main job resolved (absolute paths), cut to 15 generations of 40 individuals, hill
/// climbing its best at 1, 6 and 11, without pictures: a second (some 15 s under the sanitizers).
fs::path writeResumeScenario(const fs::path& dir) {
  std::string text = loadScenario(kScenarios + "default.yaml").resolvedYaml;
  text = withValue(text, "  generations", "15");
  text = withValue(text, "  hill_climbing", "{every: 5, elites: 1, skip_unused: true}");
  text = withValue(text, "  mutants", "17");
  text = withValue(text, "  crossovers", "20");
  for (const char* key : {"  test_trace_images", "  trace_png", "  window_plot"}) text = withValue(text, key, "false");
  std::ofstream(dir / "resume.yaml") << text;
  return dir / "resume.yaml";
}

/// Wait until the run has written a checkpoint of at least `done` generations (or, with
/// `key` training_episodes_done, training episodes).
bool waitForCheckpoint(const fs::path& path, int done, const std::string& key = "generations_done") {
  for (int i = 0; i < 60000; ++i) {
    if (fs::exists(path)) {
      const std::string text = readFile(path);
      const std::size_t at = text.find(key + ": ");
      if (at != std::string::npos && std::atoi(text.c_str() + at + key.size() + 2) >= done) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

/// A new empty folder for a test suite's shared files, named by `stem` and the process.
fs::path freshSuiteFolder(const std::string& stem) {
  const fs::path dir = fs::temp_directory_path() / (stem + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Each test gets a fresh folder; the uninterrupted reference run is made once for all.
class Resume : public Cli {
 protected:
  static void SetUpTestSuite() {
    shared = freshSuiteFolder("gnplab_resume_");
    scenario = writeResumeScenario(shared);
    reference = shared / "reference";
    const Result r = runGnplab("run " + scenario.string() + " --out " + reference.string() + " --checkpoint-every 0 --quiet");
    referenceMade = r.status == 0 && !fs::exists(checkpointPathFor(reference));
    if (!referenceMade) std::cerr << r.output;
  }
  static void TearDownTestSuite() { fs::remove_all(shared); }
  void SetUp() override {
    Cli::SetUp();
    ASSERT_TRUE(referenceMade) << "the uninterrupted reference run failed";
  }
  static std::vector<std::string> runArgs(const fs::path& out) {
    return {"run", scenario.string(), "--out", out.string(), "--checkpoint-every", "3"};
  }
  static inline fs::path shared, scenario, reference;
  static inline bool referenceMade = false;
};

TEST_F(Resume, ARunKilledBetweenCheckpointsResumesToTheUninterruptedResult) {
  const fs::path out = dir / "killed";
  const pid_t pid = spawnGnplab(runArgs(out), dir / "killed.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 3)) << readFile(dir / "killed.log");
  ::kill(pid, SIGKILL);
  ASSERT_EQ(waitGnplab(pid), -SIGKILL) << "the run ended before it could be killed";
  EXPECT_FALSE(fs::exists(out)) << "a killed run leaves no output folder";
  const Checkpoint left = readCheckpoint(checkpointPathFor(out).string());  // whole
  EXPECT_EQ(left.state.generation % 3, 0);
  const Result r = runGnplab("run --resume " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  expectSameOutputs(reference, out);
  EXPECT_FALSE(fs::exists(checkpointPathFor(out))) << "a completed run removes its checkpoint";
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path() << " was left";
    EXPECT_EQ(e.path().filename().string().find(".staging-"), std::string::npos) << e.path() << " was left";
  }
}

TEST_F(Resume, AKillInsideACheckpointWriteLosesOnlyTheLastInterval) {
  const fs::path out = dir / "torn";
  const pid_t pid = spawnGnplab(runArgs(out), dir / "torn.log", "GNPLAB_CRASH_TEST=checkpoint-write:3");
  ASSERT_EQ(waitGnplab(pid), -SIGKILL) << readFile(dir / "torn.log");
  const Checkpoint left = readCheckpoint(checkpointPathFor(out).string());  // the second, whole
  EXPECT_EQ(left.state.generation, 6);
  bool torn = false;  // the third, cut in half under its temporary name
  for (const auto& e : fs::directory_iterator(dir)) torn |= e.path().filename().string().find(".torn.checkpoint.yaml.tmp-") == 0;
  EXPECT_TRUE(torn);
  const Result r = runGnplab("run --resume " + out.string() + " --checkpoint-every 5 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  expectSameOutputs(reference, out);
}

TEST_F(Resume, SigtermStopsCleanlyWithWhatWasDoneAndTheRunResumes) {
  const fs::path out = dir / "stopped";
  const pid_t pid = spawnGnplab(runArgs(out), dir / "stopped.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 3)) << readFile(dir / "stopped.log");
  ::kill(pid, SIGTERM);
  ASSERT_EQ(waitGnplab(pid), 128 + SIGTERM) << readFile(dir / "stopped.log");
  const std::string log = readFile(dir / "stopped.log");
  EXPECT_NE(log.find("interrupted by SIGTERM after generation "), std::string::npos) << log;
  EXPECT_NE(log.find("gnplab run --resume " + out.string()), std::string::npos) << log;
  // What was done is in place, and says so.
  const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_TRUE(summary["evolution"]["interrupted"].get<bool>());
  const int done = summary["evolution"]["generations_done"].get<int>();
  EXPECT_GE(done, 3);
  EXPECT_LT(done, 15);
  EXPECT_EQ(readCheckpoint(checkpointPathFor(out).string()).state.generation, done);
  EXPECT_TRUE(fs::exists(out / "individual.yaml"));
  // Resumed (here on one thread): the uninterrupted result.
  const Result r = runGnplab("run " + scenario.string() + " --resume " + out.string() + " --threads 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  expectSameOutputs(reference, out);
}

TEST_F(Resume, WhatCannotBeResumedIsSaidClearly) {
  const Result none = runGnplab("run --resume " + (dir / "never").string());
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("never.checkpoint.yaml: error: no checkpoint to resume from"), std::string::npos) << none.output;
  // A checkpoint, then another scenario named with it, or a change of seed.
  const fs::path out = dir / "o";
  const pid_t pid = spawnGnplab(runArgs(out), dir / "o.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 3));
  ::kill(pid, SIGKILL);
  waitGnplab(pid);
  const Result other = runGnplab("run " + kScenarios + "ch5_gnp_fuzzy_rl.yaml --resume " + out.string());
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("is not the scenario the run in"), std::string::npos) << other.output;
  const Result seed = runGnplab("run --resume " + out.string() + " --seed 3");
  EXPECT_EQ(seed.status, 2) << seed.output;
  EXPECT_NE(seed.output.find("cannot change a run being resumed"), std::string::npos) << seed.output;
  const Result noScenario = runGnplab("run --out " + out.string());
  EXPECT_EQ(noScenario.status, 2) << noScenario.output;
  EXPECT_TRUE(fs::exists(checkpointPathFor(out))) << "a refused resume keeps the checkpoint";
}

// The thread count is how a run runs, never what it computes: started on 2 threads and resumed
// naming its scenario on 1, the run ends with the outputs of one that never named a thread count
// (scenario.resolved.yaml included), and only summary.json's `execution` says 1 thread.
TEST_F(Resume, TheThreadCountChangesOnlyHowTheRunRan) {
  const fs::path out = dir / "threads";
  const pid_t pid = spawnGnplab({"run", scenario.string(), "--out", out.string(), "--checkpoint-every", "3", "--threads", "2"},
                                dir / "threads.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 3)) << readFile(dir / "threads.log");
  ::kill(pid, SIGKILL);
  waitGnplab(pid);
  const Result r = runGnplab("run " + scenario.string() + " --resume " + out.string() + " --threads 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  expectSameOutputs(reference, out);
  EXPECT_EQ(readFile(out / "scenario.resolved.yaml"), readFile(reference / "scenario.resolved.yaml"));
  const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(summary["execution"]["threads"].get<int>(), 1);
  EXPECT_FALSE(summary["evolution"].contains("threads"));
}

// A file the run read (here its trained Fuzzy-RL table) that changes between the kill and the
// resume: the resume is refused, naming the file, rather than ending as neither run.
TEST_F(Resume, AResumeRefusesAFileTheRunReadThatHasChangedSince) {
  const std::string trained = kScenarios + "trained/sec3_3_fuzzy_rl_q_table.yaml";
  const fs::path table = dir / "table.yaml";
  fs::copy_file(trained, table);
  std::string text = readFile(scenario);
  const std::size_t at = text.find(fs::absolute(trained).lexically_normal().string());
  ASSERT_NE(at, std::string::npos);
  text.replace(at, fs::absolute(trained).lexically_normal().string().size(), table.string());
  const fs::path own = write("own_table.yaml", text);
  const fs::path out = dir / "o";
  const pid_t pid = spawnGnplab({"run", own.string(), "--out", out.string(), "--checkpoint-every", "3"}, dir / "o.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 3)) << readFile(dir / "o.log");
  ::kill(pid, SIGKILL);
  waitGnplab(pid);
  EXPECT_NE(readFile(checkpointPathFor(out)).find(table.string()), std::string::npos) << "the checkpoint names the table";
  // The same size, another content: one Q value changed.
  std::string q = readFile(table);
  const std::size_t value = q.find_first_of("123456789", q.find("q:"));
  q[value] = q[value] == '9' ? '8' : '9';
  std::ofstream(table, std::ios::binary | std::ios::trunc) << q;
  const Result r = runGnplab("run --resume " + out.string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output.rfind(checkpointPathFor(out).string() + ":", 0), 0u) << r.output;
  EXPECT_NE(r.output.find(table.string() + " has changed since the run started"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(checkpointPathFor(out))) << "a refused resume keeps the checkpoint";
  // Put back, it resumes.
  fs::copy_file(trained, table, fs::copy_options::overwrite_existing);
  const Result back = runGnplab("run --resume " + out.string() + " --quiet");
  EXPECT_EQ(back.status, 0) << back.output;
}

}  // namespace
}  // namespace gnplab

namespace gnplab {
namespace {

// A training run (no evolution) stops within its episode on SIGINT: the steps it ran are
// written and measured, the held-out tests still run, and the outputs say it was interrupted.
TEST_F(Cli, ATrainingRunStopsCleanlyOnSigintWithWhatItRan) {
  const fs::path out = dir / "o";
  const long steps = 5000000;  // about 5 s uninterrupted
  const pid_t pid = spawnGnplab({"run", kScenarios + "sec3_3_fuzzy_rl.yaml", "--out", out.string(), "--steps", std::to_string(steps)},
                                dir / "o.log");
  // Stop once the trace has grown (the run is inside its one long episode).
  for (int i = 0; i < 20000; ++i) {
    bool growing = false;
    for (const auto& e : fs::directory_iterator(dir)) {
      growing |= e.is_directory() && e.path().filename().string().rfind(".o.staging-", 0) == 0 && fs::exists(e.path() / "trace.csv") &&
                 fs::file_size(e.path() / "trace.csv") > 100000;
    }
    if (growing) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(pid, SIGINT);
  ASSERT_EQ(waitGnplab(pid), 128 + SIGINT) << readFile(dir / "o.log");
  EXPECT_NE(readFile(dir / "o.log").find("interrupted by SIGINT after "), std::string::npos) << readFile(dir / "o.log");
  const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  const long ran = summary["steps"].get<long>();
  EXPECT_GT(ran, 1000);
  EXPECT_LT(ran, steps);
  // The trace holds exactly the steps that ran (and the start row).
  const std::string trace = readFile(out / "trace.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), ran + 2) << "a header, the start and one row per step";
  EXPECT_TRUE(fs::exists(out / "q_table.yaml"));
}

/// Training runs of chapter 4 cut to 100 episodes on Box2D (about 0.3 s), checkpointed every
/// 5000 steps: with streamed traces (the checkpoint keeps hard links to them) and without (it
/// keeps the picture traces). The uninterrupted reference runs are made once for all.
class TrainingResume : public Cli {
 protected:
  static void SetUpTestSuite() {
    shared = freshSuiteFolder("gnplab_training_resume_");
    for (const std::string csv : {"true", "false"}) {
      const fs::path scenario = shared / ("training_csv_" + csv + ".yaml");
      std::ofstream(scenario) << shortTrainingText(100, "box2d", csv);
      const fs::path reference = shared / ("reference_csv_" + csv);
      const Result r = runGnplab("run " + scenario.string() + " --out " + reference.string() + " --checkpoint-steps 0 --quiet");
      referencesMade &= r.status == 0 && !fs::exists(checkpointPathFor(reference)) && !fs::exists(checkpointFilesFor(reference));
      if (r.status != 0) std::cerr << r.output;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(shared); }
  void SetUp() override {
    Cli::SetUp();
    ASSERT_TRUE(referencesMade) << "an uninterrupted reference run failed";
  }
  static std::vector<std::string> runArgs(const fs::path& out, const std::string& csv = "true") {
    return {"run", (shared / ("training_csv_" + csv + ".yaml")).string(), "--out", out.string(), "--checkpoint-steps", "5000"};
  }
  static fs::path reference(const std::string& csv = "true") { return shared / ("reference_csv_" + csv); }
  /// Resume `out`, then check it against the reference and that nothing of the checkpoint is left.
  void expectResumedToReference(const fs::path& out, const std::string& csv = "true") {
    const Result r = runGnplab("run --resume " + out.string() + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    expectSameOutputs(reference(csv), out);
    EXPECT_FALSE(fs::exists(checkpointPathFor(out))) << "a completed run removes its checkpoint";
    EXPECT_FALSE(fs::exists(checkpointFilesFor(out))) << "and the checkpoint's files";
  }
  static inline fs::path shared;
  static inline bool referencesMade = true;
};

TEST_F(TrainingResume, ARunKilledBetweenCheckpointsResumesToTheUninterruptedResult) {
  const fs::path out = dir / "killed";
  const pid_t pid = spawnGnplab(runArgs(out), dir / "killed.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 20, "training_episodes_done")) << readFile(dir / "killed.log");
  ::kill(pid, SIGKILL);
  ASSERT_EQ(waitGnplab(pid), -SIGKILL) << "the run ended before it could be killed";
  const Checkpoint left = readCheckpoint(checkpointPathFor(out).string());  // whole
  ASSERT_TRUE(left.training);
  EXPECT_EQ(left.training->episodes.size() % 10, 0u) << "every 5000 steps: every 10 episodes";
  EXPECT_EQ(left.training->files.size(), left.training->episodes.size()) << "one streamed trace per episode";
  expectResumedToReference(out);
}

TEST_F(TrainingResume, AKillInsideACheckpointWriteLosesOnlyTheLastInterval) {
  const fs::path out = dir / "torn";
  const pid_t pid = spawnGnplab(runArgs(out), dir / "torn.log", "GNPLAB_CRASH_TEST=checkpoint-write:3");
  ASSERT_EQ(waitGnplab(pid), -SIGKILL) << readFile(dir / "torn.log");
  const Checkpoint left = readCheckpoint(checkpointPathFor(out).string());  // the second, whole
  ASSERT_TRUE(left.training);
  EXPECT_EQ(left.training->episodes.size(), 20u);
  EXPECT_GT(std::distance(fs::directory_iterator(checkpointFilesFor(out)), fs::directory_iterator()), 20)
      << "the third checkpoint's files were linked before its torn write";
  expectResumedToReference(out);
}

TEST_F(TrainingResume, AFileOfTheCheckpointCutShortIsRefusedByName) {
  const fs::path out = dir / "cut";
  ASSERT_EQ(waitGnplab(spawnGnplab(runArgs(out), dir / "cut.log", "GNPLAB_CRASH_TEST=checkpoint-write:2")), -SIGKILL);
  const fs::path trace = checkpointFilesFor(out) / "trace_start7.csv";
  const std::uintmax_t bytes = fs::file_size(trace);
  fs::resize_file(trace, bytes - 10);  // what a power cut may leave of a file never fsync'ed
  const Result r = runGnplab("run --resume " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("trace_start7.csv, a file of the checkpoint, is cut short or changed (" + std::to_string(bytes - 10) +
                          " bytes, not " + std::to_string(bytes) + ")"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(checkpointPathFor(out))) << "a refused resume keeps the checkpoint";
}

TEST_F(TrainingResume, ASymbolicLinkInTheCheckpointsFilesIsRefusedEvenOfTheRecordedSize) {
  const fs::path out = dir / "linked";
  ASSERT_EQ(waitGnplab(spawnGnplab(runArgs(out), dir / "linked.log", "GNPLAB_CRASH_TEST=checkpoint-write:2")), -SIGKILL);
  const fs::path trace = checkpointFilesFor(out) / "trace_start7.csv";
  const fs::path elsewhere = dir / "elsewhere.csv";
  fs::rename(trace, elsewhere);  // a file of the recorded size, elsewhere, and a link to it
  fs::create_symlink(elsewhere, trace);
  const Result r = runGnplab("run --resume " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("trace_start7.csv, a file of the checkpoint, is not a regular file (a symbolic link)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "trace_start7.csv"));
}

// A stop that lands in the held-out tests (here of chapter 4 cut to 2 training episodes of 500
// steps, its 8 tests 50 000 steps long) ends the run within its test, with 128 + the signal:
// nothing is written into DIR, a checkpoint of every training episode is, and the resume runs
// only the tests, ending as the run uninterrupted. (It was deferred to the end: exit 0, and
// summary.json said not interrupted.)
TEST_F(Cli, AStopDuringTheHeldOutTestsEndsTheRunAndTheResumeRunsOnlyTheTests) {
  std::string text = shortTrainingText(2, "kinematic", "false");
  for (std::size_t at; (at = text.find("steps: 500}")) != std::string::npos;) text.replace(at, 11, "steps: 50000}");
  const fs::path scenario = write("long_tests.yaml", text);
  const fs::path reference = dir / "reference";
  ASSERT_EQ(runGnplab("run " + scenario.string() + " --out " + reference.string() + " --quiet", 600).status, 0);
  const fs::path out = dir / "o";
  const pid_t pid = spawnGnplab({"run", scenario.string(), "--out", out.string()}, dir / "o.log");
  // The 1000 training steps take a few milliseconds, the tests' 400 000 steps about 0.9 s (ten
  // times that under the sanitizers): 0.2 s in, the run is in its tests.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(waitGnplab(pid), 128 + SIGTERM) << readFile(dir / "o.log");
  EXPECT_NE(readFile(dir / "o.log").find("interrupted by SIGTERM during the held-out test"), std::string::npos) << readFile(dir / "o.log");
  EXPECT_FALSE(fs::exists(out)) << "an unfinished run writes no outputs";
  const Checkpoint left = readCheckpoint(checkpointPathFor(out).string());
  ASSERT_TRUE(left.training);
  EXPECT_EQ(left.training->episodes.size(), 2u);
  const Result r = runGnplab("run --resume " + out.string() + " --quiet", 600);
  ASSERT_EQ(r.status, 0) << r.output;
  expectSameOutputs(reference, out);
}

TEST_F(TrainingResume, SigtermStopsInsideAnEpisodeAndTheRunResumesWithItsPictureTraces) {
  const fs::path out = dir / "stopped";
  const pid_t pid = spawnGnplab(runArgs(out, "false"), dir / "stopped.log");
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 10, "training_episodes_done")) << readFile(dir / "stopped.log");
  ::kill(pid, SIGTERM);
  ASSERT_EQ(waitGnplab(pid), 128 + SIGTERM) << readFile(dir / "stopped.log");
  const std::string log = readFile(dir / "stopped.log");
  EXPECT_NE(log.find("interrupted by SIGTERM after "), std::string::npos) << log;
  EXPECT_NE(log.find("gnplab run --resume " + out.string()), std::string::npos) << log;
  EXPECT_TRUE(nlohmann::json::parse(readFile(out / "summary.json"))["interrupted"].get<bool>());
  // The checkpoint written on the stop: the episodes finished before it, each of those that
  // trace.png draws with its picture trace (no trace is streamed), and nothing of the episode
  // cut short.
  const Checkpoint left = readCheckpoint(checkpointPathFor(out).string());
  ASSERT_TRUE(left.training);
  const std::size_t done = left.training->episodes.size();
  EXPECT_GE(done, 10u);
  EXPECT_LT(done, 100u);
  EXPECT_TRUE(left.training->files.empty());
  const std::vector<std::size_t> drawn = shownLayers(100);
  for (std::size_t i = 0; i < done; ++i) {
    const bool isDrawn = std::find(drawn.begin(), drawn.end(), i) != drawn.end();
    EXPECT_EQ(left.training->pictureTraces[i], isDrawn ? "picture_trace_" + std::to_string(i + 1) + ".csv" : "") << i;
  }
  expectResumedToReference(out, "false");
}

}  // namespace
}  // namespace gnplab
