// What a careless or hostile user does: malformed files, inputs that are not files,
// outputs that must survive failed, concurrent and killed runs, and learning that diverges.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <string>

#include "tests/support/cli_support.hpp"

using namespace gnplab::test;

namespace {

const fs::path kCorpus = GNPLAB_SOURCE_DIR "/tests/corpus/malformed";
const std::string kFuzzyRl = GNPLAB_SOURCE_DIR "/scenarios/sec3_3_fuzzy_rl.yaml";

/// A PID that no process has: a child that has exited and been reaped.
pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

/// True if `text` starts with "PATH:LINE:COLUMN: error: " and a word. (No std::regex: GCC 12
/// warns falsely inside <regex> in sanitizer builds.)
bool startsLocated(const std::string& text, const std::string& path) {
  if (text.rfind(path + ":", 0) != 0) return false;
  std::size_t i = path.size() + 1;
  for (int field = 0; field < 2; ++field) {
    const std::size_t digits = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == digits || i >= text.size() || text[i] != ':') return false;
    ++i;
  }
  const std::string error = " error: ";
  return text.compare(i, error.size(), error) == 0 && i + error.size() < text.size() && text[i + error.size()] != ' ';
}

/// The number after "seed: " in a text, or "" if there is none.
std::string seedIn(const std::string& text) {
  const std::size_t at = text.find("seed: ");
  if (at == std::string::npos) return "";
  std::size_t end = at + 6;
  while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
  return text.substr(at + 6, end - at - 6);
}

/// The files in a folder, hidden ones included.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

// Every file of the corpus is refused with exit status 2 and a message that starts with the
// file, line and column, within the time limit, and nothing is written.
TEST_F(Cli, EveryMalformedCorpusFileIsRefusedWithALocatedError) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string path = entry.path().string();
    const fs::path out = dir / "out";
    const Result r = runGnplab("run " + path + " --out " + out.string(), 30);
    EXPECT_EQ(r.status, 2) << path << "\n" << r.output;
    EXPECT_TRUE(startsLocated(r.output, path)) << r.output;
    EXPECT_FALSE(fs::exists(out)) << path;
    EXPECT_EQ(listing(dir), std::vector<std::string>{}) << path << ": a staging folder was left";
  }
  EXPECT_GE(files, 50);
}

TEST_F(Cli, WhatIsNotARegularFileIsNamedNotRead) {
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(dir / "folder.yaml");
  for (const auto& [input, says] : std::vector<std::pair<std::string, std::string>>{
           {(dir / "folder.yaml").string(), "is a directory"},
           {fifo.string(), "is not a regular file"},
           {"/dev/zero", "is not a regular file"}}) {
    const Result r = runGnplab("validate " + input, 10);  // a read of /dev/zero or a FIFO would never end
    EXPECT_EQ(r.status, 2) << input << "\n" << r.output;
    EXPECT_NE(r.output.find(input + ": error: " + says), std::string::npos) << r.output;
  }
  // A Q-table path that is a FIFO, and a trace that is a folder.
  const fs::path scenario = write("s.yaml", readFile(kFuzzyRl) + "\n");
  std::string text = readFile(scenario);
  text.replace(text.find("  algorithm: sarsa_lambda"), 0, "  q_table: fifo.yaml\n");
  write("s.yaml", text);
  const Result table = runGnplab("validate " + scenario.string(), 10);
  EXPECT_EQ(table.status, 2) << table.output;
  EXPECT_NE(table.output.find("fifo.yaml: error: is not a regular file"), std::string::npos) << table.output;
  const Result trace = runGnplab("render " + (dir / "folder.yaml").string() + " --out " + (dir / "x.png").string(), 10);
  EXPECT_EQ(trace.status, 2);
  EXPECT_NE(trace.output.find("is a directory"), std::string::npos) << trace.output;
}

