/// gnplab compare-methods METHODS.yaml --out DIR
#include <iostream>
#include <optional>

#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/stop_signals.hpp"
#include "tools/experiment/methods.hpp"
#include "tools/experiment/report/methods_report.hpp"

namespace gnplab::cli {

void addCompareMethodsCommand(CLI::App& app, int& status) {
  struct Options {
    std::string methods;
    SweepConfig config;
    std::filesystem::path out;
    std::optional<std::string> backend;
    std::optional<std::string> testsFrom;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("compare-methods", "every method of a methods file on one held-out suite: one table, one chart per metric");
  cmd->add_option("methods", o->methods, "the methods file (scenarios/suites/thesis_methods.yaml: every algorithm of the thesis)")->required();
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("--seeds", o->config.seeds, "seeds per method and backend (default 10)")->check(CLI::Range(1, 100'000));
  cmd->add_option("--first-seed", o->config.firstSeed, "the first seed (default 1)")->check(CLI::Range(std::uint64_t{0}, kMaxSeed));
  cmd->add_option("--backend", o->backend, "backends (default: both)")->check(CLI::IsMember({"kinematic", "box2d", "both"}));
  cmd->add_option("--tests-from", o->testsFrom, "the held-out suite (default: the methods file's tests_from)");
  cmd->add_option("--threads", o->config.threads, "worker threads (default: all cores)")->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", o->quiet, "print nothing but errors");
  cmd->footer(R"(Trains (or evolves) every method of the file with its own scenario, for each seed and backend,
measures each on the held-out suite, and writes into DIR:
  methods.md, methods.csv      per method and backend: training wall time (one thread) and world
                               steps, and every test metric's mean and sd over the seeds
  methods.png                  one chart per metric (methods_METRIC.png): a dot per method and
                               backend, bars of one sd
  sweep.csv, sweep.json        every run, as gnplab sweep writes them)");
  cmd->callback([o, &status] {
    checkOutputPath(o->out, o->testsFrom ? std::vector<std::string>{o->methods, *o->testsFrom} : std::vector<std::string>{o->methods});
    const MethodsFile methods = readMethodsFile(o->methods);
    o->config.backends = !o->backend || *o->backend == "both" ? std::vector<Backend>{Backend::Kinematic, Backend::Box2D}
                                                               : std::vector<Backend>{*parseBackend(*o->backend)};
    SweepConfig config = methodsSweep(methods, o->config, o->testsFrom);
    StopSignals stopSignals;  // before the staging folder exists: a stop from here on removes it (exit 128 + the signal)
    config.stopRequested = &StopSignals::requested;
    if (!o->quiet) config.onRunDone = sweepProgress("gnplab compare-methods");
    SweepResult result;
    const FolderOutputs outputs = writeIntoFolder(
        o->out,
        [&](const std::filesystem::path& staging) {
          result = runSweep(config);
          return writeMethodsOutputs(methods, result, staging);
        },
        [&](const std::filesystem::path& staging) { return writeMethodsPictures(methods, result, staging); }, &StopSignals::requested);
    status = picturesStatus(outputs, o->out, o->quiet);
    if (!o->quiet) {
      std::cout << methodsTable(methods, result).markdown();
      for (const auto& path : outputs.written) std::cout << path.string() << '\n';
    }
  });
}

}  // namespace gnplab::cli
