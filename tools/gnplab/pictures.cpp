#include "tools/gnplab/pictures.hpp"

#include "render/offscreen_context.hpp"
#include "render/png.hpp"
#include "render/trace_image.hpp"
#include "tools/gnplab/atomic_file.hpp"

namespace gnplab {

std::string traceCaption(const Scenario& scenario) {
  return scenario.name + " | " + std::string(backendName(scenario.world.backend)) + " | " +
         std::string(controllerTypeName(scenario.controller.type)) + " | seed " + std::to_string(scenario.seed) + " | " +
         std::to_string(scenario.steps) + " steps";
}

LinePlot windowBallAnglePlot(const std::vector<SpanMetrics>& windows, long windowSteps, const std::string& seriesName) {
  LinePlot plot;
  plot.title = "Mean |angle from ball| per " + std::to_string(windowSteps) + "-step window";
  plot.xLabel = "step";
  plot.yLabel = "mean |angle from ball| (deg)";
  plot.yMin = 0.0;
  PlotSeries s;
  s.name = seriesName;
  s.points = windows.size() <= 60;
  for (const SpanMetrics& w : windows) {
    s.x.push_back(static_cast<double>(w.startStep + w.steps - 1));  // the window's last step
    s.y.push_back(w.meanAbsBallAngleDeg);
  }
  plot.series.push_back(std::move(s));
  return plot;
}

void writePng(const std::filesystem::path& path, const Image& image) {
  const std::vector<std::uint8_t> png = encodePng(image);
  writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

std::vector<std::filesystem::path> writeRunPictures(const Scenario& scenario, const RunResult& result,
                                                    const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  const bool plot = scenario.output.windowPlot && scenario.metrics.windowSteps > 0 && !result.windows.empty();
  if (!scenario.output.tracePng && !plot) return written;
  OffscreenContext context;
  if (scenario.output.tracePng) {
    TraceImageOptions options = scenario.render.trace;
    options.caption = traceCaption(scenario);
    const TraceLayer layer{&result.trace, scenario.name};
    writePng(outDir / "trace.png", renderTraceImage(context, scenario.world.field, {&layer, 1}, options));
    written.push_back(outDir / "trace.png");
  }
  if (plot) {
    const LinePlot p = windowBallAnglePlot(result.windows, scenario.metrics.windowSteps,
                                           scenario.name + " (" + std::string(backendName(scenario.world.backend)) + ")");
    writePng(outDir / "windows_ball_angle.png", renderPlot(context, p, scenario.render.plot));
    writeFileAtomically(outDir / "windows_ball_angle.csv", plotCsv(p));
    written.push_back(outDir / "windows_ball_angle.png");
    written.push_back(outDir / "windows_ball_angle.csv");
  }
  return written;
}

}  // namespace gnplab
