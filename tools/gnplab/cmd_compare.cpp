/// gnplab compare SCENARIO.yaml --out DIR [--replay TRACE.csv]
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <optional>

#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/stop_signals.hpp"
#include "tools/experiment/compare.hpp"
#include "tools/scenario/input_file.hpp"
#include "tools/experiment/report/compare_report.hpp"

namespace gnplab::cli {

namespace {

struct CompareOptions {
  std::string scenario;
  std::filesystem::path out;
  std::optional<std::string> replay;
  ScenarioOverrides overrides;
  CompareConfig config;
  bool quiet = false;
};

int compare(const CompareOptions& o) {
  checkOutputPath(o.out, o.replay ? std::vector<std::string>{o.scenario, *o.replay} : std::vector<std::string>{o.scenario});
  const Scenario scenario = loadScenario(o.scenario, o.overrides);  // nothing is written before the inputs are read
  std::optional<Trace> recording;
  if (o.replay) recording = readTraceFile(*o.replay);
  if (!o.quiet) {
    for (const std::string& w : scenario.warnings) std::cerr << w << '\n';
  }
  StopSignals stopSignals;  // before the staging folder exists: a stop from here on removes it (exit 128 + the signal)
  CompareConfig config = o.config;
  config.stopRequested = &StopSignals::requested;
  CompareResult result;
  const FolderOutputs outputs = writeIntoFolder(
      o.out,
      [&](const std::filesystem::path& staging) {
        if (recording) {
          const std::string name = std::filesystem::path(*o.replay).stem().string();
          try {
            result = compareReplay(scenario, *recording, name, config);
          } catch (const std::invalid_argument& e) {
            throw UsageError(*o.replay + ": " + e.what());
          }
        } else {
          const bool terminal = !o.quiet && ::isatty(2);
          const int generations = scenario.evolution ? scenario.evolution->generation.generations : 0;
          result = compareController(scenario, config, [&](const evolution::GenerationStats& g) {
            if (terminal) std::fprintf(stderr, "\rgnplab compare: evolving on %s, generation %d/%d", std::string(backendName(scenario.world.backend)).c_str(),
                                       g.generation, generations);
          });
          if (terminal && generations > 0) std::fprintf(stderr, "\n");
        }
        return writeCompareOutputs(scenario, result, o.config, staging);
      },
      [&](const std::filesystem::path& staging) { return writeComparePictures(scenario, result, staging); }, &StopSignals::requested);
  const int status = picturesStatus(outputs, o.out, o.quiet);
  if (!o.quiet) {
    std::cerr << "gnplab: " << result.basis << ":\n";
    for (std::size_t i = 0; i < result.summaries.size(); ++i) {
      const DeviationSummary& d = result.summaries[i];
      std::fprintf(stderr, "  %-24s robot RMS %7.2f cm, max %7.2f cm; ball RMS %7.2f cm; apart from step %s\n",
                   result.runs[0].episodes[i].environment.c_str(), d.robotRmsCm, d.robotMaxCm, d.ballRmsCm,
                   d.firstStepRobotApart < 0 ? "never" : std::to_string(d.firstStepRobotApart).c_str());
    }
    for (const auto& path : outputs.written) std::cout << path.string() << '\n';
  }
  return status;
}

}  // namespace

void addCompareCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "the same episodes on the kinematic model and on Box2D: how far apart they run");
  cmd->add_option("scenario", o->scenario, "the scenario file (its world: pitch and both backends' parameters)")->required();
  cmd->add_option("--out", o->out, "output folder (created if needed)")->required();
  cmd->add_option("--replay", o->replay, "replay this trace.csv's wheel commands open loop instead of running the controller");
  addScenarioOverrides(*cmd, o->overrides, kEveryOverride | kFormatOption, "where the controller learns or evolves (default: the scenario's)");
  cmd->add_option("--apart-cm", o->config.apartCm, "robots further apart than this have diverged (default 5)")->check(CLI::Range(0.0, 1000.0));
  cmd->add_flag("--quiet", o->quiet, "print nothing but errors");
  cmd->footer(R"(Closed loop (default): a scenario with held-out tests learns or evolves on its backend, then
runs the tests, unchanged, on both backends; a scenario without tests runs its environments on
both from the same fresh controller. Open loop (--replay): the trace's wheel commands from its
first state, on both backends. Writes into DIR:
  compare.md              the report: deviation per episode and the metrics side by side
  compare.json            the same, with the mean metrics per backend
  compare.csv             one row per episode and backend: every metric and the deviation
  deviation.csv           per episode and step: robot and ball position deviation (cm), heading (deg)
  overlay_ENV.png         both runs (and the recording) on one pitch; overlay_sheet.png of all
  deviation.png, deviation_ball.png   the deviation over the steps)");
  cmd->callback([o, &status] { status = compare(*o); });
}

}  // namespace gnplab::cli
