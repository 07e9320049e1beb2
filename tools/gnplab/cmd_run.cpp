/// gnplab run SCENARIO.yaml --out DIR, gnplab run --resume DIR
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/pictures.hpp"
#include "tools/gnplab/evolution_run.hpp"
#include "tools/gnplab/run_scenario.hpp"
#include "tools/gnplab/stop_signals.hpp"
#include "tools/gnplab/training_checkpoint.hpp"
#include "tools/scenario/checkpoint_file.hpp"
#include "tools/scenario/output_folder.hpp"

namespace gnplab::cli {

namespace {

constexpr int kDefaultCheckpointEvery = 5;  ///< [ours] generations between checkpoints: results never depend on it
constexpr long kDefaultCheckpointSteps = 100'000;  ///< [ours] training steps between checkpoints (about 0.3 s of kinematic training)

struct RunOptions {
  std::string scenario;
  std::filesystem::path out;
  std::filesystem::path resume;  ///< the output folder of an interrupted run to go on with
  int checkpointEvery = kDefaultCheckpointEvery;
  long checkpointSteps = kDefaultCheckpointSteps;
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

/// The exit status of a run stopped by a signal: 128 + its number, as the shell reports one.
int interruptedStatus() { return 128 + StopSignals::signal(); }

int evolve(const Scenario& scenario, OutputFolder& folder, const RunRecording& recording, const RunOptions& o,
           const Checkpoint* resumeFrom) {
  const bool quiet = o.quiet;
  const EvolutionSettings& e = *scenario.evolution;
  const int generations = e.generation.generations;
  const std::filesystem::path checkpoint = checkpointPathFor(folder.target());
  if (!quiet) {
    std::cerr << "gnplab: evolving " << scenario.name << " (" << backendName(scenario.world.backend) << ", "
              << scenario.controller.gnp->library->size() << " nodes, population " << e.generation.populationSize() << ", "
              << generations << " generations, " << scenario.task.environments.size() << " environment(s), seed " << scenario.seed
              << "); generations.csv grows in " << folder.staging().string() << '\n';
    if (resumeFrom) {
      std::cerr << "gnplab: resuming after generation " << resumeFrom->state.generation << " from " << checkpoint.string() << '\n';
    }
  }
  LineLog log(folder.staging() / "generations.csv");
  log.append(std::string(kGenerationsCsvHeader) + "\n");
  if (resumeFrom) {
    for (const evolution::GenerationStats& g : resumeFrom->generations) log.append(generationCsvLine(g));
  }
  const bool terminal = !quiet && ::isatty(2);
  // Into a log (not a terminal) a line per 10 % of the generations or per 10 s, whichever comes
  // first, and the last: a log of the main job had 200 progress lines.
  int loggedTenth = -1;
  auto loggedAt = std::chrono::steady_clock::now();
  const auto logDue = [&](int generation) {
    const int tenth = generation * 10 / generations;
    const auto now = std::chrono::steady_clock::now();
    if (tenth == loggedTenth && now - loggedAt < std::chrono::seconds(10) && generation != generations) return false;
    loggedTenth = tenth;
    loggedAt = now;
    return true;
  };
  double elapsed = resumeFrom ? resumeFrom->wallTimeS : 0.0;
  EvolutionControl control;
  control.resumeFrom = resumeFrom;
  control.checkpointEvery = o.checkpointEvery;
  EvolutionCheckpointWriter checkpoints(folder.target());
  control.writeCheckpoint = [&](const Checkpoint& c) { checkpoints.write(c); };
  control.stopRequested = &StopSignals::requested;
  const EvolutionResult result = runEvolution(
      scenario, recording,
      [&](const evolution::GenerationStats& g) {
        log.append(generationCsvLine(g));
        elapsed += g.wallTimeS;
        if (quiet) return;
        if (g.skipped == 0 && !terminal && !logDue(g.generation)) return;
        const double rate = elapsed > 0 ? g.generation / elapsed : 0.0;
        std::fprintf(stderr, "%sgnplab: generation %d/%d  best %.2f  mean %.2f  (%.1f gen/s, ETA %.0f s)%s", terminal ? "\r" : "",
                     g.generation, generations, g.best, g.mean, rate, rate > 0 ? (generations - g.generation) / rate : 0.0,
                     terminal ? "   " : "\n");
        if (g.skipped > 0) {
          std::fprintf(stderr, "%sgnplab: generation %d: %ld evaluation(s) skipped by the physics guard (see summary.json)\n",
                       terminal ? "\n" : "", g.generation, g.skipped);
        }
      },
      control);
  if (terminal) std::fprintf(stderr, "\n");
  if (!quiet) {
    for (std::size_t i = 0; i < std::min<std::size_t>(result.faults.size(), 3); ++i) {
      const evolution::EvaluationFault& f = result.faults[i];
      std::fprintf(stderr, "gnplab: skipped generation %llu, %s %zu: %s\n", static_cast<unsigned long long>(f.generation),
                   f.hillClimbing ? "hill-climbing candidate" : "individual", f.index, f.message.c_str());
    }
  }
  auto written = writeEvolutionOutputs(scenario, result, folder.staging());
  written.push_back(folder.staging() / "generations.csv");
  const int status = drawPicturesAfterNumbers([&] { return writeEvolutionPictures(scenario, result, folder.staging()); },
                                              folder.target(), written);
  if (!result.interrupted && StopSignals::requested()) throw RunStopped("while the pictures were drawn");
  written = folder.commit(written);
  if (result.interrupted) {
    if (result.generations.size() == static_cast<std::size_t>(generations)) {  // asked during the last generation
      removeCheckpoint(folder.target(), true);
      std::fprintf(stderr, "gnplab: interrupted by %s in the last generation: %s holds the complete run\n",
                   StopSignals::signalName(StopSignals::signal()), folder.target().c_str());
      return interruptedStatus();
    }
    std::fprintf(stderr, "gnplab: interrupted by %s after generation %zu of %d: %s holds what was done; go on with: gnplab run "
                 "--resume %s\n", StopSignals::signalName(StopSignals::signal()), result.generations.size(), generations,
                 folder.target().c_str(), folder.target().c_str());
    return interruptedStatus();
  }
  removeCheckpoint(folder.target(), true);  // the run is complete: nothing to resume
  if (!quiet) {
    const TestedIndividual& c = result.tested.front();
    std::fprintf(stderr, "gnplab: %d generations in %.2f s (%.1f gen/s, %ld world steps, %d threads); chosen: individual %zu "
                 "(fitness rank %d of the %zu re-tested) with test |angle| %.1f deg, desired speed %.2f\n",
                 generations, result.evolutionWallTimeS, generations / std::max(result.evolutionWallTimeS, 1e-9), result.worldSteps,
                 result.threads, c.index, c.fitnessRank, result.tested.size(), c.test[kBallAngleMetric], c.test[kDesiredSpeedMetric]);
    if (!result.faults.empty()) std::fprintf(stderr, "gnplab: %zu evaluation(s) skipped by the physics guard\n", result.faults.size());
    for (const auto& path : written) std::cout << path.string() << '\n';
  }
  return status;
}

int train(const Scenario& scenario, OutputFolder& folder, const RunRecording& recording, const RunOptions& o, Checkpoint* resumeFrom) {
  TrainingCheckpointFiles files(scenario, folder.target(), folder.staging());
  TrainingControl control;
  control.checkpointSteps = o.checkpointSteps;
  control.writeCheckpoint = [&](const TrainingProgress& p, std::span<const EpisodeResult> episodes, double wallTimeS) {
    files.write(p, episodes, wallTimeS);
  };
  if (resumeFrom) {
    files.restore(*resumeFrom);
    control.resumeFrom = resumeFrom;
  }
  if (!o.quiet) {
    std::cerr << "gnplab: running " << scenario.name << " (" << backendName(scenario.world.backend) << ", "
              << scenario.controller.type << ", " << scenario.task.environments.size() << " environment(s), "
              << totalSteps(scenario.task) << " steps, " << scenario.task.testEnvironments.size() << " test(s), seed "
              << scenario.seed << ")\n";
    if (resumeFrom) {
      std::cerr << "gnplab: resuming after training episode " << resumeFrom->training->episodes.size() << " from "
                << checkpointPathFor(folder.target()).string() << '\n';
    }
  }
  const RunResult result = runScenario(scenario, recording, control);
  auto written = writeRunOutputs(scenario, result, folder.staging());
  const int status =
      drawPicturesAfterNumbers([&] { return writeRunPictures(scenario, result, folder.staging()); }, folder.target(), written);
  if (!result.interrupted && StopSignals::requested()) throw RunStopped("while the pictures were drawn");
  written = folder.commit(written);
  if (result.interrupted) {
    std::fprintf(stderr, "gnplab: interrupted by %s after %ld training step(s) in %zu episode(s): %s holds them and the tests "
                 "(summary.json: \"interrupted\": true); go on with: gnplab run --resume %s\n", StopSignals::signalName(StopSignals::signal()),
                 result.trainingSteps(), result.episodes.size() - scenario.task.testEnvironments.size(), folder.target().c_str(),
                 folder.target().c_str());
    return interruptedStatus();
  }
  removeCheckpoint(folder.target(), true);  // the run is complete: nothing to resume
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

/// The scenario of `gnplab run --resume DIR`: the checkpoint's `s` (as readCheckpoint read and
/// checked it), checked against SCENARIO when that is given too.
Scenario resumedScenario(const RunOptions& o, const Checkpoint& c, Scenario s, const std::string& checkpointPath,
                         const ScenarioOverrides& overrides) {
  if (overrides.seed || overrides.backend || overrides.steps) {
    throw UsageError("--seed, --backend and --steps cannot change a run being resumed (" + checkpointPath + ")");
  }
  if (overrides.threads && s.evolution) s.evolution->threads = *overrides.threads;  // as loadScenario applies it
  if (!o.scenario.empty()) {
    // Compared as resolved under one name (the name does not change a result).
    const Scenario given = loadScenario(o.scenario, {});
    if (parseScenario(given.resolvedYaml, o.scenario).resolvedYaml != parseScenario(c.scenarioYaml, o.scenario).resolvedYaml) {
      throw ConfigError(o.scenario + ": error: this is not the scenario the run in " + o.resume.string() +
                        " was started with (" + c.scenarioSource + " as it was then); resume without naming a scenario, "
                        "or start a new run into another folder");
    }
  }
  s.sourcePath = c.scenarioSource;
  s.resolvedYaml = c.scenarioYaml;  // the outputs are those of the run that was started
  return s;
}

int run(const RunOptions& o) {
  ScenarioOverrides overrides;
  overrides.seed = o.seed;
  overrides.steps = o.steps;
  overrides.threads = o.threads;
  if (o.backend) overrides.backend = parseBackend(*o.backend);
  // Nothing is written before the scenario (or the checkpoint) has been read and checked.
  std::optional<Checkpoint> checkpoint;
  Scenario checkpointScenario;  // the checkpoint's own, as it was read and checked
  const std::filesystem::path out = o.out.empty() ? o.resume : o.out;
  const std::string checkpointPath = o.resume.empty() ? std::string() : checkpointPathFor(o.resume).string();
  if (o.resume.empty() && o.scenario.empty()) throw UsageError("name a scenario file, or --resume DIR to go on with an interrupted run");
  if (out.empty()) throw UsageError("--out DIR is required");
  // One run at a time into DIR: a second run waits, so it never removes or resumes the first
  // one's checkpoint while that one writes it. A resume takes DIR before it reads the checkpoint;
  // a new run once its scenario has been read (nothing is written for a scenario refused).
  std::optional<FolderLock> lock;
  const auto takeFolder = [&] {
    lock.emplace(out, [&](long pid) {
      if (!o.quiet) {
        std::cerr << "gnplab: waiting for the gnplab run" << (pid > 0 ? " (PID " + std::to_string(pid) + ")" : std::string())
                  << " writing into " << out.string() << " to finish\n";
      }
    });
  };
  if (!o.resume.empty()) {
    takeFolder();
    if (!std::filesystem::exists(checkpointPath)) {
      throw ConfigError(checkpointPath + ": error: no checkpoint to resume from (a run into " + o.resume.string() +
                        " that was interrupted leaves one; a completed run removes it)");
    }
    checkpoint = readCheckpoint(checkpointPath, &checkpointScenario);
    if (!o.out.empty() && checkpointPathFor(o.out).string() != checkpointPath) {
      throw UsageError("--out must be the folder being resumed (" + o.resume.string() + ") or left out");
    }
  }
  if (!o.scenario.empty()) checkOutputPath(out, {o.scenario});
  const Scenario scenario = checkpoint ? resumedScenario(o, *checkpoint, std::move(checkpointScenario), checkpointPath, overrides)
                                       : loadScenario(o.scenario, overrides);
  if (!lock) takeFolder();
  if (!o.quiet) {
    for (const std::string& w : scenario.warnings) std::cerr << w << '\n';
  }
  StopSignals stopSignals;  // before the staging folder exists: a stop from here on removes it (exit 128 + the signal)
  OutputFolder folder(out);  // refuses a folder it may not replace before anything runs
  RunRecording recording;
  recording.keepTraces = scenario.output.tracePng;
  recording.onlyDrawnTraces = true;
  if (scenario.output.traceCsv) recording.traceFolder = folder.staging();
  recording.stopRequested = &StopSignals::requested;
  if (const std::filesystem::path old = checkpointPathFor(folder.target()); !checkpoint) {
    if (!o.quiet && std::filesystem::exists(old)) {
      std::cerr << "gnplab: warning: " << old.string() << " of an interrupted run is replaced by this new run (gnplab run --resume "
                << folder.target().string() << " goes on with an interrupted one)\n";
    }
    removeCheckpoint(folder.target());
  }
  try {
    if (scenario.evolution) return evolve(scenario, folder, recording, o, checkpoint ? &*checkpoint : nullptr);
    return train(scenario, folder, recording, o, checkpoint ? &*checkpoint : nullptr);
  } catch (const RunStopped& e) {
    // Stopped while finishing: nothing is committed, so DIR keeps the earlier outputs.
    const bool resumable = std::filesystem::exists(checkpointPathFor(folder.target()));
    std::fprintf(stderr, "gnplab: interrupted by %s %s: %s was left as it was; %s\n", StopSignals::signalName(StopSignals::signal()),
                 e.what(), folder.target().c_str(),
                 resumable ? ("go on with: gnplab run --resume " + folder.target().string() + " (it runs what was stopped again)").c_str()
                           : "the run had finished its work but not its outputs: run it again for them");
    return interruptedStatus();
  }
}

}  // namespace

void addRunCommand(CLI::App& app, int& status) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run a scenario and write its numbers and pictures into DIR");
  cmd->add_option("scenario", options->scenario, "the scenario file (optional with --resume)");
  cmd->add_option("--out", options->out, "output folder (created if needed); with --resume, the folder resumed");
  cmd->add_option("--resume", options->resume,
                  "go on with the interrupted run whose output folder is DIR, from its checkpoint DIR.checkpoint.yaml")
      ->type_name("DIR");
  cmd->add_option("--checkpoint-every", options->checkpointEvery,
                  "an evolution writes DIR.checkpoint.yaml after every N generations (0: only when stopped; results do not "
                  "depend on it)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--checkpoint-steps", options->checkpointSteps,
                  "a training run writes DIR.checkpoint.yaml after the first episode that ends past every N training steps "
                  "(0: only when stopped; results do not depend on it)")
      ->check(CLI::Range(0L, kMaxSteps))
      ->capture_default_str();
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
written, the error is reported and the exit status is 1.
An evolution writes a checkpoint, DIR.checkpoint.yaml, every --checkpoint-every generations; a
training run writes one between episodes, every --checkpoint-steps training steps, and keeps
its episodes' traces in DIR.checkpoint.files/ (atomically: a killed run leaves the previous
checkpoint whole). SIGINT or SIGTERM stops a run cleanly after the current generation (a
training run within its episode): it writes the checkpoint and DIR with what was done
(summary.json says "interrupted": true) and exits with 128 + the signal number; a second
signal ends it at once. `gnplab run --resume DIR` goes on from the checkpoint and
ends exactly as the uninterrupted run would have (all but the wall times); a completed run
removes its checkpoint.)");
  cmd->callback([options, &status] { status = run(*options); });
}

}  // namespace gnplab::cli
