/// gnplab run SCENARIO.yaml --out DIR, gnplab run --resume DIR: the options, the progress
/// printed, the exit status. The run itself is the experiment library's runIntoFolder.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "tools/experiment/run_folder.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/stop_signals.hpp"

namespace gnplab::cli {

namespace {

struct RunOptions {
  std::string scenario;
  std::filesystem::path out;
  std::filesystem::path resume;  ///< the output folder of an interrupted run to go on with
  FolderRunOptions folder;
  ScenarioOverrides overrides;
  bool quiet = false;
};

/// Prints a run's progress on stderr: on a terminal a live line; into a log a line per 10 % of
/// the generations or per 10 s, whichever comes first, and the last.
class PrintingObserver final : public RunObserver {
 public:
  PrintingObserver(const std::filesystem::path& out, bool quiet) : m_quiet(quiet), m_terminal(!quiet && ::isatty(2)), m_out(out.string()) {}
  ~PrintingObserver() override { endLine(); }  // an exception leaves no line open

  void waitingForFolder(long pid) override {
    if (m_quiet) return;
    std::cerr << "gnplab: waiting for the gnplab run" << (pid > 0 ? " (PID " + std::to_string(pid) + ")" : std::string())
              << " writing into " << m_out << " to finish\n";
  }
  void folderTaken() override { m_signals.emplace(); }  // a stop from here on ends the run cleanly (exit 128 + the signal)
  void warning(const std::string& text) override {
    if (!m_quiet) std::cerr << text << '\n';
  }
  void started(const Scenario& scenario, const std::filesystem::path& target, const std::filesystem::path& staging,
               const Checkpoint* resumedFrom) override {
    if (m_quiet) return;
    const std::string checkpoint = checkpointPathFor(target).string();
    if (scenario.evolution) {
      const EvolutionSettings& e = *scenario.evolution;
      m_generations = e.generation.generations;
      std::cerr << "gnplab: evolving " << scenario.name << " (" << backendName(scenario.world.backend) << ", "
                << (e.generation.structure.initialNodes > 0 ? e.generation.structure.initialNodes : scenario.controller.gnp->library->size())
                << (e.generation.structure.changesSize() ? " nodes at first" : " nodes") << ", population " << e.generation.populationSize() << ", "
                << m_generations << " generations, " << scenario.task.environments.size() << " environment(s), seed " << scenario.seed
                << "); generations.csv grows in " << staging.string() << '\n';
      if (resumedFrom) std::cerr << "gnplab: resuming after generation " << resumedFrom->state.generation << " from " << checkpoint << '\n';
      return;
    }
    std::cerr << "gnplab: running " << scenario.name << " (" << backendName(scenario.world.backend) << ", " << scenario.controller.type
              << ", " << scenario.task.environments.size() << " environment(s), " << totalSteps(scenario.task) << " steps, "
              << scenario.task.testEnvironments.size() << " test(s), seed " << scenario.seed << ")\n";
    if (resumedFrom) std::cerr << "gnplab: resuming after training episode " << resumedFrom->training->episodes.size() << " from " << checkpoint << '\n';
  }
  void generationDone(const evolution::GenerationStats& g, double elapsedS) override {
    if (m_quiet) return;
    if (g.skipped == 0 && !m_terminal && !logDue(g.generation)) return;
    const double rate = elapsedS > 0 ? g.generation / elapsedS : 0.0;
    std::fprintf(stderr, "%sgnplab: generation %d/%d  best %.2f  mean %.2f  (%.1f gen/s, ETA %.0f s)%s", m_terminal ? "\r" : "",
                 g.generation, m_generations, g.best, g.mean, rate, rate > 0 ? (m_generations - g.generation) / rate : 0.0,
                 m_terminal ? "   " : "\n");
    m_lineOpen = m_terminal;
    if (g.skipped > 0) {
      std::fprintf(stderr, "%sgnplab: generation %d: %ld evaluation(s) skipped by the physics guard (see summary.json)\n",
                   m_terminal ? "\n" : "", g.generation, g.skipped);
      m_lineOpen = false;
    }
  }
  bool stopRequested() override { return StopSignals::requested(); }

  /// Ends the live line.
  void endLine() {
    if (m_lineOpen) std::fprintf(stderr, "\n");
    m_lineOpen = false;
  }

 private:
  bool logDue(int generation) {
    const int tenth = generation * 10 / m_generations;
    const auto now = std::chrono::steady_clock::now();
    if (tenth == m_loggedTenth && now - m_loggedAt < std::chrono::seconds(10) && generation != m_generations) return false;
    m_loggedTenth = tenth;
    m_loggedAt = now;
    return true;
  }

