/// gnplab calibrate --out DIR [--scenario SCENARIO.yaml]
#include <cstdio>
#include <iostream>
#include <optional>

#include "tools/experiment/calibration_run.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/stop_signals.hpp"
#include "tools/scenario/scenario.hpp"
#include "tools/experiment/report/calibration_report.hpp"

namespace gnplab::cli {

namespace {

struct CalibrateOptions {
  std::optional<std::string> scenario;
  std::filesystem::path out;
  bool quiet = false;
};

int calibrate(const CalibrateOptions& o) {
  WorldConfig world;
  TraceImageConfig image;
  std::string source = "the default world";
  checkOutputPath(o.out, o.scenario ? std::vector<std::string>{*o.scenario} : std::vector<std::string>{});
  if (o.scenario) {
    const Scenario s = loadScenario(*o.scenario);
    world = s.world;
    image = s.render.trace;
    source = "the world of " + *o.scenario;
  }
  StopSignals stopSignals;  // before the staging folder exists: a stop from here on removes it (exit 128 + the signal)
  CalibrationReport report;
  const FolderOutputs outputs = writeIntoFolder(
      o.out,
      [&](const std::filesystem::path& staging) {
        report = runCalibration(world, source, &StopSignals::requested);
        return writeCalibrationOutputs(report, staging);
      },
      [&](const std::filesystem::path& staging) { return writeCalibrationPictures(report, image, staging); }, &StopSignals::requested);
  const int status = picturesStatus(outputs, o.out, o.quiet);
  if (!o.quiet) {
    for (std::size_t i = 0; i < report.cases.size(); ++i) {
      const CalibrationCase& c = report.cases[i];
      const CalibrationOutcome& r = report.outcomes[i];
      std::fprintf(stderr, "  %-12s kinematic %9.4g  box2d %9.4g  gap %6.3f  (tolerance %.2f)%s\n", c.name.c_str(), r.kinematicValue,
                   r.box2dValue, r.relativeGap(), c.tolerance, r.withinTolerance(c) ? "" : "  OUTSIDE");
    }
    for (const auto& path : outputs.written) std::cout << path.string() << '\n';
  }
  if (!report.allWithinTolerance() && status == kExitOk) {
    std::cerr << "gnplab: calibrate: Box2D is outside a case's tolerance (see calibration.md)\n";
    return kExitFailure;
  }
  return status;
}

}  // namespace

void addCalibrateCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand("calibrate", "open-loop calibration cases on both backends, and what moves Box2D");
  cmd->add_option("--out", o->out, "output folder (created if needed)")->required();
  cmd->add_option("--scenario", o->scenario, "take the pitch and both backends' parameters from this scenario");
  cmd->add_flag("--quiet", o->quiet, "print nothing but errors");
  cmd->footer(R"(Runs fixed wheel-command programmes (straight line, spin, circles at three wheel-speed ratios,
acceleration from rest, a push of the ball, a wall bounce, a free roll) on the kinematic model and
on Box2D and writes into DIR:
  calibration.md          per case: the ideal value, both backends', their gap and its tolerance;
                          then Box2D's value with each parameter halved and doubled
  calibration.csv, sensitivity.csv   the same numbers
  calibration_CASE.png    both runs on one pitch; calibration_sheet.png of all
Exit status 1 if Box2D is outside a case's tolerance.)");
  cmd->callback([o, &status] { status = calibrate(*o); });
}

}  // namespace gnplab::cli
