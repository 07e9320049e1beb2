// End-to-end tests of the gnplab command: exit codes, outputs, and that invalid input writes nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fl/Headers.h>

#include "sim/trace.hpp"
#include "tests/support/cli_support.hpp"

namespace fs = std::filesystem;
using namespace gnplab::test;

namespace {

const std::string kScenarios = GNPLAB_SOURCE_DIR "/scenarios/";

}  // namespace

TEST_F(Cli, HelpDescribesEveryCommandAndOption) {
  const Result main = runGnplab("--help");
  EXPECT_EQ(main.status, 0);
  for (const char* word : {"run", "validate", "exit status"}) EXPECT_NE(main.output.find(word), std::string::npos);
  const Result run = runGnplab("run --help");
  EXPECT_EQ(run.status, 0);
  for (const char* word : {"--out", "--seed", "--backend", "--steps", "summary.json", "trace.csv"}) {
    EXPECT_NE(run.output.find(word), std::string::npos) << word;
  }
  EXPECT_EQ(runGnplab("").status, 2);
  EXPECT_EQ(runGnplab("frobnicate").status, 2);
}

TEST_F(Cli, DefaultScenarioClosesOnTheBallOnBothBackends) {
  for (const char* backend : {"kinematic", "box2d"}) {
    const fs::path out = dir / backend;
    const Result r = runGnplab("run " + kScenarios + "chase_baseline.yaml --out " + out.string() + " --backend " + backend);
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string summary = readFile(out / "summary.json");
    for (const char* key : {"\"scenario\": \"chase_baseline\"", "\"backend\": \"", "\"seed\": 1", "\"steps\": 600", "\"wall_time_s\"",
                            "\"mean_abs_ball_angle_deg\"", "\"desired_speed_fraction\"", "\"wall_close_steps\"",
                            "\"wall_collisions\"", "\"final_ball_distance_cm\"", "\"windows\""}) {
      EXPECT_NE(summary.find(key), std::string::npos) << key << " in " << summary;
    }
    EXPECT_NE(summary.find(std::string("\"backend\": \"") + backend + "\""), std::string::npos);
    std::ifstream csv(out / "trace.csv");
    const gnplab::Trace trace = gnplab::parseTraceCsv(csv, "trace.csv");
    ASSERT_EQ(trace.rows.size(), 601u);
    const auto distance = [](const gnplab::TraceRow& row) { return std::hypot(row.ballX - row.robotX, row.ballY - row.robotY); };
    EXPECT_GT(distance(trace.rows.front()), 80.0);
    EXPECT_LT(distance(trace.rows.back()), 20.0) << backend;
  }
}

