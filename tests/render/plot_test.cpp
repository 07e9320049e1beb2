#include "render/plot.hpp"

#include <gtest/gtest.h>

#include "render/canvas.hpp"

namespace gnplab {

TEST(PlotAxis, NiceTicks) {
  PlotAxis a = niceAxis(0.0, 600.0);
  EXPECT_EQ(a.lo, 0.0);
  EXPECT_EQ(a.hi, 600.0);
  EXPECT_EQ(a.step, 200.0);
  a = niceAxis(0.3, 13.28);
  EXPECT_EQ(a.lo, 0.0);
  EXPECT_EQ(a.hi, 15.0);
  EXPECT_EQ(a.step, 5.0);
  a = niceAxis(-0.013, 0.042);  // raw step 0.011 → 0.02
  EXPECT_NEAR(a.step, 0.02, 1e-15);
  EXPECT_NEAR(a.lo, -0.02, 1e-15);
  EXPECT_NEAR(a.hi, 0.06, 1e-15);
  a = niceAxis(5.0, 5.0);  // a flat series still gets an axis
  EXPECT_LT(a.lo, 5.0);
  EXPECT_GT(a.hi, 5.0);
  EXPECT_EQ(tickLabel(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(tickLabel(200.0, 200.0), "200");
  EXPECT_EQ(tickLabel(-1e-17, 0.01), "0.00");
}

TEST(Plot, SeriesPassThroughTheirPointsWithMarkersAndLegend) {
  LinePlot plot;
  plot.title = "fitness";
  plot.xLabel = "generation";
  plot.yLabel = "fitness";
  plot.series.push_back({.name = "best", .x = {0, 10, 20, 30}, .y = {100, 250, 260, 300}, .points = true});
  plot.series.push_back({.name = "mean", .x = {0, 10, 20, 30}, .y = {50, 80, 120, 130}});
  plot.markers.push_back({10.0, "HC"});
  OffscreenContext context;
  const PlotConfig options;
  const Image image = renderPlot(context, plot, options);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 480);
  const PlotLayout layout(plot, options);
  const auto at = [&](Eigen::Vector2d p) { return image.at(static_cast<int>(p.x()), static_cast<int>(p.y())); };
  // The inner points of both series (the end points sit on the frame), and mid-segment.
  for (std::size_t k = 1; k < 3; ++k) {
    EXPECT_EQ(at(layout.toPixel(plot.series[0].x[k], plot.series[0].y[k])), seriesColor(plot, 0)) << k;
    EXPECT_EQ(at(layout.toPixel(plot.series[1].x[k], plot.series[1].y[k])), seriesColor(plot, 1)) << k;
  }
  EXPECT_EQ(at(layout.toPixel(25.0, 280.0)), seriesColor(plot, 0));
  EXPECT_NE(seriesColor(plot, 0), seriesColor(plot, 1));
  // The background of the plot area, and the marker's dashed line at x = 10.
  EXPECT_EQ(at(layout.toPixel(15.0, 200.0) + Eigen::Vector2d(3, 3)), colors::kWhite);
  const Eigen::Vector2d marker = layout.toPixel(10.0, 0.0);
  EXPECT_EQ(image.at(static_cast<int>(marker.x()), static_cast<int>(layout.top() + 2)), colors::kMarker);
  // Axis ticks cover the data.
  EXPECT_LE(layout.yAxis().lo, 50.0);
  EXPECT_GE(layout.yAxis().hi, 300.0);
}

TEST(Plot, ADotPlotOfCategoriesDrawsErrorBarsAndNoLines) {
  LinePlot plot;
  plot.xCategories = {"2a", "2b", "GNP"};
  PlotSeries s{.name = "kinematic", .x = {0, 1, 2}, .y = {10, 30, 20}};
  s.lines = false;
  s.yError = {2, 5, 1};
  plot.series.push_back(s);
  OffscreenContext context;
  const PlotConfig options;
  const Image image = renderPlot(context, plot, options);
  const PlotLayout layout(plot, options);
  const auto at = [&](double x, double y) {
    const Eigen::Vector2d p = layout.toPixel(x, y);
    return image.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  EXPECT_EQ(layout.xAxis().lo, -0.5);
  EXPECT_EQ(layout.xAxis().hi, 2.5);
  EXPECT_GE(layout.yAxis().hi, 35.0);  // the error bar is inside the axis
  EXPECT_EQ(at(1.0, 30.0), seriesColor(plot, 0));   // the dot
  EXPECT_EQ(at(1.0, 34.0), seriesColor(plot, 0));   // its error bar
  EXPECT_NE(at(0.5, 20.0), seriesColor(plot, 0));   // no line between the dots
}

TEST(Plot, CsvHoldsTheDataBehindThePlot) {
  LinePlot plot;
  plot.series.push_back({.name = "a,b", .x = {1, 2}, .y = {0.5, 0.25}});
  plot.markers.push_back({1.5, "hill climbing"});
  EXPECT_EQ(plotCsv(plot), "series,x,y\n\"a,b\",1,0.5\n\"a,b\",2,0.25\nmarker:hill climbing,1.5,\n");
}

}  // namespace gnplab

namespace gnplab {

TEST(Canvas, LongLabelsKeepTheirLastGlyph) {
  // "20000" once overflowed the glyph buffer and lost its last '0'.
  OffscreenContext context;
  const double scale = 2.0;
  for (const std::string label : {"20000", "88888888", "WWWWWWWWWWWW"}) {
    const int width = static_cast<int>(Canvas::textWidth(label, scale)) + 20;
    Canvas canvas(width, 40);
    canvas.clear(colors::kWhite);
    canvas.text(10, 10, label, scale, colors::kBlack);
    const Image image = rasterise(context, canvas.finish());
    const int glyph = static_cast<int>(Canvas::textWidth(label.substr(0, label.size() - 1), scale));
    int ink = 0;  // dark pixels in the last glyph's columns
    for (int y = 0; y < image.height; ++y) {
      for (int x = 10 + glyph; x < image.width; ++x) ink += image.at(x, y).r < 128 ? 1 : 0;
    }
    EXPECT_GT(ink, 8) << label;
  }
}

}  // namespace gnplab

namespace gnplab {

TEST(Plot, AntiAliasedTextLeavesEveryPixelOpaque) {
  // Text edges blend their colour over the paper, and their coverage adds up to full alpha.
  OffscreenContext context;
  LinePlot plot;
  plot.title = "an anti-aliased title";
  plot.series = {PlotSeries{.name = "a", .x = {0, 1}, .y = {0, 1}}};
  const Image image = renderPlot(context, plot);
  int translucent = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) translucent += image.at(x, y).a != 255 ? 1 : 0;
  }
  EXPECT_EQ(translucent, 0);
}

}  // namespace gnplab