TEST_F(Cli, ARunThatFailsLeavesTheEarlierOutputsByteForByte) {
  const fs::path out = dir / "o";
  ASSERT_EQ(runGnplab("run " + kFuzzyRl + " --out " + out.string() + " --steps 1100 --quiet").status, 0);
  const std::string summary = readFile(out / "summary.json"), trace = readFile(out / "trace.csv");
  // Learning that diverges fails the run at the step where it happens (exit 1)...
  std::string text = readFile(kFuzzyRl);
  for (const char* key : {"alpha: 0.1", "gamma: 0.7", "lambda: 0.5"}) {
    const std::string k(key);
    text.replace(text.find(k), k.size(), k.substr(0, k.find(':')) + ": 1");
  }
  const Result diverged = runGnplab("run " + write("diverge.yaml", text).string() + " --out " + out.string());
  EXPECT_EQ(diverged.status, 1) << diverged.output;
  EXPECT_NE(diverged.output.find("environment 'start', step "), std::string::npos) << diverged.output;
  EXPECT_NE(diverged.output.find("TD learning diverged"), std::string::npos) << diverged.output;
  EXPECT_NE(diverged.output.find("alpha 1, gamma 1, lambda 1"), std::string::npos) << diverged.output;
  // ... and the earlier run's outputs are untouched, with nothing left beside them.
  EXPECT_EQ(readFile(out / "summary.json"), summary);
  EXPECT_EQ(readFile(out / "trace.csv"), trace);
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"diverge.yaml", "o"}));
  // A later run replaces the whole set, whatever a user put in its way inside the folder.
  fs::remove(out / "windows.csv");
  fs::create_directory(out / "windows.csv");
  ASSERT_EQ(runGnplab("run " + kFuzzyRl + " --out " + out.string() + " --steps 1100 --seed 2 --backend box2d --quiet").status, 0);
  EXPECT_TRUE(fs::is_regular_file(out / "windows.csv"));
  EXPECT_NE(readFile(out / "summary.json").find("\"backend\": \"box2d\""), std::string::npos);
}

TEST_F(Cli, ConcurrentRunsIntoOneFolderLeaveOneCompleteSet) {
  const fs::path out = dir / "shared";
  std::string commands;
  for (int seed = 1; seed <= 4; ++seed) {
    commands += std::string(GNPLAB_EXE) + " run " + kFuzzyRl + " --out " + out.string() + " --steps 1100 --quiet --seed " +
                std::to_string(seed) + " & ";
  }
  ASSERT_EQ(std::system((commands + "wait").c_str()), 0);
  // Whichever run finished last, every file in the folder is from that run.
  const std::string resolved = readFile(out / "scenario.resolved.yaml");
  const std::string seed = seedIn(resolved);
  ASSERT_FALSE(seed.empty()) << resolved;
  EXPECT_NE(readFile(out / "summary.json").find("\"seed\": " + seed), std::string::npos);
  const fs::path alone = dir / "alone";
  ASSERT_EQ(runGnplab("run " + kFuzzyRl + " --out " + alone.string() + " --steps 1100 --quiet --seed " + seed).status, 0);
  for (const char* file : {"trace.csv", "windows.csv", "q_table.yaml"}) {
    EXPECT_EQ(readFile(out / file), readFile(alone / file)) << file;
  }
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"alone", "shared"}));
}