TEST_F(Cli, SeedAndStepsOverridesAreRecorded) {
  const Result r = runGnplab("run " + kScenarios + "chase_baseline.yaml --out " + (dir / "o").string() + " --seed 42 --steps 10 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
  const std::string summary = readFile(dir / "o" / "summary.json");
  EXPECT_NE(summary.find("\"seed\": 42"), std::string::npos);
  EXPECT_NE(summary.find("\"steps\": 10"), std::string::npos);
}

TEST_F(Cli, InvalidScenarioExitsTwoAndWritesNothing) {
  const fs::path bad = write("bad.yaml", "version: 1\nrun:\n  stesp: 10\n");
  const fs::path out = dir / "out";
  const Result r = runGnplab("run " + bad.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.yaml:3:3: error: run.stesp: unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, FailedRunLeavesEarlierResultsIntact) {
  const fs::path out = dir / "out";
  ASSERT_EQ(runGnplab("run " + kScenarios + "chase_baseline.yaml --out " + out.string() + " --quiet").status, 0);
  const std::string before = readFile(out / "summary.json");
  const fs::path bad = write("bad.yaml", "version: 1\nstart: {robot: {x: -5}}\n");
  EXPECT_EQ(runGnplab("run " + bad.string() + " --out " + out.string()).status, 2);
  EXPECT_EQ(readFile(out / "summary.json"), before);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "left a temporary file";
  }
}

TEST_F(Cli, BadOptionsAreUsageErrors) {
  const std::string s = kScenarios + "chase_baseline.yaml";
  EXPECT_EQ(runGnplab("run " + s).status, 2);  // no --out
  EXPECT_EQ(runGnplab("run " + s + " --out x --backend ode").status, 2);
  const Result seed = runGnplab("run " + s + " --out x --seed -3");
  EXPECT_EQ(seed.status, 2);
  EXPECT_NE(seed.output.find("--seed: Value -3 not in range 0 to 9223372036854775807"), std::string::npos) << seed.output;
  EXPECT_EQ(runGnplab("run " + s + " --out x --wat").status, 2);
  EXPECT_NE(runGnplab("run " + s + " --out x --backend ode").output.find("--backend: ode not in {kinematic,box2d}"),
            std::string::npos);
  const Result threads = runGnplab("sweep " + s + " --out x --threads 100000");
  EXPECT_EQ(threads.status, 2);
  EXPECT_NE(threads.output.find("--threads: Value 100000 not in range"), std::string::npos) << threads.output;
  EXPECT_EQ(runGnplab("run " + s + " --out x --steps 0").status, 2);
  EXPECT_EQ(runGnplab("frobnicate").status, 2);
}

TEST_F(Cli, VersionAndPerCommandHelp) {
  const Result version = runGnplab("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("gnplab 0."), std::string::npos) << version.output;
  for (const char* command : {"run", "validate", "render", "sweep", "export-fll"}) {
    const Result help = runGnplab(std::string(command) + " --help");
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_NE(help.output.find("Usage: gnplab " + std::string(command)), std::string::npos) << help.output;
  }
  const Result main = runGnplab("--help");
  EXPECT_EQ(main.status, 0);
  for (const char* command : {"run", "validate", "render", "sweep", "export-fll"}) {
    EXPECT_NE(main.output.find(command), std::string::npos) << command;
  }
}

TEST_F(Cli, ValidateChecksEveryShippedScenario) {
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    const Result r = runGnplab("validate " + entry.path().string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("ok: "), std::string::npos);
  }
  const fs::path bad = write("bad.yaml", "version: 1\nfield: {width_cm: wide}\n");
  const Result r = runGnplab("validate " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.yaml:2:19: error: field.width_cm: expected a number"), std::string::npos) << r.output;
  EXPECT_EQ(runGnplab("validate /no/such/file.yaml").status, 2);
}

TEST_F(Cli, RunDrawsTheTraceAndTheWindowPlot) {
  GNPLAB_REQUIRE_PICTURES();
  const fs::path out = dir / "o";
  const Result r = runGnplab("run " + kScenarios + "chase_baseline.yaml --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const gnplab::Image trace = readPng(out / "trace.png");
  EXPECT_GT(trace.width, 880);  // the pitch at 4 px/cm plus margins
  EXPECT_GT(trace.height, 720);
  const gnplab::Image plot = readPng(out / "windows_ball_angle.png");
  EXPECT_EQ(plot.width, 800);
  EXPECT_EQ(plot.height, 480);
  EXPECT_GT(readPng(out / "windows_wall_close.png").width, 0);
  EXPECT_NE(readFile(out / "windows_wall_close.csv").find("series,x,y"), std::string::npos);
  const std::string csv = readFile(out / "windows_ball_angle.csv");
  EXPECT_EQ(csv.rfind("series,x,y\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 12);  // 600 steps in windows of 50
}

TEST_F(Cli, PicturesCanBeTurnedOff) {
  const fs::path s = write("s.yaml", "version: 1\nrun: {steps: 20}\nmetrics: {window_steps: 5}\noutput: {trace_png: false, window_plot: false}\n");
  ASSERT_EQ(runGnplab("run " + s.string() + " --out " + (dir / "o").string() + " --quiet").status, 0);
  EXPECT_TRUE(fs::exists(dir / "o" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "o" / "trace.png"));
  EXPECT_FALSE(fs::exists(dir / "o" / "windows_ball_angle.png"));
}

TEST_F(Cli, WhenPicturesFailTheNumbersAreStillWritten) {
  GNPLAB_REQUIRE_PICTURES();
  // 100 px/cm makes a 22 000 px wide image, beyond the off-screen renderer's limit.
  const fs::path s = write("s.yaml", "version: 1\nrun: {steps: 20}\nrender: {px_per_cm: 100}\n");
  const Result r = runGnplab("run " + s.string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot draw the pictures"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("16384"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "o" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "o" / "trace.csv"));
  EXPECT_FALSE(fs::exists(dir / "o" / "trace.png"));
}

TEST_F(Cli, RenderRedrawsSavedTracesIntoOneImage) {
  GNPLAB_REQUIRE_PICTURES();
  for (const char* backend : {"kinematic", "box2d"}) {
    ASSERT_EQ(runGnplab("run " + kScenarios + "chase_baseline.yaml --quiet --steps 100 --backend " + backend + " --out " +
                        (dir / backend).string()).status, 0);
  }
  const fs::path single = dir / "single.png";
  const Result one = runGnplab("render " + (dir / "kinematic" / "trace.csv").string() + " --out " + single.string());
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_EQ(readPng(single).width, readPng(dir / "kinematic" / "trace.png").width);
  const fs::path both = dir / "both.png";
  const Result two = runGnplab("render " + (dir / "kinematic" / "trace.csv").string() + " " +
                               (dir / "box2d" / "trace.csv").string() + " --out " + both.string() +
                               " --caption 'kinematic vs box2d' --px-per-cm 2");
  ASSERT_EQ(two.status, 0) << two.output;
  const gnplab::Image image = readPng(both);
  EXPECT_LT(image.width, 600);  // 440 px of pitch at 2 px/cm plus margins
  const fs::path early = dir / "early.png";
  const Result segment = runGnplab("render " + (dir / "kinematic" / "trace.csv").string() + " --from 0 --to 30 --width-px 500 --out " +
                                   early.string());
  ASSERT_EQ(segment.status, 0) << segment.output;
  EXPECT_EQ(readPng(early).width, 500);
  EXPECT_EQ(runGnplab("render " + (dir / "kinematic" / "trace.csv").string() + " --from 500 --to 900 --out x.png").status, 2);
  EXPECT_EQ(runGnplab("render --out x.png").status, 2);
  EXPECT_EQ(runGnplab("render /no/such.csv --out x.png").status, 2);
  const fs::path badCsv = write("bad.csv", "step,x\n");
  const Result bad = runGnplab("render " + badCsv.string() + " --out " + (dir / "x.png").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("bad.csv:1:1: error: expected the trace header"), std::string::npos) << bad.output;
}

TEST_F(Cli, ExportFllWritesFilesFuzzyliteLoads) {
  const Result r = runGnplab("export-fll " + kScenarios + "fig3_6_fuzzy_pursuit.yaml --out " + (dir / "fll").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"steering.fll", "speed.fll"}) {
    std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromFile((dir / "fll" / name).string()));
    std::string status;
    EXPECT_TRUE(engine->isReady(&status)) << name << ": " << status;
    EXPECT_EQ(engine->numberOfInputVariables(), 2u);
    EXPECT_EQ(engine->getRuleBlock(0)->numberOfRules(), 28u);
  }
  EXPECT_EQ(runGnplab("export-fll " + kScenarios + "chase_baseline.yaml --out " + (dir / "x").string()).status, 2);
}

namespace {

constexpr const char* kTaskScenario = R"(version: 2
name: four_walls
task:
  reward: ball_pursuit
  termination: [{rule: ball_reached}]
  environments:
    - {name: wall1, robot: {x: 110, y: 130, speed: 1.5, heading_deg: 180}, ball: {x: 110, y: 175}, steps: 200}
    - {name: wall2, robot: {x: 170, y: 90, speed: 1.5, heading_deg: 270}, ball: {x: 215, y: 90}, steps: 200}
    - {name: wall3, robot: {x: 110, y: 50, speed: 1.5, heading_deg: 180}, ball: {x: 110, y: 5}, steps: 200}
    - {name: wall4, robot: {x: 50, y: 90, speed: 1.5, heading_deg: 90}, ball: {x: 5, y: 90}, steps: 200}
  random_test_environments: {count: 3, seed: 4, steps: 300}
controller: {type: chase, speed: 1.5}
metrics: {window_steps: 50}
)";

}  // namespace

TEST_F(Cli, AVersion2TaskRunsItsEnvironmentsTerminatesAndMeasuresHeldOutTests) {
  const fs::path scenario = write("four.yaml", kTaskScenario);
  const fs::path out = dir / "out";
  const Result r = runGnplab("run " + scenario.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* file : {"trace_wall1.csv", "trace_wall4.csv", "test_trace_random1.csv", "test_trace_random3.csv",
                           "trace.png", "test_traces.png", "summary.json", "scenario.resolved.yaml", "windows.csv"}) {
    if (writesFile(file)) {
      EXPECT_TRUE(fs::exists(out / file)) << file;
    }
  }
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"test_metrics\""), std::string::npos);
  EXPECT_NE(summary.find("\"environment\": \"wall3\""), std::string::npos);
  // The chase robot reaches each ball: the rule ends the episode, well before 200 steps.
  EXPECT_NE(summary.find("\"terminated\": true"), std::string::npos) << summary;
  const std::string wall1 = readFile(out / "trace_wall1.csv");
  const long rows = std::count(wall1.begin(), wall1.end(), '\n');
  EXPECT_LT(rows, 100) << "terminated when the ball was reached";
  EXPECT_NE(readFile(out / "windows.csv").find("environment,start_step"), std::string::npos);
}

TEST_F(Cli, EachTestCanHaveItsOwnImageAndAllShareAContactSheet) {
  GNPLAB_REQUIRE_PICTURES();
  const fs::path out = dir / "o";
  const Result r = runGnplab("run " + write("t.yaml", std::string(kTaskScenario) + "output: {test_trace_images: true}\n").string() + " --out " +
                             out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const gnplab::Image one = readPng(out / "test_trace_random1.png");
  const gnplab::Image sheet = readPng(out / "test_traces_sheet.png");
  EXPECT_GT(one.width, 800);
  EXPECT_GT(sheet.width, 2 * one.width) << "the tests side by side";
}

TEST_F(Cli, TheResolvedScenarioRepeatsTheRunExactly) {
  for (const std::string& source : {kScenarios + "sec3_3_fuzzy_rl.yaml", write("four.yaml", kTaskScenario).string()}) {
    const fs::path first = dir / "first", again = dir / "again";
    ASSERT_EQ(runGnplab("run " + source + " --out " + first.string() + " --steps 1100 --seed 3 --backend box2d --quiet").status, 0);
    // Run the resolved file from elsewhere: every default, override and path is in it.
    ASSERT_EQ(runGnplab("run " + (first / "scenario.resolved.yaml").string() + " --out " + again.string() + " --quiet").status, 0);
    for (const auto& entry : fs::directory_iterator(first)) {
      if (entry.path().extension() != ".csv" && entry.path().filename() != "q_table.yaml") continue;
      EXPECT_EQ(readFile(entry.path()), readFile(again / entry.path().filename())) << entry.path().filename();
    }
    EXPECT_NE(readFile(first / "summary.json").find("\"gnplab_version\""), std::string::npos);
    if (fs::exists(first / "q_table.yaml")) {  // a learner: its coverage, as numbers and as a heat map
      EXPECT_NE(readFile(first / "q_table_visits.csv").find("state,name,visits,fraction\n0,NL,"), std::string::npos);
      if (kWithPictures) {
        EXPECT_GT(readPng(first / "q_table_visits.png").width, 0);
      }
    }
    fs::remove_all(first);
    fs::remove_all(again);
  }
}

TEST_F(Cli, CompareWritesTheReportAndPicturesAndRejectsABadTrace) {
  GNPLAB_REQUIRE_PICTURES();
  const fs::path out = dir / "compare";
  const Result r = runGnplab("compare " + kScenarios + "fig3_6_fuzzy_pursuit.yaml --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* file : {"compare.md", "compare.json", "compare.csv", "deviation.csv", "overlay_start.png", "deviation.png",
                           "deviation_ball.png"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_NE(readFile(out / "compare.md").find("| start | box2d |"), std::string::npos);
  const Result replay = runGnplab("compare " + kScenarios + "fig3_6_fuzzy_pursuit.yaml --replay " + (dir / "none.csv").string() +
                                  " --out " + (dir / "replay").string());
  EXPECT_EQ(replay.status, 2);
  EXPECT_NE(replay.output.find("none.csv"), std::string::npos) << replay.output;
  EXPECT_FALSE(fs::exists(dir / "replay"));
}

TEST_F(Cli, CalibrateReportsEveryCaseWithinToleranceAndDrawsThem) {
  GNPLAB_REQUIRE_PICTURES();
  const fs::path out = dir / "calibration";
  const Result r = runGnplab("calibrate --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string md = readFile(out / "calibration.md");
  for (const char* word : {"| straight |", "| accelerate |", "| turn_at_wall |", "| bounce |", "wheel_max_force_n x 2"}) {
    EXPECT_NE(md.find(word), std::string::npos) << word;
  }
  EXPECT_EQ(md.find("**no**"), std::string::npos);
  EXPECT_GT(readPng(out / "calibration_sheet.png").width, 1000);
}

TEST_F(Cli, BenchPrintsEveryFigureAndWritesThemAsJsonBesideABaseline) {
  // A stand-in for an older gnplab: it writes its figures where --out (its last argument) says.
  const fs::path baseline = write("old_gnplab.sh", R"(#!/bin/sh
for out; do :; done
cat > "$out" <<'END'
{"inner_loop": [{"loop": "reference", "ns_per_step": 60}, {"loop": "chase", "backend": "kinematic", "ns_per_step": 400}],
 "evaluation": [{"backend": "kinematic", "one_thread_s": 8, "two_threads_s": 4, "speed_up": 2}],
 "workload": [{"backend": "kinematic", "threads": 1, "generations": 1, "wall_time_s": 50},
              {"backend": "kinematic", "threads": 2, "generations": 1, "wall_time_s": 25}]}
END
)");
  fs::permissions(baseline, fs::perms::owner_all);
  const fs::path json = dir / "bench.json";
  const std::string options = "bench --backend kinematic --generations 1 --scenario " + kScenarios + "ch5_gnp_fuzzy_rl.yaml --out " + json.string();
  const Result r = runGnplab(options + " --baseline " + baseline.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* line : {"reference: hand-written kinematic step", "gnplab episode loop, chase controller, kinematic", "speed-up",
                           "the thesis workload: 1 generations", "side by side", "inner loop, chase, kinematic", "400.000 ns",
                           "workload, kinematic, 2 thread(s), 1 generations", "25.000 s"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << " in " << r.output;
  }
  const std::string text = readFile(json);
  for (const char* key : {"\"inner_loop\"", "\"evaluation\"", "\"workload\"", "\"world_steps\"", "\"speed_up\"", "\"side_by_side\""}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  const Result failing = runGnplab(options + " --baseline /bin/false");
  EXPECT_EQ(failing.status, 1) << failing.output;
  EXPECT_NE(failing.output.find("the baseline /bin/false failed (exit status 1)"), std::string::npos) << failing.output;
}
