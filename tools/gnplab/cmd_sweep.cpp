/// gnplab sweep SCENARIO.yaml... --out DIR
#include <iostream>
#include <optional>

#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/stop_signals.hpp"
#include "tools/experiment/sweep.hpp"
#include "tools/experiment/report/sweep_report.hpp"

namespace gnplab::cli {

void addSweepCommand(CLI::App& app, int& status) {
  struct Options {
    SweepConfig config;
    std::filesystem::path out;
    std::optional<std::string> backend;
    std::vector<std::string> scenarios;
    std::optional<std::string> testsFrom;
    ScenarioOverrides overrides;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("sweep", "many seeds (and backends) in parallel: mean and spread");
  cmd->add_option("scenarios", o->scenarios, "scenario files")->required();
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("--seeds", o->config.seeds, "seeds per scenario and backend (default 10)")->check(CLI::Range(1, 100'000));
  cmd->add_option("--first-seed", o->config.firstSeed, "the first seed (default 1)")->check(CLI::Range(std::uint64_t{0}, kMaxSeed));
  cmd->add_option("--backend", o->backend, "backends to run (default: each scenario's own)")
      ->check(CLI::IsMember({"kinematic", "box2d", "both"}));
  addScenarioOverrides(*cmd, o->overrides, kStepsOption);
  cmd->add_option("--threads", o->config.threads, "worker threads (default: all cores)")->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", o->quiet, "print nothing but errors");
  cmd->add_option("--tests-from", o->testsFrom,
                  "measure every scenario on this scenario file's held-out test environments (one suite for all)");
  cmd->add_flag("--transfer", o->config.transfer,
                "also run each run's held-out tests, with the controller as it ended the run, on the other backend");
  cmd->footer(R"(Runs every scenario for several seeds (and backends) in parallel and writes into DIR:
  sweep.csv      one row per run: scenario, backend, seed and every metric (also late_ and,
                 with held-out tests, test_)
  sweep.json     per scenario and backend: mean, sample standard deviation and count of each metric
  windows_ball_angle.png/.csv, windows_wall_close.png/.csv   the per-window mean |angle from
                 ball| and steps close to a wall, averaged over seeds
  fitness.png/.csv   for evolving scenarios: the top-3 fitness (mean of the three fittest) per generation,
                 averaged over seeds (sweep.csv/.json: best_fitness, top3_fitness at the end)
  transfer.md, transfer.csv   with --transfer: per scenario and backend trained on, the held-out
                 tests on both backends (mean and sd over seeds)
A scenario that evolves is evolved, and its chosen individual run, as gnplab run does.
Results are the same whatever the thread count: every run is a pure function of its
scenario, backend and seed.)");
  cmd->callback([o, &status] {
    if (o->backend) {
      o->config.backends = *o->backend == "both" ? std::vector<Backend>{Backend::Kinematic, Backend::Box2D}
                                                 : std::vector<Backend>{*parseBackend(*o->backend)};
    }
    if (o->config.seeds > 1 && o->config.firstSeed > kMaxSeed - static_cast<std::uint64_t>(o->config.seeds - 1)) {
      throw UsageError("sweep: --first-seed " + std::to_string(o->config.firstSeed) + " with --seeds " +
                       std::to_string(o->config.seeds) + " passes the largest seed, " + std::to_string(kMaxSeed));
    }
    std::vector<std::string> inputs = o->scenarios;
    if (o->testsFrom) inputs.push_back(*o->testsFrom);
    checkOutputPath(o->out, inputs);
    o->config.scenarios = loadSweepScenarios(o->scenarios, o->overrides.steps);  // all are checked before any runs
    if (o->testsFrom) o->config.testsFrom = loadScenario(*o->testsFrom, o->overrides);
    if (!o->quiet) o->config.onRunDone = sweepProgress("gnplab sweep");
    StopSignals stopSignals;  // before the staging folder exists: a stop from here on removes it (exit 128 + the signal)
    o->config.stopRequested = &StopSignals::requested;
    SweepResult result;
    const FolderOutputs outputs = writeIntoFolder(
        o->out,
        [&](const std::filesystem::path& staging) {
          result = runSweep(o->config);
          return writeSweepOutputs(result, staging);
        },
        [&](const std::filesystem::path& staging) { return writeSweepPictures(result, staging); }, &StopSignals::requested);
    status = picturesStatus(outputs, o->out, o->quiet);
    if (!o->quiet) {
      std::cout << sweepTable(result);
      for (const auto& path : outputs.written) std::cout << path.string() << '\n';
    }
  });
}

}  // namespace gnplab::cli
