#include "tools/gnplab/methods.hpp"

#include <cstdio>
#include <limits>

#include "render/contact_sheet.hpp"
#include "render/offscreen_context.hpp"
#include "sim/csv.hpp"
#include "tools/gnplab/pictures.hpp"

namespace gnplab {

namespace {

/// A group's mean training cost over its seeds.
std::pair<double, double> trainingCost(const SweepGroup& g) {
  double wall = 0.0, steps = 0.0;
  for (const SweepRun* r : g.runs) {
    wall += r->trainingWallTimeS;
    steps += static_cast<double>(r->trainingSteps);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, g.runs.size()));
  return {wall / n, steps / n};
}

}  // namespace

SweepConfig methodsSweep(const MethodsFile& methods, SweepConfig base) {
  base.scenarioPaths.clear();
  for (const MethodEntry& m : methods.methods) base.scenarioPaths.push_back(m.scenario);
  if (methods.testsFrom && !base.testsFrom) base.testsFrom = methods.testsFrom;
  return base;
}

std::string methodsMarkdown(const MethodsFile& methods, const SweepResult& result) {
  std::string md = "| method | backend | seeds | training (s) | training steps |";
  for (const SpanMetricInfo& m : kSpanMetrics) md.append(" ").append(markdownCell(m.label)).append(" |");
  md += "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) md += "---|";
  md += "\n";
  char text[96];
  for (const SweepGroup& g : result.groups) {
    const auto [wall, steps] = trainingCost(g);
    std::snprintf(text, sizeof text, " | %zu | %.3g | %.3g |", g.runs.size(), wall, steps);
    md += "| " + methods.methods[g.scenarioIndex].label + " | " + std::string(backendName(g.backend)) + text;
    for (const MeanSd& m : g.test) {
      if (m.n == 0) {
        md += " – |";
      } else {
        std::snprintf(text, sizeof text, " %.3g ± %.2g |", m.mean, m.sd);
        md += text;
      }
    }
    md += "\n";
  }
  return md;
}

std::string methodsCsv(const MethodsFile& methods, const SweepResult& result) {
  std::string csv = "key,method,scenario,backend,seeds,training_wall_time_s,training_steps";
  for (const SpanMetricInfo& m : kSpanMetrics) csv.append(",").append(m.name).append("_mean,").append(m.name).append("_sd");
  csv += "\n";
  for (const SweepGroup& g : result.groups) {
    const MethodEntry& method = methods.methods[g.scenarioIndex];
    const auto [wall, steps] = trainingCost(g);
    csv += csvField(method.key) + "," + csvField(method.label) + "," + csvField(g.scenario) + "," + std::string(backendName(g.backend)) + "," +
           std::to_string(g.runs.size());
    appendCsvNumber(csv, wall);
    appendCsvNumber(csv, steps);
    for (const MeanSd& m : g.test) {
      appendCsvNumber(csv, m.n > 0 ? m.mean : std::numeric_limits<double>::quiet_NaN());
      appendCsvNumber(csv, m.n > 1 ? m.sd : std::numeric_limits<double>::quiet_NaN());
    }
    csv += "\n";
  }
  return csv;
}

std::vector<std::filesystem::path> writeMethodsPictures(const MethodsFile& methods, const SweepResult& result,
                                                        const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  OffscreenContext context;
  std::vector<Image> charts;
  std::vector<Backend> backends;
  for (const SweepGroup& g : result.groups) {
    if (std::find(backends.begin(), backends.end(), g.backend) == backends.end()) backends.push_back(g.backend);
  }
  const int seeds = result.groups.empty() ? 0 : static_cast<int>(result.groups.front().runs.size());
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
    charts.push_back(renderPlot(context, plot, PlotConfig{900, 420}));
    const std::filesystem::path path = outDir / ("methods_" + std::string(name) + ".png");
    writePng(path, charts.back());
    written.push_back(path);
  }
  writePng(outDir / "methods.png", contactSheet(charts, 1));
  written.push_back(outDir / "methods.png");
  return written;
}

}  // namespace gnplab
