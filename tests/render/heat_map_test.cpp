#include "render/heat_map.hpp"

#include <gtest/gtest.h>

#include "render/color.hpp"
#include "render/canvas.hpp"

namespace gnplab {

TEST(HeatMap, CellsShadeWithTheValueAndZeroCellsAreCrossed) {
  HeatMap map;
  map.title = "visits";
  map.rowLabels = {"NEAR", "FAR"};
  map.columnLabels = {"L", "R"};
  map.values = {0, 10, 100, 1000};
  map.caption = {"1 of 4 states never visited"};
  OffscreenContext context;
  const Image image = renderHeatMap(context, map);
  ASSERT_GT(image.width, 100);
  // Count the red of the zero cell's cross and the darkness of the fullest cell over the image.
  long red = 0, darkest = 255 * 3;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba p = image.at(x, y);
      if (p.r > 180 && p.g < 80 && p.b < 80) ++red;
      darkest = std::min(darkest, static_cast<long>(p.r) + p.g + p.b);
    }
  }
  EXPECT_GT(red, 50) << "the zero cell is crossed in red";
  EXPECT_LT(darkest, 3 * 80) << "the largest value is a dark cell";
  map.values.pop_back();
  EXPECT_THROW(renderHeatMap(context, map), std::invalid_argument);
}

TEST(DrawingSheet, TilesDrawingsRowByRow) {
  const auto solid = [](int w, int h, Rgba c) {
    Canvas canvas(w, h);
    canvas.clear(c);
    return canvas.finish();
  };
  OffscreenContext context;
  const Image sheet = rasterise(context, drawingSheet({solid(10, 8, colors::kRed), solid(6, 6, colors::kBlack), solid(10, 8, colors::kWhite)}, 2, 2));
  EXPECT_EQ(sheet.width, 2 * 10 + 3 * 2);
  EXPECT_EQ(sheet.height, 2 * 8 + 3 * 2);
  EXPECT_EQ(sheet.at(2, 2), colors::kRed);                 // first cell, top-left
  EXPECT_EQ(sheet.at(2 + 10 + 2, 2), colors::kBlack);      // second cell
  EXPECT_EQ(sheet.at(2 + 10 + 2 + 7, 2), colors::kPaper);  // beyond the smaller drawing
  EXPECT_EQ(sheet.at(2, 2 + 8 + 2), colors::kWhite);       // second row
  EXPECT_THROW(drawingSheet({}, 2), std::invalid_argument);
}

}  // namespace gnplab
