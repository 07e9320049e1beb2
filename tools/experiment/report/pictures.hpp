#pragma once
/// What the picture writers share (tools/experiment/report/*_pictures.cpp, built with the
/// renderer only): per-window plots, the state-visits map, PNG files.
#include <filesystem>
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/heat_map.hpp"
#include "render/plot.hpp"
#include "tools/experiment/report/run_report.hpp"

namespace gnplab {

/// A per-window plot of a run: its metric, file stem and labels.
struct WindowPlotKind {
  std::size_t metric;      ///< index into kSpanMetrics
  std::string_view fileStem;
  std::string_view title;
  std::string_view yLabel;
};
/// The per-window plots a run writes: mean |angle from ball| (Figures 3.11, 3.13, 4.6) and
/// steps close to a wall (Figure 4.8).
inline constexpr std::array<WindowPlotKind, 2> kWindowPlots{{
    {kBallAngleMetric, "ball_angle", "Mean |angle from ball|", "mean |angle from ball| (deg)"},
    {metricIndex("wall_close_steps"), "wall_close", "Steps close to a wall", "steps near a wall"},
}};
/// A window plot of more windows than this also draws their running mean over kRunningMeanWindows.
inline constexpr std::size_t kSmoothedFromWindows = 60;
inline constexpr std::size_t kRunningMeanWindows = 20;
/// The running mean of a series over kRunningMeanWindows points (centred; shorter at the ends).
PlotSeries runningMeanOf(const PlotSeries& s, std::string name);
/// A metric per window, as one series (and its running mean when there are many).
LinePlot windowMetricPlot(const std::vector<SpanMetrics>& windows, long windowSteps, const std::string& seriesName,
                          const WindowPlotKind& kind);

/// A learned table's coverage as a heat map (q_table_visits.png).
HeatMap stateVisitsMap(const Scenario& scenario, const QTableArtefact& table);
/// Encode an image and write it atomically.
void writePng(const std::filesystem::path& path, const Image& image);
/// Write a drawing as `png` (rasterised on the context) and/or beside it as the same name with
/// .svg, as `format` asks, atomically; appends the files written to `written`.
void writeFigure(OffscreenContext& context, const std::filesystem::path& png, const Drawing& drawing, PictureFormat format,
                 std::vector<std::filesystem::path>& written);
/// The same for a graph in DOT, laid out and drawn by Graphviz (individual.png and .svg).
void writeGraph(const std::filesystem::path& png, const std::string& dot, PictureFormat format, std::vector<std::filesystem::path>& written);


}  // namespace gnplab
