#pragma once
/// Line plots: title, axis labels, numbered ticks, several series with a legend, optional
/// point markers and vertical event markers (e.g. the generations where hill climbing ran).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/color.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"
#include "render/picture_config.hpp"

namespace gnplab {

struct PlotSeries {
  std::string name{};
  std::vector<double> x{};
  std::vector<double> y{};
  bool points = false;         ///< draw a dot at every point as well as the line
  std::optional<Rgba> color{};  ///< default: the series palette in order
  bool lines = true;           ///< join the points (false: a dot plot)
  std::vector<double> yError{};  ///< if given, a bar of ± yError[k] at each point (e.g. one standard deviation)
};

/// A vertical line at an x value, labelled at the top.
struct PlotMarker {
  double x = 0.0;
  std::string label;
};

struct LinePlot {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  std::optional<double> xMin, xMax, yMin, yMax;  ///< fixed axis ends; default: from the data
  /// A categorical x axis: category k at x = k, labelled with its name (series then give x = k,
  /// or k plus a small offset to set several series side by side).
  std::vector<std::string> xCategories;
};

/// A numbered axis: from lo to hi with ticks every step.
struct PlotAxis {
  double lo = 0.0, hi = 1.0, step = 0.2;
};

/// "Nice" ticks (1, 2 or 5 × 10^k) covering [lo, hi].
PlotAxis niceAxis(double lo, double hi, int targetTicks = 6);
/// The text of a tick value with as many decimals as the step needs.
std::string tickLabel(double value, double step);

/// Where a plot's legend goes: the first of the plot area's corners (top right, top left,
/// bottom right, bottom left) where it covers no point or line of the data, its entries one
/// under the other; if every corner would, above the plot area (which is lowered for it), its
/// entries side by side in as many rows as they need.
struct LegendBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool outside = false;
  std::vector<Eigen::Vector2d> entries;  ///< the top-left corner of each series' entry
};

/// Where things land in a plot image. Pixel coordinates: origin top-left, y down.
class PlotLayout {
 public:
  PlotLayout(const LinePlot& plot, const PlotConfig& options);
  Eigen::Vector2d toPixel(double x, double y) const;
  const PlotAxis& xAxis() const { return m_x; }
  const PlotAxis& yAxis() const { return m_y; }
  double left() const { return m_left; }
  double right() const { return m_right; }
  double top() const { return m_top; }
  double bottom() const { return m_bottom; }
  /// The legend's box, if the plot has a legend (more than one series, or one with a name).
  const std::optional<LegendBox>& legend() const { return m_legend; }

 private:
  /// Whether a box covers a point or a line of the data.
  bool coversData(const LinePlot& plot, const LegendBox& box) const;

  PlotAxis m_x, m_y;
  double m_left, m_right, m_top, m_bottom;
  std::optional<LegendBox> m_legend;
};

/// The colour series i is drawn in.
Rgba seriesColor(const LinePlot& plot, std::size_t i);

/// The plot as a drawing (each series a group named "series: NAME").
Drawing drawPlot(const LinePlot& plot, const PlotConfig& options = {});
/// The same drawn by OSMesa. Throws RenderError.
Image renderPlot(OffscreenContext& context, const LinePlot& plot, const PlotConfig& options = {});

/// The data behind a plot as CSV: series,x,y (one row per point), then marker rows.
std::string plotCsv(const LinePlot& plot);

}  // namespace gnplab
