// The SVG writer: every shape, a broken line, escaped text, groups; the same drawing as the PNG.
#include <gtest/gtest.h>

#include <cmath>

#include "render/canvas.hpp"
#include "render/plot.hpp"
#include "render/svg.hpp"

namespace gnplab {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Svg, WritesEveryShapeAndEscapesText) {
  Canvas canvas(100, 50);
  canvas.clear(colors::kWhite);
  canvas.fillRect(10, 20, 0, 5, colors::kBlack);
  canvas.line({0, 0}, {10, 10}, 2.0, colors::kRed);
  const Eigen::Vector2d points[5] = {{0, 0}, {1, 1}, {NAN, NAN}, {2, 2}, {3, 3}};
  canvas.beginGroup("series: a<b");
  canvas.polyline(points, 1.5, colors::kRed);
  canvas.endGroup();
  canvas.disc({5, 5}, 2, Rgba{1, 2, 3, 128});
  canvas.ring({5, 5}, 3, 1, colors::kBlack);
  canvas.text(50, 10, "x < 1 & ±2°", 2.0, colors::kInk, TextAlign::Centre);
  canvas.textVertical(5, 25, "up", 2.0, colors::kInk);
  const std::string svg = toSvg(canvas.finish());
  EXPECT_NE(svg.find("width=\"100\" height=\"50\""), std::string::npos);
  EXPECT_NE(svg.find("<rect x=\"0\" y=\"5\" width=\"10\" height=\"15\" fill=\"#000000\"/>"), std::string::npos) << svg;
  EXPECT_EQ(count(svg, "<polyline"), 2u) << "a NaN point breaks the line";
  EXPECT_NE(svg.find("<g data-group=\"series: a&lt;b\">"), std::string::npos);
  EXPECT_NE(svg.find("fill=\"#010203\" fill-opacity=\"0.5\""), std::string::npos);
  EXPECT_NE(svg.find("fill=\"none\" stroke=\"#000000\" stroke-width=\"1\""), std::string::npos);
  EXPECT_NE(svg.find(">x &lt; 1 &amp; ±2°</text>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"middle\" transform=\"rotate(-90 5 25)\""), std::string::npos);
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
}

TEST(Svg, APlotsLegendCoversNoDataAndGoesAboveWhenEveryCornerWould) {
  LinePlot plot;
  PlotSeries rising{.name = "rising"}, falling{.name = "falling"};
  for (int k = 0; k <= 100; ++k) {
    rising.x.push_back(k), rising.y.push_back(k);
    falling.x.push_back(k), falling.y.push_back(100 - k);
  }
  plot.series = {rising};
  const PlotLayout one(plot, {});
  ASSERT_TRUE(one.legend());
  EXPECT_FALSE(one.legend()->outside);
  EXPECT_LT(one.legend()->x0, 0.5 * (one.left() + one.right())) << "the rising line fills the top right: the legend goes top left";
  plot.series = {rising, falling};  // an X: both top corners and both bottom ones are crossed
  const PlotLayout both(plot, {});
  ASSERT_TRUE(both.legend());
  EXPECT_TRUE(both.legend()->outside);
  EXPECT_LE(both.legend()->y1, both.top());
}

}  // namespace
}  // namespace gnplab
