#include "tools/experiment/report/pictures.hpp"

#include <functional>

#include "render/graph_image.hpp"
#include "render/svg.hpp"
#include "render/offscreen_context.hpp"
#include "render/png.hpp"
#include "render/trace_image.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

LinePlot windowMetricPlot(const std::vector<SpanMetrics>& windows, long windowSteps, const std::string& seriesName,
                          const WindowPlotKind& kind) {
  LinePlot plot;
  plot.title = std::string(kind.title) + " per " + std::to_string(windowSteps) + "-step window";
  plot.xLabel = "step";
  plot.yLabel = kind.yLabel;
  plot.yMin = 0.0;
  PlotSeries s;
  s.name = seriesName;
  s.points = windows.size() <= 60;
  for (const SpanMetrics& w : windows) {
    s.x.push_back(static_cast<double>(w.startStep + w.steps - 1));  // the window's last step
    s.y.push_back(kSpanMetrics[kind.metric].value(w));
  }
  plot.series.push_back(std::move(s));
  if (windows.size() > kSmoothedFromWindows) plot.series.push_back(runningMeanOf(plot.series.front(), "mean of " + std::to_string(kRunningMeanWindows) + " windows"));
  return plot;
}

PlotSeries runningMeanOf(const PlotSeries& s, std::string name) {
  PlotSeries mean;
  mean.name = std::move(name);
  mean.x = s.x;
  const std::size_t half = kRunningMeanWindows / 2;
  for (std::size_t k = 0; k < s.y.size(); ++k) {
    const std::size_t from = k < half ? 0 : k - half;
    const std::size_t to = std::min(s.y.size(), from + kRunningMeanWindows);
    double sum = 0.0;
    for (std::size_t j = from; j < to; ++j) sum += s.y[j];
    mean.y.push_back(sum / static_cast<double>(to - from));
  }
  return mean;
}

