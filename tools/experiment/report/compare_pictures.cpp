#include "tools/experiment/report/compare_report.hpp"

#include "render/contact_sheet.hpp"
#include "render/offscreen_context.hpp"
#include "render/trace_image.hpp"
#include "tools/experiment/report/pictures.hpp"

namespace gnplab {

std::vector<std::filesystem::path> writeComparePictures(const Scenario& scenario, const CompareResult& result,
                                                        const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  OffscreenContext context;
  std::vector<Image> overlays;
  for (std::size_t i = 0; i < result.summaries.size(); ++i) {
    const std::string& env = result.runs[0].episodes[i].environment;
    std::vector<TraceLayer> layers;
    if (result.recording) layers.push_back({&*result.recording, "recording"});  // beneath: a faithful replay covers it
    for (std::size_t k = 0; k < 2; ++k) layers.push_back({&result.runs[k].episodes[i].trace, std::string(backendName(kComparedBackends[k]))});
    TraceImageConfig options = scenario.render.trace;
    options.caption = scenario.name + " | " + env + " | kinematic against box2d | robot RMS " + compareCell(result.summaries[i].robotRmsCm) + " cm";
    overlays.push_back(renderTraceImage(context, scenario.world.field, layers, options));
    const std::filesystem::path path = outDir / ("overlay_" + env + ".png");
    writePng(path, overlays.back());
    written.push_back(path);
  }
  if (overlays.size() > 1) {
    writePng(outDir / "overlay_sheet.png", contactSheet(overlays, 4));
    written.push_back(outDir / "overlay_sheet.png");
  }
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
    writePng(outDir / file, renderPlot(context, plot, scenario.render.plot));
    written.push_back(outDir / file);
  };
  deviationPlot("deviation.png", "robot position deviation", &StepDeviation::robotCm);
  deviationPlot("deviation_ball.png", "ball position deviation", &StepDeviation::ballCm);
  return written;
}

}  // namespace gnplab
