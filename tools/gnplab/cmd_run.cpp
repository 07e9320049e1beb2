/// gnplab run SCENARIO.yaml --out DIR
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/pictures.hpp"
#include "tools/gnplab/evolution_run.hpp"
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
  std::optional<int> threads;
  bool quiet = false;
};

/// Lines appended to a file, each with one write(2): a reader never sees a torn line.
class LineLog {
 public:
  explicit LineLog(const std::filesystem::path& path) : m_path(path), m_fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0644)) {
    if (m_fd < 0) throw std::runtime_error(path.string() + ": cannot create: " + std::strerror(errno));
  }
  ~LineLog() { ::close(m_fd); }
  LineLog(const LineLog&) = delete;
  LineLog& operator=(const LineLog&) = delete;
  void append(std::string_view line) {
    if (::write(m_fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
      throw std::runtime_error(m_path.string() + ": cannot write: " + std::strerror(errno));
    }
  }

 private:
  std::filesystem::path m_path;
  int m_fd;
};

int evolve(const Scenario& scenario, OutputFolder& folder, const RunRecording& recording, bool quiet) {
  const EvolutionSettings& e = *scenario.evolution;
  const int generations = e.generation.generations;
  if (!quiet) {
    std::cerr << "gnplab: evolving " << scenario.name << " (" << backendName(scenario.world.backend) << ", "
              << scenario.controller.gnp->library->size() << " nodes, population " << e.generation.populationSize() << ", "
              << generations << " generations, " << scenario.task.environments.size() << " environment(s), seed " << scenario.seed
              << "); generations.csv grows in " << folder.staging().string() << '\n';
  }
  LineLog log(folder.staging() / "generations.csv");
  log.append(std::string(kGenerationsCsvHeader) + "\n");
  const bool terminal = !quiet && ::isatty(2);
  double elapsed = 0.0;
  const EvolutionResult result = runEvolution(scenario, recording, [&](const evolution::GenerationStats& g) {
    log.append(generationCsvLine(g));
    elapsed += g.wallTimeS;
    if (quiet) return;
    const double rate = elapsed > 0 ? g.generation / elapsed : 0.0;
    std::fprintf(stderr, "%sgnplab: generation %d/%d  best %.2f  mean %.2f  (%.1f gen/s, ETA %.0f s)%s", terminal ? "\r" : "",
                 g.generation, generations, g.best, g.mean, rate, rate > 0 ? (generations - g.generation) / rate : 0.0,
                 terminal ? "   " : "\n");
  });
  if (terminal) std::fprintf(stderr, "\n");
  auto written = writeEvolutionOutputs(scenario, result, folder.staging());
  written.push_back(folder.staging() / "generations.csv");
  const int status = drawPicturesAfterNumbers([&] { return writeEvolutionPictures(scenario, result, folder.staging()); },
                                              folder.target(), written);
  written = folder.commit(written);
  if (!quiet) {
    const TestedIndividual& c = result.tested.front();
    std::fprintf(stderr, "gnplab: %d generations in %.2f s (%.1f gen/s, %ld world steps, %d threads); chosen: individual %zu "
                 "(fitness rank %d of the %zu re-tested) with test |angle| %.1f deg, desired speed %.2f\n",
                 generations, result.evolutionWallTimeS, generations / std::max(result.evolutionWallTimeS, 1e-9), result.worldSteps,
                 result.threads, c.index, c.fitnessRank, result.tested.size(), c.test[kBallAngleMetric], c.test[kDesiredSpeedMetric]);
    for (const auto& path : written) std::cout << path.string() << '\n';
  }
  return status;
}

int run(const RunOptions& o) {
  ScenarioOverrides overrides;
  overrides.seed = o.seed;
  overrides.steps = o.steps;
  overrides.threads = o.threads;
  if (o.backend) overrides.backend = parseBackend(*o.backend);
  const Scenario scenario = loadScenario(o.scenario, overrides);  // nothing is written before this succeeds
  if (!o.quiet) {
    for (const std::string& w : scenario.warnings) std::cerr << w << '\n';
  }
  OutputFolder folder(o.out);  // refuses a folder it may not replace before anything runs
  RunRecording recording;
  recording.keepTraces = scenario.output.tracePng;
  if (scenario.output.traceCsv) recording.traceFolder = folder.staging();
  if (scenario.evolution) return evolve(scenario, folder, recording, o.quiet);
  if (!o.quiet) {
    std::cerr << "gnplab: running " << scenario.name << " (" << backendName(scenario.world.backend) << ", "
              << scenario.controller.type << ", " << scenario.task.environments.size() << " environment(s), "
              << totalSteps(scenario.task) << " steps, " << scenario.task.testEnvironments.size() << " test(s), seed "
              << scenario.seed << ")\n";
  }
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
  cmd->add_option("--threads", options->threads, "override evolution.threads (results do not depend on it)")->check(CLI::Range(1, 256));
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
A scenario with an `evolution` section evolves its GNP controller and writes generations.csv,
fitness.png/.csv, tested_individuals.csv (the fittest re-tested on the held-out tests, the
chosen one named), individual.yaml/.dot/.png, and the chosen individual's traces with node
logs (nodes*.csv: the node in charge at each step).
DIR is replaced as a whole: the outputs are written into a staging folder beside it and swapped
into place at the end, so DIR holds one run's complete outputs, never a mixture, and a failed
or interrupted run leaves the earlier outputs as they were. DIR must be new, empty, or an
earlier gnplab output folder. If the pictures cannot be drawn, the numeric outputs are still
written, the error is reported and the exit status is 1.)");
  cmd->callback([options, &status] { status = run(*options); });
}

}  // namespace gnplab::cli
