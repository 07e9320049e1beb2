/// gnplab calibrate --out DIR [--scenario SCENARIO.yaml]
#include <cstdio>
#include <iostream>
#include <optional>

#include "render/contact_sheet.hpp"
#include "render/offscreen_context.hpp"
#include "render/trace_image.hpp"
#include "sim/calibration.hpp"
#include "sim/csv.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/stop_signals.hpp"
#include "tools/gnplab/pictures.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/output_folder.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::cli {

namespace {

struct CalibrateOptions {
  std::optional<std::string> scenario;
  std::filesystem::path out;
  bool quiet = false;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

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
  OutputFolder folder(o.out);  // refuses a folder it may not replace before anything runs
  const std::vector<CalibrationCase> cases = calibrationCases(world.field);
  const std::vector<Box2DVariant> variants = box2dVariants();
  std::vector<CalibrationOutcome> outcomes;
  std::vector<std::vector<double>> sensitivity(cases.size());  // [case][variant]: Box2D's value
  for (std::size_t i = 0; i < cases.size(); ++i) {
    StopSignals::throwIfRequested();
    outcomes.push_back(runCalibrationCase(cases[i], world));
    for (const Box2DVariant& v : variants) {
      StopSignals::throwIfRequested();
      WorldConfig changed = world;
      v.apply(changed.box2d);
      sensitivity[i].push_back(runCalibrationCase(cases[i], changed).box2dValue);
    }
  }

  std::string md = "# Calibration: the kinematic model against Box2D, open loop\n\n";
  md += "Fixed wheel commands on " + source + ". *gap* is |Box2D − kinematic| / |kinematic|; *ideal* is thesis §3.1's model.\n\n";
  md += "| case | quantity | ideal | kinematic | Box2D | gap | tolerance | robot RMS (cm) | agrees |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string csv = "case,quantity,ideal,kinematic,box2d,gap,tolerance,robot_rms_cm,robot_max_cm,ball_rms_cm,within_tolerance\n";
  bool all = true;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CalibrationCase& c = cases[i];
    const CalibrationOutcome& r = outcomes[i];
    const bool ok = r.withinTolerance(c);
    all = all && ok;
    md += "| " + c.name + " | " + c.quantity + " | " + fmt(c.expected) + " | " + fmt(r.kinematicValue) + " | " + fmt(r.box2dValue) + " | " +
          fmt(r.relativeGap()) + " | " + fmt(c.tolerance) + " | " + fmt(r.deviation.robotRmsCm) + " | " + (ok ? "yes" : "**no**") + " |\n";
    csv += csvField(c.name) + ',' + csvField(c.quantity);
    for (double x : {c.expected, r.kinematicValue, r.box2dValue, r.relativeGap(), c.tolerance, r.deviation.robotRmsCm, r.deviation.robotMaxCm,
                     r.deviation.ballRmsCm}) {
      appendCsvNumber(csv, x);
    }
    csv += ok ? ",1\n" : ",0\n";
  }
  md += "\n## Which Box2D parameters move it\n\nBox2D's value of each case with one parameter changed (the default in the first row).\n\n| Box2D parameter |";
  std::string sens = "variant";
  for (const CalibrationCase& c : cases) {
    md += " " + c.name + " |";
    sens += "," + csvField(c.name);
  }
  md += "\n|---|";
  for (std::size_t i = 0; i < cases.size(); ++i) md += "---|";
  md += "\n| default |";
  sens += "\ndefault";
  for (const CalibrationOutcome& r : outcomes) {
    md += " " + fmt(r.box2dValue) + " |";
    appendCsvNumber(sens, r.box2dValue);
  }
  for (std::size_t v = 0; v < variants.size(); ++v) {
    md += "\n| " + variants[v].name + " |";
    sens += "\n" + csvField(variants[v].name);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const bool moved = std::abs(sensitivity[i][v] - outcomes[i].box2dValue) > 0.02 * std::abs(outcomes[i].box2dValue);
      md += " " + std::string(moved ? "**" : "") + fmt(sensitivity[i][v]) + (moved ? "**" : "") + " |";
      appendCsvNumber(sens, sensitivity[i][v]);
    }
  }
  md += "\n\nBold: more than 2 % from the default.\n";
  sens += "\n";

  std::vector<std::filesystem::path> written;
  const auto write = [&](const std::string& name, const std::string& text) {
    writeFileAtomically(folder.staging() / name, text);
    written.push_back(folder.staging() / name);
  };
  write("calibration.md", md);
  write("calibration.csv", csv);
  write("sensitivity.csv", sens);
  const int status = drawPicturesAfterNumbers(
      [&] {
        std::vector<std::filesystem::path> pictures;
        OffscreenContext context;
        std::vector<Image> images;
        for (std::size_t i = 0; i < cases.size(); ++i) {
          const TraceLayer layers[2] = {{&outcomes[i].kinematic, "kinematic"}, {&outcomes[i].box2d, "box2d"}};
          TraceImageConfig options = image;
          options.caption = cases[i].name + " | " + cases[i].quantity + " | kinematic " + fmt(outcomes[i].kinematicValue) + ", box2d " +
                            fmt(outcomes[i].box2dValue);
          images.push_back(renderTraceImage(context, world.field, layers, options));
          const std::filesystem::path path = folder.staging() / ("calibration_" + cases[i].name + ".png");
          writePng(path, images.back());
          pictures.push_back(path);
        }
        writePng(folder.staging() / "calibration_sheet.png", contactSheet(images, 3));
        pictures.push_back(folder.staging() / "calibration_sheet.png");
        return pictures;
      },
      o.out, written);
  StopSignals::throwIfRequested();  // never commit what a stop cut short
  written = folder.commit(written);
  if (!o.quiet) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      std::fprintf(stderr, "  %-12s kinematic %9.4g  box2d %9.4g  gap %6.3f  (tolerance %.2f)%s\n", cases[i].name.c_str(), outcomes[i].kinematicValue,
                   outcomes[i].box2dValue, outcomes[i].relativeGap(), cases[i].tolerance, outcomes[i].withinTolerance(cases[i]) ? "" : "  OUTSIDE");
    }
    for (const auto& path : written) std::cout << path.string() << '\n';
  }
  if (!all && status == kExitOk) {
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
