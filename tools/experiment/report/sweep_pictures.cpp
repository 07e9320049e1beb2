#include "tools/experiment/report/sweep_report.hpp"

#include <algorithm>
#include <limits>

#include "render/offscreen_context.hpp"
#include "tools/experiment/report/pictures.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

namespace {

/// Each evolving group's top-3 fitness (the mean of the three fittest, Figures 5.12, 5.13) per
/// generation, mean over its seeds, with a bar of one standard deviation at every tenth of the
/// run (each group's a little later than the one before, so that they do not hide each other);
/// the first hill-climbing group's generations marked. Empty when nothing evolves.
LinePlot sweepFitnessPlot(const SweepResult& result) {
  LinePlot plot;
  bool marked = false;
  std::size_t drawn = 0;
  for (const SweepGroup& g : result.groups) {
    const std::vector<evolution::GenerationStats>& first = result.runs[g.firstRun].generations;
    if (first.empty()) continue;
    const std::string seeds = std::to_string(g.runCount) + (g.runCount == 1 ? " seed" : " seeds");
    PlotSeries top3{.name = g.scenario + " (" + std::string(backendName(g.backend)) + ", " + seeds + ")"};
    const std::size_t barEvery = std::max<std::size_t>(1, first.size() / 10);
    const std::size_t barShift = drawn++ * std::max<std::size_t>(1, barEvery / 4) % barEvery;
    for (std::size_t k = 0; k < first.size(); ++k) {
      std::vector<double> values;
      for (const SweepRun& r : result.runsOf(g)) {
        if (k < r.generations.size()) values.push_back(top3Mean(r.generations[k]));
      }
      const MeanSd m = meanSd(values);
      top3.x.push_back(static_cast<double>(k + 1));
      top3.y.push_back(m.mean);
      const bool bar = (k + 1 + barEvery - barShift) % barEvery == 0;
      top3.yError.push_back(bar && m.n > 1 ? m.sd : std::numeric_limits<double>::quiet_NaN());
    }
    plot.series.push_back(std::move(top3));
    const bool climbs = std::any_of(first.begin(), first.end(), [](const evolution::GenerationStats& s) { return s.hillClimbed; });
    if (!marked && climbs) {
      marked = true;
      for (const evolution::GenerationStats& s : first) {
        if (s.hillClimbed) plot.markers.push_back({static_cast<double>(s.generation), s.generation == 1 ? "hill climbing" : ""});
      }
    }
  }
  plot.title = "top-3 fitness per generation, mean over seeds (bars: 1 sd)";
  plot.xLabel = "generation";
  plot.yLabel = "fitness";
  return plot;
}

}  // namespace

std::vector<std::filesystem::path> writeSweepPictures(const SweepResult& result, const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  OffscreenContext context;
  if (const LinePlot fitness = sweepFitnessPlot(result); !fitness.series.empty()) {
    writeFigure(context, outDir / "fitness.png", drawPlot(fitness, PlotConfig{900, 520}), PictureFormat::Both, written);
    writeFileAtomically(outDir / "fitness.csv", plotCsv(fitness));
    written.push_back(outDir / "fitness.csv");
  }
  for (const WindowPlotKind& kind : kWindowPlots) {
    LinePlot plot;
    long windowSteps = 0;
    for (const SweepGroup& g : result.groups) {
      if (g.windowSteps <= 0 || g.runCount == 0) continue;
      windowSteps = g.windowSteps;
      // The first run's plot gives the labels and window positions; y becomes the mean over seeds.
      LinePlot one = windowMetricPlot(result.runs[g.firstRun].windows, g.windowSteps, "", kind);
      PlotSeries s = std::move(one.series.front());
      s.name = g.scenario + " (" + std::string(backendName(g.backend)) + ", mean of " + std::to_string(g.runCount) + ")";
      s.points = false;
      for (std::size_t w = 0; w < s.y.size(); ++w) {
        double sum = 0.0;
        for (const SweepRun& r : result.runsOf(g)) sum += w < r.windows.size() ? kSpanMetrics[kind.metric].value(r.windows[w]) : 0.0;
        s.y[w] = sum / static_cast<double>(g.runCount);
      }
      plot.series.push_back(std::move(s));
      if (one.series.size() > 1) plot.series.push_back(runningMeanOf(plot.series.back(), plot.series.back().name + ", running mean"));
      plot.xLabel = one.xLabel;
      plot.yLabel = one.yLabel;
      plot.yMin = one.yMin;
    }
    if (plot.series.empty()) continue;
    plot.title = std::string(kind.title) + " per " + std::to_string(windowSteps) + "-step window, mean over seeds";
    const std::string stem = "windows_" + std::string(kind.fileStem);
    writeFigure(context, outDir / (stem + ".png"), drawPlot(plot, PlotConfig{900, 520}), PictureFormat::Both, written);
    writeFileAtomically(outDir / (stem + ".csv"), plotCsv(plot));
    written.push_back(outDir / (stem + ".csv"));
  }
  return written;
}

}  // namespace gnplab
