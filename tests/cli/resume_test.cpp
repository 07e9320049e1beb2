// Checkpoints and resume through the gnplab command: a run killed with SIGKILL between
// checkpoints or inside a checkpoint write, or stopped with SIGTERM or SIGINT, resumes to the
// uninterrupted result in every output but the wall times; what cannot be resumed is said.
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

// A checkpoint written before generations files had their cache_hits column (13 cells a line) is
// read, as 0 hits, and a new run into its folder replaces it as any other.
TEST_F(Cli, ACheckpointFromBeforeTheCacheHitsColumnIsReadAndReplaced) {
  std::vector<Checkpoint> written;
  EvolutionControl control;
  control.checkpointEvery = 2;
  control.writeCheckpoint = [&](const Checkpoint& c) { written.push_back(c); };
  const Scenario scenario = shortEvolution(4, 1);
  (void)runEvolution(scenario, kNoFiles, {}, control);
  ASSERT_FALSE(written.empty());
  const fs::path out = dir / "run";
  EvolutionCheckpointWriter(out).write(written.front());
  std::string old;
  std::istringstream lines(readFile(checkpointGenerationsFor(out)));
  for (std::string line; std::getline(lines, line);) old += line.substr(0, line.rfind(',')) + "\n";
  ASSERT_EQ(old.rfind(std::string(kGenerationsFileHeaderWithoutHits), 0), 0u);
  std::string checkpoint = readFile(checkpointPathFor(out));
  const std::string bytes = "bytes: " + std::to_string(fs::file_size(checkpointGenerationsFor(out)));
  ASSERT_NE(checkpoint.find(bytes), std::string::npos) << checkpoint;
  checkpoint.replace(checkpoint.find(bytes), bytes.size(), "bytes: " + std::to_string(old.size()));
  write(checkpointGenerationsFor(out).filename().string(), old);
  write(checkpointPathFor(out).filename().string(), checkpoint);
  const Checkpoint read = readCheckpoint(checkpointPathFor(out).string());
  ASSERT_EQ(read.generations.size(), written.front().generations.size());
  for (std::size_t g = 0; g < read.generations.size(); ++g) {
    EXPECT_EQ(read.generations[g].best, written.front().generations[g].best);
    EXPECT_EQ(read.generations[g].cacheHits, 0);
  }
  const Result r = runGnplab("run " + write("short.yaml", scenario.resolvedYaml).string() + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(checkpointPathFor(out)));
  EXPECT_FALSE(fs::exists(checkpointGenerationsFor(out)));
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

/// The main job resolved (absolute paths), cut to 15 generations of 40 individuals, hill
/// climbing its best at 1, 6 and 11, without pictures: a second (some 15 s under the sanitizers).
std::string resumeScenarioText() {
  std::string text = loadScenario(kScenarios + "default.yaml").resolvedYaml;
  text = withValue(text, "  generations", "15");
  text = withValue(text, "  hill_climbing", "{every: 5, elites: 1, skip_unused: true}");
  text = withValue(text, "  mutants", "17");
  text = withValue(text, "  crossovers", "20");
  for (const char* key : {"  test_trace_images", "  trace_png", "  window_plot"}) text = withValue(text, key, "false");
  return text;
}

/// Each test gets a fresh folder; the uninterrupted reference run is made once for all
/// (sharedReferenceRun: once for every test process of the build).
class Resume : public Cli {
 protected:
  static void SetUpTestSuite() {
    const ReferenceRun made = sharedReferenceRun("resume", resumeScenarioText(), "--checkpoint-every 0");
    scenario = made.scenario;
    reference = made.out;
    referenceMade = made.result.status == 0 && !fs::exists(checkpointPathFor(reference));
    if (!referenceMade) std::cerr << made.result.output;
  }
  void SetUp() override {
    Cli::SetUp();
    ASSERT_TRUE(referenceMade) << "the uninterrupted reference run failed";
  }
  static std::vector<std::string> runArgs(const fs::path& out) {
    return {"run", scenario.string(), "--out", out.string(), "--checkpoint-every", "3"};
  }
  static inline fs::path scenario, reference;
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

// The evaluation cache switched off (evolution.evaluation_cache: false) changes only how the
// run ran: every file but the scenario's own name and key is the same.
TEST_F(Resume, TheEvaluationCacheSwitchedOffChangesOnlyHowTheRunRan) {
  const fs::path plain = write("plain.yaml", withFirstValue(readFile(scenario), "evaluation_cache", "false"));
  const Result r = runGnplab("run " + plain.string() + " --out " + (dir / "plain").string() + " --quiet --checkpoint-every 0");
  ASSERT_EQ(r.status, 0) << r.output;
  auto with = outputsWithoutTimes(reference), without = outputsWithoutTimes(dir / "plain");
  for (auto* files : {&with, &without}) {
    files->erase("scenario.resolved.yaml");  // its file name and the key
    auto summary = nlohmann::ordered_json::parse((*files)["summary.json"]);
    summary.erase("scenario_file");
    (*files)["summary.json"] = summary.dump(1);
  }
  EXPECT_EQ(with.size(), without.size());
  for (const auto& [name, text] : with) EXPECT_TRUE(text == without[name]) << name << " differs with the cache off";
  const auto off = nlohmann::json::parse(readFile(dir / "plain" / "summary.json"));
  const auto on = nlohmann::json::parse(readFile(reference / "summary.json"));
  EXPECT_EQ(off["execution"]["cache_hits"].get<long>(), 0);
  EXPECT_GT(on["execution"]["cache_hits"].get<long>(), 0);
  EXPECT_LT(on["execution"]["world_steps_simulated"].get<long>(), off["execution"]["world_steps_simulated"].get<long>());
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
    for (const std::string csv : {"true", "false"}) {
      const ReferenceRun made = sharedReferenceRun("training_csv_" + csv, shortTrainingText(100, "box2d", csv), "--checkpoint-steps 0");
      references[csv] = made;
      referencesMade &= made.result.status == 0 && !fs::exists(checkpointPathFor(made.out)) && !fs::exists(checkpointFilesFor(made.out));
      if (made.result.status != 0) std::cerr << made.result.output;
    }
  }
  void SetUp() override {
    Cli::SetUp();
    ASSERT_TRUE(referencesMade) << "an uninterrupted reference run failed";
  }
  static std::vector<std::string> runArgs(const fs::path& out, const std::string& csv = "true") {
    return {"run", references[csv].scenario.string(), "--out", out.string(), "--checkpoint-steps", "5000"};
  }
  static fs::path reference(const std::string& csv = "true") { return references[csv].out; }
  /// Resume `out`, then check it against the reference and that nothing of the checkpoint is left.
  void expectResumedToReference(const fs::path& out, const std::string& csv = "true") {
    const Result r = runGnplab("run --resume " + out.string() + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    expectSameOutputs(reference(csv), out);
    EXPECT_FALSE(fs::exists(checkpointPathFor(out))) << "a completed run removes its checkpoint";
    EXPECT_FALSE(fs::exists(checkpointFilesFor(out))) << "and the checkpoint's files";
  }
  static inline std::map<std::string, ReferenceRun> references;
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
  // The checkpoint of both training episodes is written before the tests begin, and the tests'
  // 400 000 steps take about 0.9 s (ten times that under the sanitizers): once it is there, the
  // run is in its tests. (A fixed wait of 0.2 s could land before the process had installed its
  // signal handlers on a loaded machine.)
  ASSERT_TRUE(waitForCheckpoint(checkpointPathFor(out), 2, "training_episodes_done")) << readFile(dir / "o.log");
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