void writePng(const std::filesystem::path& path, const Image& image) {
  const std::vector<std::uint8_t> png = encodePng(image);
  writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

namespace {

/// A picture as `png` and/or its .svg twin, as `format` asks: each drawn only if written.
void writeTwins(const std::filesystem::path& png, PictureFormat format, const std::function<std::vector<std::uint8_t>()>& pngBytes,
                const std::function<std::string()>& svgText, std::vector<std::filesystem::path>& written) {
  if (writesPng(format)) {
    const std::vector<std::uint8_t> bytes = pngBytes();
    writeFileAtomically(png, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    written.push_back(png);
  }
  if (writesSvg(format)) {
    std::filesystem::path svg = png;
    svg.replace_extension(".svg");
    writeFileAtomically(svg, svgText());
    written.push_back(svg);
  }
}

}  // namespace

void writeFigure(OffscreenContext& context, const std::filesystem::path& png, const Drawing& drawing, PictureFormat format,
                 std::vector<std::filesystem::path>& written) {
  writeTwins(png, format, [&] { return encodePng(rasterise(context, drawing)); }, [&] { return toSvg(drawing); }, written);
}

void writeGraph(const std::filesystem::path& png, const std::string& dot, PictureFormat format, std::vector<std::filesystem::path>& written) {
  writeTwins(png, format, [&] { return renderDotPng(dot); }, [&] { return renderDotSvg(dot); }, written);
}

namespace {

/// One image of the episodes that are (or are not) tests, a layer each.
Drawing episodesImage(const Scenario& scenario, const RunResult& result, bool test) {
  std::vector<const EpisodeResult*> episodes, traced;  // traced: those whose trace was kept
  long steps = 0;
  for (const EpisodeResult& e : result.episodes) {
    if (e.test != test) continue;
    episodes.push_back(&e);
    if (!e.trace.rows.empty()) traced.push_back(&e);
    steps += e.end.steps;
  }
  std::vector<TraceLayer> layers;
  for (std::size_t i : shownLayers(traced.size())) {
    layers.push_back({&traced[i]->trace, result.episodes.size() == 1 ? scenario.name : traced[i]->environment});
  }
  TraceImageConfig options = scenario.render.trace;
  options.caption = traceCaption(scenario, steps, layers.size(), episodes.size(), test);
  return drawTraceImage(scenario.world.field, layers, options);
}

}  // namespace

std::vector<std::filesystem::path> writeRunPictures(const Scenario& scenario, const RunResult& result,
                                                    const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  const EpisodeResult& first = result.episodes.front();
  const bool plot = scenario.output.windowPlot && scenario.metrics.windowSteps > 0 && !first.windows.empty();
  if (!scenario.output.tracePng && !plot) return written;
  OffscreenContext context;
  const PictureFormat format = scenario.render.format;
  if (scenario.output.tracePng) {
    writeFigure(context, outDir / "trace.png", episodesImage(scenario, result, false), format, written);
    if (!scenario.task.testEnvironments.empty()) writeFigure(context, outDir / "test_traces.png", episodesImage(scenario, result, true), format, written);
    if (scenario.output.testTraceImages && !scenario.task.testEnvironments.empty()) {
      // One image per test (Figures 4.9–4.16, 5.7–5.11) and a contact sheet of them all.
      std::vector<Drawing> images;
      for (const EpisodeResult& e : result.episodes) {
        if (!e.test) continue;
        TraceImageConfig options = scenario.render.trace;
        options.caption = e.environment + " | " + std::string(backendName(scenario.world.backend)) + " | " + std::to_string(e.end.steps) +
                          " steps";
        const TraceLayer layer{&e.trace, e.environment};
        images.push_back(drawTraceImage(scenario.world.field, std::span<const TraceLayer>(&layer, 1), options));
        writeFigure(context, outDir / ("test_trace_" + e.environment + ".png"), images.back(), format, written);
      }
      writeFigure(context, outDir / "test_traces_sheet.png", drawingSheet(images, 4), format, written);
    }
  }
  if (plot) {
    const std::vector<SpanMetrics> windows = result.trainingWindows();
    for (const WindowPlotKind& kind : kWindowPlots) {
      const LinePlot p = windowMetricPlot(windows, scenario.metrics.windowSteps,
                                          scenario.name + " (" + std::string(backendName(scenario.world.backend)) + ")", kind);
      const std::string stem = "windows_" + std::string(kind.fileStem);
      writeFigure(context, outDir / (stem + ".png"), drawPlot(p, scenario.render.plot), format, written);
      writeFileAtomically(outDir / (stem + ".csv"), plotCsv(p));
      written.push_back(outDir / (stem + ".csv"));
    }
  }
  for (const Artefact& a : result.artefacts) {
    const QTableArtefact& table = std::get<QTableArtefact>(a.content);
    if (table.visits.empty()) continue;
    writeFigure(context, outDir / (a.name + "_visits.png"), drawHeatMap(stateVisitsMap(scenario, table)), format, written);
  }
  return written;
}

HeatMap stateVisitsMap(const Scenario& scenario, const QTableArtefact& table) {
  // Rows: the combinations of every input but the last ("NEAR.PL"); columns: the last's terms.
  HeatMap map;
  const auto prefix = [](const std::string& name) { return name.find('.') == std::string::npos ? std::string() : name.substr(0, name.rfind('.')); };
  for (std::size_t s = 0; s < table.states.size(); ++s) {
    const std::string& name = table.states[s];
    const std::string row = prefix(name);
    if (map.rowLabels.empty() || map.rowLabels.back() != row) map.rowLabels.push_back(row);
    if (map.rowLabels.size() == 1) map.columnLabels.push_back(name.substr(row.empty() ? 0 : row.size() + 1));
    map.values.push_back(static_cast<double>(table.visits[s]));
  }
  if (map.rowLabels.size() == 1 && map.rowLabels.front().empty()) map.rowLabels.front() = table.stateVariables.front();
  long never = 0, total = 0;
  for (long v : table.visits) {
    never += v == 0 ? 1 : 0;
    total += v;
  }
  std::string rows;
  for (std::size_t i = 0; i + 1 < table.stateVariables.size(); ++i) rows += (rows.empty() ? "" : " x ") + table.stateVariables[i];
  map.title = scenario.name + ": steps in each state while learning";
  map.caption = {std::to_string(never) + " of " + std::to_string(table.visits.size()) + " states never visited (crossed), " +
                     std::to_string(total) + " steps",
                 (rows.empty() ? std::string() : "rows: " + rows + "; ") + "columns: " + table.stateVariables.back()};
  return map;
}

}  // namespace gnplab
