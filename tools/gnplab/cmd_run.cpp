/// gnplab run SCENARIO.yaml --out DIR
#include <cstdio>
#include <iostream>
#include <optional>

#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/pictures.hpp"
#include "tools/gnplab/run_scenario.hpp"
#include "tools/scenario/output_folder.hpp"

namespace gnplab::cli {

namespace {

struct RunOptions {
  std::string scenario;
  std::filesystem::path out;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> backend;
  std::optional<long> steps;
  bool quiet = false;
};

int run(const RunOptions& o) {
  ScenarioOverrides overrides;
  overrides.seed = o.seed;
  overrides.steps = o.steps;
  if (o.backend) overrides.backend = parseBackend(*o.backend);
  const Scenario scenario = loadScenario(o.scenario, overrides);  // nothing is written before this succeeds
  if (!o.quiet) {
    for (const std::string& w : scenario.warnings) std::cerr << w << '\n';
    std::cerr << "gnplab: running " << scenario.name << " (" << backendName(scenario.world.backend) << ", "
              << scenario.controller.type << ", " << scenario.task.environments.size() << " environment(s), "
              << totalSteps(scenario.task) << " steps, " << scenario.task.testEnvironments.size() << " test(s), seed "
              << scenario.seed << ")\n";
  }
  OutputFolder folder(o.out);  // refuses a folder it may not replace before anything runs
  RunRecording recording;
  recording.keepTraces = scenario.output.tracePng;
  if (scenario.output.traceCsv) recording.traceFolder = folder.staging();
  const RunResult result = runScenario(scenario, recording);
  auto written = writeRunOutputs(scenario, result, folder.staging());
  const int status =
      drawPicturesAfterNumbers([&] { return writeRunPictures(scenario, result, folder.staging()); }, o.out, written);
  written = folder.commit(written);
  if (!o.quiet) {
    const MetricValues m = result.meanTotal(false);
    std::fprintf(stderr, "gnplab: %ld steps in %.3f s (%.0f steps/s):", result.steps(), result.wallTimeS,
                 result.wallTimeS > 0 ? static_cast<double>(result.steps()) / result.wallTimeS : 0.0);
    for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) {
      std::fprintf(stderr, "%s %s %.4g", i ? "," : "", std::string(kSpanMetrics[i].name).c_str(), m[i]);
    }
    std::fprintf(stderr, "\n");
    for (const auto& path : written) std::cout << path.string() << '\n';
  }
  return status;
}

}  // namespace

void addRunCommand(CLI::App& app, int& status) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run a scenario and write its numbers and pictures into DIR");
  cmd->add_option("scenario", options->scenario, "the scenario file")->required();
  cmd->add_option("--out", options->out, "output folder (created if needed)")->required();
  cmd->add_option("--seed", options->seed, "override run.seed");
  cmd->add_option("--backend", options->backend, "override world.backend")->check(CLI::IsMember({"kinematic", "box2d"}));
  cmd->add_option("--steps", options->steps, "override run.steps and every environment's steps")
      ->check(CLI::Range(1L, kMaxSteps));
  cmd->add_flag("--quiet", options->quiet, "print nothing but errors");
  cmd->footer(R"(Runs the scenario's environments in order (learning carries over), then its held-out test
environments (measured, never learned from), and writes into DIR:
  summary.json            scenario, backend, seed, steps, wall time; metrics of the training
                          episodes (mean), of the late span and of the tests; every episode
  scenario.resolved.yaml  the scenario with every default filled in: gnplab run it to repeat
  trace.csv               one row per step (trace_ENV.csv / test_trace_ENV.csv for several)
  trace.png               the traces on the pitch (test_traces.png for the tests)
  windows.csv             per-window metrics, when metrics.window_steps > 0
  windows_ball_angle.png/.csv   plot of mean |angle from ball| per window, and its data
  q_table.yaml            the learned table, when the controller learns
DIR is replaced as a whole: the outputs are written into a staging folder beside it and swapped
into place at the end, so DIR holds one run's complete outputs, never a mixture, and a failed
or interrupted run leaves the earlier outputs as they were. DIR must be new, empty, or an
earlier gnplab output folder. If the pictures cannot be drawn, the numeric outputs are still
written, the error is reported and the exit status is 1.)");
  cmd->callback([options, &status] { status = run(*options); });
}

}  // namespace gnplab::cli
