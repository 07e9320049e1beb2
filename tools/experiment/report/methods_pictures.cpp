#include "tools/experiment/report/methods_report.hpp"

#include <algorithm>

#include "render/offscreen_context.hpp"
#include "tools/experiment/report/pictures.hpp"

namespace gnplab {

std::vector<std::filesystem::path> writeMethodsPictures(const MethodsFile& methods, const SweepResult& result,
                                                        const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  OffscreenContext context;
  std::vector<Drawing> charts;
  std::vector<Backend> backends;
  for (const SweepGroup& g : result.groups) {
    if (std::find(backends.begin(), backends.end(), g.backend) == backends.end()) backends.push_back(g.backend);
  }
  const int seeds = result.groups.empty() ? 0 : static_cast<int>(result.groups.front().runCount);
  for (const std::string_view name : kMethodChartMetrics) {
    const std::size_t metric = metricIndex(name);
    LinePlot plot;
    plot.title = std::string(kSpanMetrics[metric].label) + " on the held-out tests, mean and sd over " + std::to_string(seeds) + " seeds";
    plot.yLabel = kSpanMetrics[metric].label;
    plot.yMin = 0.0;
    for (const MethodEntry& m : methods.methods) plot.xCategories.push_back(m.key);
    for (std::size_t b = 0; b < backends.size(); ++b) {
      PlotSeries s;
      s.name = std::string(backendName(backends[b]));
      s.lines = false;
      const double offset = backends.size() > 1 ? (static_cast<double>(b) - 0.5) * 0.25 : 0.0;
      for (const SweepGroup& g : result.groups) {
        if (g.backend != backends[b] || g.test[metric].n == 0) continue;
        s.x.push_back(static_cast<double>(g.scenarioIndex) + offset);
        s.y.push_back(g.test[metric].mean);
        s.yError.push_back(g.test[metric].n > 1 ? g.test[metric].sd : 0.0);
      }
      plot.series.push_back(std::move(s));
    }
    charts.push_back(drawPlot(plot, PlotConfig{900, 420}));
    writeFigure(context, outDir / ("methods_" + std::string(name) + ".png"), charts.back(), PictureFormat::Both, written);
  }
  writeFigure(context, outDir / "methods.png", drawingSheet(charts, 1), PictureFormat::Both, written);
  return written;
}

}  // namespace gnplab
