#include "tools/experiment/report/compare_report.hpp"

#include "render/offscreen_context.hpp"
#include "render/trace_image.hpp"
#include "tools/experiment/report/pictures.hpp"
#include "tools/experiment/report/replay_report.hpp"

namespace gnplab {

std::vector<std::filesystem::path> writeComparePictures(const Scenario& scenario, const CompareResult& result,
                                                        const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  OffscreenContext context;
  const PictureFormat format = scenario.render.format;
  std::vector<Drawing> overlays;
  for (std::size_t i = 0; i < result.summaries.size(); ++i) {
    const std::string& env = result.runs[0].episodes[i].environment;
    std::vector<TraceLayer> layers;
    if (result.recording) layers.push_back({&*result.recording, "recording"});  // beneath: a faithful replay covers it
    for (std::size_t k = 0; k < 2; ++k) layers.push_back({&result.runs[k].episodes[i].trace, std::string(backendName(kComparedBackends[k]))});
    TraceImageConfig options = scenario.render.trace;
    options.caption = scenario.name + " | " + env + " | kinematic against box2d | robot RMS " + compareCell(result.summaries[i].robotRmsCm) + " cm";
    overlays.push_back(drawTraceImage(scenario.world.field, layers, options));
    writeFigure(context, outDir / ("overlay_" + env + ".png"), overlays.back(), format, written);
  }
  if (overlays.size() > 1) writeFigure(context, outDir / "overlay_sheet.png", drawingSheet(overlays, 4), format, written);
  const auto deviationPlot = [&](const std::string& file, const std::string& what, double StepDeviation::*field) {
    LinePlot plot;
    plot.title = what + ", kinematic against box2d";
    plot.xLabel = "step";
    plot.yLabel = what + " (cm)";
    plot.yMin = 0.0;
    for (std::size_t i : shownLayers(result.deviations.size())) {
      PlotSeries s;
      s.name = result.runs[0].episodes[i].environment;
      for (const StepDeviation& d : result.deviations[i]) {
        s.x.push_back(static_cast<double>(d.step));
        s.y.push_back(d.*field);
      }
      plot.series.push_back(std::move(s));
    }
    writeFigure(context, outDir / file, drawPlot(plot, scenario.render.plot), format, written);
  };
  deviationPlot("deviation.png", "robot position deviation", &StepDeviation::robotCm);
  deviationPlot("deviation_ball.png", "ball position deviation", &StepDeviation::ballCm);
  if (!scenario.output.replay || result.summaries.empty()) return written;
  // The page: each episode's runs (and the recording) shown together, the deviation beside.
  ReplayInputs page;
  page.page.title = scenario.name + " | kinematic against box2d | " + result.basis;
  page.page.field = scenario.world.field;
  page.page.pitch = scenario.render.trace;
  for (std::size_t i = 0; i < result.summaries.size(); ++i) {
    const std::string& env = result.runs[0].episodes[i].environment;
    const DeviationSummary& d = result.summaries[i];
    const std::vector<std::pair<std::string, std::string>> deviation{
        {"robot RMS apart (cm)", compareCell(d.robotRmsCm)}, {"robot max apart (cm)", compareCell(d.robotMaxCm)},
        {"heading RMS apart (deg)", compareCell(d.headingRmsDeg)}, {"ball RMS apart (cm)", compareCell(d.ballRmsCm)},
        {"robots apart from step", d.firstStepRobotApart < 0 ? "never" : std::to_string(d.firstStepRobotApart)}};
    if (result.recording) page.page.traces.push_back({"recording", env, *result.recording, {}, deviation});
    for (std::size_t k = 0; k < 2; ++k) {
      page.page.traces.push_back({std::string(backendName(kComparedBackends[k])), env, result.runs[k].episodes[i].trace, {}, deviation});
    }
  }
  page.page.metrics = {{"scenario", scenario.name}, {"compared", result.basis}, {"episodes", std::to_string(result.summaries.size())}};
  writeReplayPage(outDir / "replay.html", std::move(page));  // RenderError only: its inputs are in memory
  written.push_back(outDir / "replay.html");
  return written;
}

}  // namespace gnplab