// A run that starts while another writes into the same folder waits for it: it never removes
// the other's checkpoint (a training run's DIR.checkpoint.files/ especially), and both finish.
TEST_F(Cli, ARunIntoAFolderAnotherRunIsWritingWaitsForItAndBothFinish) {
  const fs::path out = dir / "shared";
  const std::string ch4 = GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml";
  const pid_t training =
      spawnGnplab({"run", ch4, "--out", out.string(), "--steps", "200", "--checkpoint-steps", "5000"}, dir / "training.log");
  const fs::path checkpoint = dir / "shared.checkpoint.yaml";
  for (int i = 0; i < 30000 && !fs::exists(checkpoint); ++i) ::usleep(1000);
  ASSERT_TRUE(fs::exists(checkpoint)) << readFile(dir / "training.log");
  const pid_t second = spawnGnplab({"run", kFuzzyRl, "--out", out.string(), "--steps", "1100"}, dir / "second.log");
  EXPECT_EQ(waitGnplab(training), 0) << readFile(dir / "training.log");
  EXPECT_EQ(waitGnplab(second), 0) << readFile(dir / "second.log");
  EXPECT_NE(readFile(dir / "second.log").find("gnplab: waiting for the gnplab run (PID " + std::to_string(training) + ") writing into"),
            std::string::npos)
      << readFile(dir / "second.log");
  EXPECT_EQ(seedIn(readFile(out / "scenario.resolved.yaml")), "1");
  EXPECT_NE(readFile(out / "scenario.resolved.yaml").find("sec3_3_fuzzy_rl"), std::string::npos) << "the last to finish wins";
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"second.log", "shared", "training.log"})) << "no checkpoint, lock or staging left";
}

// What lies beside DIR under a checkpoint's names is removed by a new run only when gnplab can
// prove it wrote it; anything else is left, named, and the run refused (with --quiet too).
TEST_F(Cli, ANewRunRemovesOnlyACheckpointGnplabWrote) {
  const fs::path out = dir / "o";
  write("o.checkpoint.yaml", "my notes\n");
  fs::create_directories(dir / "o.checkpoint.files");
  write("o.checkpoint.files/data.csv", "mine\n");
  const Result foreignFile = runGnplab("run " + kFuzzyRl + " --out " + out.string() + " --steps 1100 --quiet");
  EXPECT_EQ(foreignFile.status, 2) << foreignFile.output;
  EXPECT_NE(foreignFile.output.find("o.checkpoint.yaml: error: is not a checkpoint gnplab wrote"), std::string::npos) << foreignFile.output;
  EXPECT_EQ(readFile(dir / "o.checkpoint.yaml"), "my notes\n");
  fs::remove(dir / "o.checkpoint.yaml");
  const Result foreignFolder = runGnplab("run " + kFuzzyRl + " --out " + out.string() + " --steps 1100 --quiet");
  EXPECT_EQ(foreignFolder.status, 2) << foreignFolder.output;
  EXPECT_NE(foreignFolder.output.find("o.checkpoint.files: error: is not a checkpoint's files folder gnplab wrote"), std::string::npos)
      << foreignFolder.output;
  EXPECT_EQ(readFile(dir / "o.checkpoint.files/data.csv"), "mine\n");
  EXPECT_FALSE(fs::exists(out));
  // gnplab's own (its format's header, its marker) are replaced.
  write("o.checkpoint.yaml", "format: gnplab-checkpoint\nversion: 1\n");
  write("o.checkpoint.files/.gnplab-checkpoint-files", "");
  const Result own = runGnplab("run " + kFuzzyRl + " --out " + out.string() + " --steps 1100 --quiet");
  EXPECT_EQ(own.status, 0) << own.output;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"o"});
}

// sweep, compare, calibrate and compare-methods stop on SIGINT as run does: exit 130, nothing
// written, no staging folder left behind (SIGINT killed them and left .DIR.staging-PID).
TEST_F(Cli, EveryCommandWithAnOutputFolderStopsCleanlyOnSigint) {
  const std::string ch4 = GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml";
  const std::vector<std::vector<std::string>> commands = {
      {"sweep", ch4, "--seeds", "4"},
      {"compare", ch4},
      {"calibrate"},
      {"compare-methods", GNPLAB_SOURCE_DIR "/scenarios/suites/thesis_methods.yaml", "--seeds", "1"}};
  for (std::vector<std::string> args : commands) {
    SCOPED_TRACE(args[0]);
    const fs::path out = dir / "out";
    args.insert(args.end(), {"--out", out.string()});
    const pid_t pid = spawnGnplab(args, dir / "log.txt");
    bool staging = false;
    for (int i = 0; i < 20000 && !staging; ++i) {
      for (const auto& e : fs::directory_iterator(dir)) staging |= e.path().filename().string().rfind(".out.staging-", 0) == 0;
      if (!staging) ::usleep(500);
    }
    ASSERT_TRUE(staging) << readFile(dir / "log.txt");
    ::kill(pid, SIGINT);
    EXPECT_EQ(waitGnplab(pid), 130) << readFile(dir / "log.txt");
    EXPECT_NE(readFile(dir / "log.txt").find("gnplab: interrupted by SIGINT"), std::string::npos) << readFile(dir / "log.txt");
    EXPECT_EQ(listing(dir), std::vector<std::string>{"log.txt"});
    fs::remove(dir / "log.txt");
  }
}

