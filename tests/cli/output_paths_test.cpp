// Where a command writes: never over one of its inputs, never an empty path, and every output
// folder (export-fll's too) by the same rules: new, empty, or an earlier gnplab output.
#include <gtest/gtest.h>

#include "tests/support/cli_support.hpp"

using namespace gnplab::test;

namespace {

const std::string kScenarios = GNPLAB_SOURCE_DIR "/scenarios/";
const std::string kTrace = GNPLAB_SOURCE_DIR "/tests/corpus/fuzz/trace_csv/near_wall1_first_40_steps.csv";

}  // namespace

TEST_F(Cli, AnOutputThatIsOneOfTheInputsIsRefusedByAnyNameAndTheInputKept) {
  const fs::path trace = dir / "t.csv";
  fs::copy_file(kTrace, trace);
  const fs::path scenario = dir / "s.yaml";
  fs::copy_file(kScenarios + "chase_baseline.yaml", scenario);
  fs::create_symlink(trace, dir / "link.csv");
  const std::string before = readFile(trace), scenarioBefore = readFile(scenario);
  const std::string other = (dir / "other.png").string();
  for (const std::string& args : {"render " + trace.string() + " --out " + trace.string(),
                                  "render " + trace.string() + " --out " + (dir / "link.csv").string(),
                                  "render " + trace.string() + " --out " + (dir / ".." / dir.filename() / "t.csv").string(),
                                  "render " + trace.string() + " --scenario " + scenario.string() + " --out " + scenario.string(),
                                  "bench --scenario " + scenario.string() + " --out " + scenario.string(),
                                  "compare " + scenario.string() + " --replay " + trace.string() + " --out " + trace.string(),
                                  "export-fll " + scenario.string() + " --out " + scenario.string()}) {
    const Result r = runGnplab(args, 60);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("is one of the command's inputs"), std::string::npos) << args << "\n" << r.output;
  }
  EXPECT_EQ(readFile(trace), before);
  EXPECT_EQ(readFile(scenario), scenarioBefore);
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  // Another path is written as before (by a gnplab that draws).
  EXPECT_EQ(runGnplab("render " + trace.string() + " --out " + other).status, kWithPictures ? 0 : 1);
}

TEST_F(Cli, AnEmptyOutIsAClearUsageErrorForEveryCommand) {
  const std::string s = kScenarios + "fig3_6_fuzzy_pursuit.yaml";
  for (const std::string& args : {"run " + s + " --out ''", "render " + kTrace + " --out ''", "sweep " + s + " --out ''",
                                  "compare " + s + " --out ''", std::string("calibrate --out ''"),
                                  "compare-methods " + kScenarios + "suites/thesis_methods.yaml --out ''",
                                  "export-fll " + s + " --out ''", std::string("bench --out ''")}) {
    const Result r = runGnplab(args, 60);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find("filesystem error"), std::string::npos) << args << "\n" << r.output;
    EXPECT_TRUE(r.output.find("is empty") != std::string::npos || r.output.find("is required") != std::string::npos)
        << args << "\n" << r.output;
  }
}

TEST_F(Cli, ExportFllFollowsTheOutputFolderRulesOfRun) {
  const std::string s = kScenarios + "fig3_6_fuzzy_pursuit.yaml";
  const fs::path foreign = dir / "foreign";
  fs::create_directories(foreign);
  std::ofstream(foreign / "steering.fll") << "mine\n";
  const Result refused = runGnplab("export-fll " + s + " --out " + foreign.string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("holds files gnplab did not write"), std::string::npos) << refused.output;
  EXPECT_EQ(readFile(foreign / "steering.fll"), "mine\n");
  // A new folder, then again into the folder it wrote: replaced as a whole.
  const fs::path out = dir / "fll";
  ASSERT_EQ(runGnplab("export-fll " + s + " --out " + out.string()).status, 0);
  ASSERT_TRUE(fs::exists(out / "steering.fll"));
  const std::string first = readFile(out / "steering.fll");
  std::ofstream(out / "stale.txt") << "left by hand\n";
  ASSERT_EQ(runGnplab("export-fll " + s + " --out " + out.string()).status, 0);
  EXPECT_EQ(readFile(out / "steering.fll"), first);
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
}

// bench's default scenario is the shipped one, found from the executable wherever bench is
// started (it was relative to the current folder, so bench failed outside the repository). Shown
// without running the benchmark: from another folder, an --out that is the shipped scenario is
// refused as one of bench's inputs, by its absolute path.
TEST_F(Cli, BenchFindsItsShippedDefaultScenarioFromAnyFolder) {
  const std::string shipped = fs::weakly_canonical(kScenarios + "ch5_gnp_fuzzy_rl.yaml").string();
  const std::string command = "cd " + dir.string() + " && " + GNPLAB_EXE + " bench --out " + shipped + " 2>&1";
  std::FILE* p = popen(command.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) output.append(buffer, n);
  const int status = pclose(p);
  EXPECT_EQ(WEXITSTATUS(status), 2) << output;
  EXPECT_NE(output.find("is one of the command's inputs (" + shipped + ")"), std::string::npos) << output;
}

// validate names the trace image's size as the run draws it (its caption line included: it said
// 16502 x 13530 where the run said 16502 x 13554), and warns of the cost of a very large one.
TEST_F(Cli, ValidateNamesTheTraceImageSizeTheRunDrawsAndWarnsOfALargeOnesCost) {
  GNPLAB_REQUIRE_PICTURES();
  const auto size = [](const std::string& text) {
    const std::size_t px = text.find(" px");
    const std::size_t start = text.rfind("be ", px);
    return px == std::string::npos || start == std::string::npos ? std::string() : text.substr(start + 3, px - start - 3);
  };
  const fs::path beyond = write("beyond.yaml", "version: 2\nrender: {px_per_cm: 75}\n");
  const Result validate = runGnplab("validate " + beyond.string());
  const Result run = runGnplab("run " + beyond.string() + " --out " + (dir / "o").string() + " --steps 10 --quiet");
  EXPECT_EQ(run.status, 1) << run.output;
  ASSERT_FALSE(size(validate.output).empty()) << validate.output;
  EXPECT_NE(run.output.find(size(validate.output) + " px"), std::string::npos) << validate.output << "\n" << run.output;
  const fs::path large = write("large.yaml", "version: 2\nrender: {px_per_cm: 40}\n");
  const Result costly = runGnplab("validate " + large.string());
  EXPECT_EQ(costly.status, 0) << costly.output;
  EXPECT_NE(costly.output.find("warning: render: trace.png is 8969 x 7378 px: drawing it takes about 0.8 GB of memory and 5 s"),
            std::string::npos)
      << costly.output;
}