  bool m_quiet, m_terminal;
  bool m_lineOpen = false;
  std::string m_out;
  std::optional<StopSignals> m_signals;
  int m_generations = 1;
  int m_loggedTenth = -1;
  std::chrono::steady_clock::time_point m_loggedAt = std::chrono::steady_clock::now();
};

/// The exit status of a run stopped by a signal: 128 + its number, as the shell reports one.
int interruptedStatus() { return 128 + StopSignals::signal(); }

/// What `gnplab run` prints when the run has ended, and its exit status.
int report(const FolderRun& r, bool quiet) {
  const char* target = r.target.c_str();
  const char* signal = StopSignals::signalName(StopSignals::signal());
  if (r.evolution && !quiet) {
    for (std::size_t i = 0; i < std::min<std::size_t>(r.evolution->faults.size(), 3); ++i) {
      const evolution::EvaluationFault& f = r.evolution->faults[i];
      std::fprintf(stderr, "gnplab: skipped generation %llu, %s %zu: %s\n", static_cast<unsigned long long>(f.generation),
                   f.hillClimbing ? "hill-climbing candidate" : "individual", f.index, f.message.c_str());
    }
  }
  const int status = picturesStatus(r.outputs, r.target, quiet);
  if (r.outcome == FolderRun::Outcome::Uncommitted) {
    std::fprintf(stderr, "gnplab: interrupted by %s %s: %s was left as it was; %s\n", signal, r.stoppedWhile.c_str(), target,
                 r.resumable ? ("go on with: gnplab run --resume " + r.target.string() + " (it runs what was stopped again)").c_str()
                             : "the run had finished its work but not its outputs: run it again for them");
    return interruptedStatus();
  }
  if (r.outcome == FolderRun::Outcome::Interrupted) {
    if (r.evolution && r.interruptedInLastGeneration) {
      std::fprintf(stderr, "gnplab: interrupted by %s in the last generation: %s holds the complete run\n", signal, target);
    } else if (r.evolution) {
      std::fprintf(stderr, "gnplab: interrupted by %s after generation %zu of %d: %s holds what was done; go on with: gnplab run "
                   "--resume %s\n", signal, r.evolution->generations.size(), r.scenario.evolution->generation.generations, target, target);
    } else {
      std::fprintf(stderr, "gnplab: interrupted by %s after %ld training step(s) in %zu episode(s): %s holds them and the tests "
                   "(summary.json: \"interrupted\": true); go on with: gnplab run --resume %s\n", signal, r.run->trainingSteps(),
                   r.run->episodes.size() - r.scenario.task.testEnvironments.size(), target, target);
    }
    return interruptedStatus();
  }
  if (quiet) return status;
  if (r.evolution) {
    const EvolutionResult& result = *r.evolution;
    const int generations = r.scenario.evolution->generation.generations;
    const TestedIndividual& c = result.tested.front();
    std::fprintf(stderr, "gnplab: %d generations in %.2f s (%.1f gen/s, %ld world steps, %d threads); chosen: individual %zu "
                 "(fitness rank %d of the %zu re-tested) with test |angle| %.1f deg, desired speed %.2f\n",
                 generations, result.evolutionWallTimeS, generations / std::max(result.evolutionWallTimeS, 1e-9), result.worldSteps,
                 result.threads, c.index, c.fitnessRank, result.tested.size(), c.test[kBallAngleMetric], c.test[kDesiredSpeedMetric]);
    if (!result.faults.empty()) std::fprintf(stderr, "gnplab: %zu evaluation(s) skipped by the physics guard\n", result.faults.size());
  } else {
    const RunResult& result = *r.run;
    const MetricValues m = result.meanTotal(false);
    std::fprintf(stderr, "gnplab: %ld steps in %.3f s (%.0f steps/s):", result.steps(), result.wallTimeS,
                 result.wallTimeS > 0 ? static_cast<double>(result.steps()) / result.wallTimeS : 0.0);
    for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) {
      std::fprintf(stderr, "%s %s %.4g", i ? "," : "", std::string(kSpanMetrics[i].name).c_str(), m[i]);
    }
    std::fprintf(stderr, "\n");
  }
  for (const auto& path : r.outputs.written) std::cout << path.string() << '\n';
  return status;
}

int run(const RunOptions& o) {
  // Nothing is written before the scenario (or the checkpoint) has been read and checked.
  const std::filesystem::path out = o.out.empty() ? o.resume : o.out;
  if (o.resume.empty() && o.scenario.empty()) throw UsageError("name a scenario file, or --resume DIR to go on with an interrupted run");
  if (out.empty()) throw UsageError("--out DIR is required");
  if (!o.scenario.empty()) checkOutputPath(out, {o.scenario});
  PrintingObserver observer(out, o.quiet);
  FolderRun result;
  if (!o.resume.empty()) {
    const ScenarioOverrides& v = o.overrides;
    if (v.seed || v.backend || v.steps || v.format) {
      throw UsageError("--seed, --backend, --steps and --format cannot change a run being resumed (" + checkpointPathFor(o.resume).string() + ")");
    }
    if (!o.out.empty() && checkpointPathFor(o.out) != checkpointPathFor(o.resume)) {
      throw UsageError("--out must be the folder being resumed (" + o.resume.string() + ") or left out");
    }
    result = resumeIntoFolder(o.resume, observer, o.folder, v.threads, o.scenario);
  } else {
    result = runIntoFolder(loadScenario(o.scenario, o.overrides), out, observer, o.folder);
  }
  observer.endLine();
  return report(result, o.quiet);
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
  cmd->add_option("--checkpoint-every", options->folder.checkpointEvery,
                  "an evolution writes DIR.checkpoint.yaml after every N generations (0: only when stopped; results do not "
                  "depend on it)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--checkpoint-steps", options->folder.checkpointSteps,
                  "a training run writes DIR.checkpoint.yaml after the first episode that ends past every N training steps "
                  "(0: only when stopped; results do not depend on it)")
      ->check(CLI::Range(0L, kMaxSteps))
      ->capture_default_str();
  addScenarioOverrides(*cmd, options->overrides, kEveryOverride | kFormatOption);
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