// A methods label or key is shown in methods.md, methods.csv and the charts: one with a control
// character or a line break (which broke methods.md and put ESC into methods.csv) is a located
// error, as a scenario name is (tests/corpus/malformed/name_with_control_bytes.yaml).
TEST_F(Cli, AMethodsLabelWithControlCharactersIsALocatedError) {
  const std::string scenario = GNPLAB_SOURCE_DIR "/scenarios/fig3_6_fuzzy_pursuit.yaml";
  for (const std::string& entry : {"{key: a, label: \"two\\nlines\", scenario: " + scenario + "}",
                                   "{key: \"a\\e[31m\", scenario: " + scenario + "}"}) {
    const fs::path methods = write("m.yaml", "format: gnplab-methods\nversion: 1\nmethods:\n  - " + entry + "\n");
    const Result r = runGnplab("compare-methods " + methods.string() + " --seeds 1 --out " + (dir / "out").string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(startsLocated(r.output, methods.string())) << r.output;
    EXPECT_NE(r.output.find("holds a control character or invalid UTF-8"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << "echoed escaped";
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

// A graph picture is drawn only up to kMaxDrawnEdges connections: Graphviz's layout cannot be
// stopped, and a judgment of 1000 thresholds kept a run drawing individual.png for more than 10
// minutes. validate warns, the run writes individual.dot only, and Graphviz prints nothing.
TEST_F(Cli, AGraphTooLargeToLayOutInBoundedTimeIsNotDrawnAndValidateWarns) {
  std::string text = readFile(GNPLAB_SOURCE_DIR "/scenarios/sec3_4_gnp.yaml");
  std::string thresholds;
  for (int i = 0; i < 300; ++i) thresholds += (i ? ", " : "") + std::to_string(-150 + i);
  const std::string from = "thresholds: [-10, 10]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "thresholds: [" + thresholds + "]");
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"generations: 200", "generations: 2"},
                                   {"random_test_environments: {count: 10, seed: 7, steps: 2000}",
                                    "random_test_environments: {count: 1, seed: 7, steps: 50}"}}) {
    ASSERT_NE(text.find(key), std::string::npos) << key;
    text.replace(text.find(key), key.size(), value);
  }
  const fs::path scenario = write("wide.yaml", text);
  const Result validate = runGnplab("validate " + scenario.string());
  EXPECT_EQ(validate.status, 0) << validate.output;
  EXPECT_NE(validate.output.find("so individual.png is not drawn"), std::string::npos) << validate.output;
  const Result run = runGnplab("run " + scenario.string() + " --out " + (dir / "o").string() + " --quiet", 60);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(run.output, "") << "nothing printed under --quiet, Graphviz included";
  EXPECT_TRUE(fs::exists(dir / "o" / "individual.dot"));
  EXPECT_FALSE(fs::exists(dir / "o" / "individual.png"));
}

TEST_F(Cli, WhatKilledRunsLeftIsRemovedAndLiveRunsAreLeftAlone) {
  const std::string dead = std::to_string(deadPid()), live = std::to_string(::getpid());
  for (const std::string& name : {".o.staging-" + dead, ".o.staging-" + live, ".x.png.tmp-" + dead}) {
    fs::create_directory(dir / name);
    write(name + "/trace.csv", "half a trace");
  }
  ASSERT_EQ(runGnplab("run " + kFuzzyRl + " --out " + (dir / "o").string() + " --steps 1100 --quiet").status, 0);
  if (!kWithPictures) {  // render draws nothing, so it leaves the dead render's temporary file
    EXPECT_EQ(listing(dir), (std::vector<std::string>{".o.staging-" + live, ".x.png.tmp-" + dead, "o"}));
    return;
  }
  ASSERT_EQ(runGnplab("render " + (dir / "o" / "trace.csv").string() + " --out " + (dir / "x.png").string()).status, 0);
  EXPECT_EQ(listing(dir), (std::vector<std::string>{".o.staging-" + live, "o", "x.png"}));
}

TEST_F(Cli, OnlyFoldersAndFilesGnplabWroteAreReplaced) {
  fs::create_directory(dir / "foreign");
  write("foreign/notes.txt", "mine");
  const Result foreign = runGnplab("run " + kFuzzyRl + " --out " + (dir / "foreign").string() + " --steps 1100");
  EXPECT_EQ(foreign.status, 2);
  EXPECT_NE(foreign.output.find("holds files gnplab did not write"), std::string::npos) << foreign.output;
  EXPECT_EQ(listing(dir / "foreign"), std::vector<std::string>{"notes.txt"});
  const fs::path file = write("file", "mine");
  EXPECT_EQ(runGnplab("run " + kFuzzyRl + " --out " + file.string() + " --steps 1100").status, 2);
  EXPECT_EQ(readFile(file), "mine");
  // An empty folder is fine; so is one gnplab wrote before.
  fs::create_directory(dir / "empty");
  ASSERT_EQ(runGnplab("run " + kFuzzyRl + " --out " + (dir / "empty").string() + " --steps 1100 --quiet").status, 0);
  ASSERT_EQ(runGnplab("run " + kFuzzyRl + " --out " + (dir / "empty").string() + " --steps 1100 --quiet").status, 0);
  if (!kWithPictures) return;  // render draws nothing
  // render never renames over something that is not a regular file (as root, /dev/full would go).
  const fs::path fifo = dir / "fifo.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Result r = runGnplab("render " + (dir / "empty" / "trace.csv").string() + " --out " + fifo.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("is not a regular file"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(Cli, SeedsAndCountsHaveOneRangeEverywhere) {
  const std::string sweep = "sweep " + kFuzzyRl + " --out " + (dir / "s").string() + " --steps 1100 ";
  EXPECT_EQ(runGnplab(sweep + "--first-seed 9223372036854775806 --seeds 3").status, 2);  // would pass 2^63 − 1
  EXPECT_EQ(runGnplab(sweep + "--first-seed 18446744073709551615 --seeds 1").status, 2);  // run.seed's limit too
  EXPECT_EQ(runGnplab(sweep + "--threads 100000 --seeds 1").status, 2);
  EXPECT_EQ(runGnplab(sweep + "--seeds 2147483647").status, 2);
  EXPECT_EQ(runGnplab("run " + kFuzzyRl + " --out " + (dir / "r").string() + " --seed 18446744073709551615").status, 2);
  EXPECT_EQ(runGnplab("run " + kFuzzyRl + " --out " + (dir / "r").string() + " --steps 1000000000000").status, 2);
  EXPECT_FALSE(fs::exists(dir / "s"));
  EXPECT_FALSE(fs::exists(dir / "r"));
}

TEST_F(Cli, ValidateWarnsWhenPicturesCannotBeDrawn) {
  GNPLAB_REQUIRE_PICTURES();
  const Result r = runGnplab("validate " + write("big.yaml", "version: 1\nrender: {px_per_cm: 100}\n").string());
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("big.yaml:2:21: warning: render.px_per_cm: the trace image would be"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ok, with warnings:"), std::string::npos) << r.output;
  const Result off = runGnplab("validate " + write("off.yaml", "version: 1\nrender: {px_per_cm: 100}\noutput: {trace_png: false}\n").string());
  EXPECT_EQ(off.output.find("warning"), std::string::npos) << off.output;
}
