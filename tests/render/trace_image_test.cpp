#include "render/trace_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "render/canvas.hpp"
#include "render/png.hpp"
#include "render/render_error.hpp"

namespace gnplab {

namespace {

/// Robot along y = 40 from x = 20 to 200, ball along y = 140 from x = 200 back to 20.
Trace straightTrace() {
  Trace t;
  for (int k = 0; k <= 180; ++k) {
    t.rows.push_back({k, 20.0 + k, 40.0, 0.0, 1.0, 1.0, 1.0, 200.0 - k, 140.0});
  }
  return t;
}

Rgba pixelAt(const Image& image, const TraceImageLayout& layout, Eigen::Vector2d cm) {
  const Eigen::Vector2d p = layout.toPixel(cm);
  return image.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
}

}  // namespace

TEST(TraceImage, PixelsAreWhereTheTraceSaysAfterAPngRoundTrip) {
  OffscreenContext context;
  const Field field;
  const Trace trace = straightTrace();
  TraceImageConfig options;
  options.caption = "test | kinematic | chase | seed 1 | 180 steps";
  const TraceLayer layer{&trace, "t"};
  const Image image = decodePng(encodePng(renderTraceImage(context, field, {&layer, 1}, options)));
  const TraceImageLayout layout(field, options, 1);
  ASSERT_EQ(image.width, layout.width());
  ASSERT_EQ(image.height, layout.height());
  EXPECT_EQ(image.width, static_cast<int>(std::ceil(field.widthCm * 4 + layout.toPixel({0, 0}).x() + 4 + 8 + 14 + 8)));

  // Robot trail white and ball trail red (the thesis's convention), at trace points.
  EXPECT_EQ(pixelAt(image, layout, {60.0, 40.0}), colors::kWhite);
  EXPECT_EQ(pixelAt(image, layout, {61.0, 40.0}), colors::kWhite);
  EXPECT_EQ(pixelAt(image, layout, {100.0, 140.0}), colors::kRed);
  EXPECT_EQ(pixelAt(image, layout, {101.0, 140.0}), colors::kRed);
  // The pitch between the trails, away from grid lines; the paper outside.
  EXPECT_EQ(pixelAt(image, layout, {55.3, 95.3}), colors::kPitch);
  EXPECT_EQ(image.at(1, 1), colors::kPaper);
  // Grid lines every 10 cm, stronger every 50 cm.
  EXPECT_EQ(pixelAt(image, layout, {50.0, 95.3}), colors::kGridMajor);
  EXPECT_EQ(pixelAt(image, layout, {30.0, 95.3}), colors::kGridMinor);
  // The four walls are bars just outside the pitch.
  const double w = layout.wallThicknessPx();
  const Eigen::Vector2d p00 = layout.toPixel({0, 0}), p11 = layout.toPixel({field.widthCm, field.heightCm});
  EXPECT_EQ(image.at(static_cast<int>(p00.x() + 100), static_cast<int>(p11.y() - 0.5 * w)), colors::kWall);  // Wall 1
  EXPECT_EQ(image.at(static_cast<int>(p11.x() + 0.5 * w), static_cast<int>(p00.y() - 100)), colors::kWall);  // Wall 2
  EXPECT_EQ(image.at(static_cast<int>(p00.x() + 100), static_cast<int>(p00.y() + 0.5 * w)), colors::kWall);  // Wall 3
  EXPECT_EQ(image.at(static_cast<int>(p00.x() - 0.5 * w), static_cast<int>(p00.y() - 100)), colors::kWall);  // Wall 4
  // The final ball is a red 3 cm disc, the final robot a 7.5 cm square in the robot's colour.
  EXPECT_EQ(pixelAt(image, layout, {20.0 + 0.8, 140.0 + 0.8}), colors::kRed);
  EXPECT_EQ(pixelAt(image, layout, {200.0 - 3.0, 40.0 + 3.0}), colors::kWhite);
  EXPECT_EQ(pixelAt(image, layout, {200.0 + 2.5, 40.0}), colors::kPitch) << "the heading mark points along +x";
}

TEST(TraceImage, SeveralTrailsHaveTheirOwnColoursAndALegend) {
  OffscreenContext context;
  const Field field;
  const Trace a = straightTrace();
  Trace b = straightTrace();
  for (TraceRow& r : b.rows) r.robotY = 80.0;
  const TraceLayer layers[] = {{&a, "kinematic"}, {&b, "box2d"}};
  const TraceImageConfig options;
  const Image image = renderTraceImage(context, field, layers, options);
  const TraceImageLayout layout(field, options, 2);
  EXPECT_GT(layout.height(), TraceImageLayout(field, options, 1).height()) << "legend lines below the pitch";
  EXPECT_EQ(pixelAt(image, layout, {60.0, 40.0}), robotTrailColor(0, 2));
  EXPECT_EQ(pixelAt(image, layout, {60.0, 80.0}), robotTrailColor(1, 2));
  EXPECT_NE(robotTrailColor(0, 2), robotTrailColor(1, 2));
  EXPECT_EQ(robotTrailColor(0, 1), colors::kWhite);
  EXPECT_EQ(ballTrailColor(0, 1), colors::kRed);
  // Legend swatches: robot then ball colour of each layer, in the first lines of the footer.
  const double x = layout.toPixel({0, 0}).x();
  const double y0 = layout.footerTop() + 7.0;
  EXPECT_EQ(image.at(static_cast<int>(x + 6), static_cast<int>(y0)), robotTrailColor(0, 2));
  EXPECT_EQ(image.at(static_cast<int>(x + 22), static_cast<int>(y0)), ballTrailColor(0, 2));
  EXPECT_EQ(image.at(static_cast<int>(x + 6), static_cast<int>(y0 + 24)), robotTrailColor(1, 2));
}

TEST(TraceImage, ScaleIsAnOption) {
  const Field field;
  TraceImageConfig small;
  small.pxPerCm = 2.0;
  TraceImageConfig large;
  large.pxPerCm = 8.0;
  const TraceImageLayout a(field, small, 1), b(field, large, 1);
  EXPECT_NEAR((a.toPixel({220, 0}) - a.toPixel({0, 0})).x(), 440.0, 1e-9);
  EXPECT_NEAR((b.toPixel({220, 0}) - b.toPixel({0, 0})).x(), 1760.0, 1e-9);
  EXPECT_NEAR((b.toPixel({0, 0}) - b.toPixel({0, 180})).y(), 1440.0, 1e-9);
  OffscreenContext context;
  const Trace t = straightTrace();
  const TraceLayer layer{&t, ""};
  const Image image = renderTraceImage(context, field, {&layer, 1}, small);
  EXPECT_EQ(image.width, a.width());
  for (const int width : {300, 640, 1234}) {
    TraceImageConfig fixed;
    fixed.widthPx = width;
    const TraceImageLayout layout(field, fixed, 1);
    EXPECT_EQ(layout.width(), width);
    EXPECT_LE(layout.toPixel({220, 0}).x() + layout.wallThicknessPx(), width) << "the pitch fits";
    EXPECT_GT(layout.toPixel({220, 0}).x() + layout.wallThicknessPx(), width - 60) << "and fills the width";
    EXPECT_EQ(renderTraceImage(context, field, {&layer, 1}, fixed).width, width);
  }
}

TEST(TraceImage, ThreadsWithTheirOwnContextsDrawTheSameImage) {
  const Field field;
  const Trace t = straightTrace();
  const TraceLayer layer{&t, ""};
  Image images[2];
  std::thread threads[2];
  for (int i = 0; i < 2; ++i) {
    threads[i] = std::thread([&, i] {
      OffscreenContext context;
      for (int k = 0; k < 3; ++k) images[i] = renderTraceImage(context, field, {&layer, 1}, TraceImageConfig{});
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(images[0].rgba, images[1].rgba);
  // One context shared by two threads is serialised by the canvas lock.
  OffscreenContext shared;
  Image sharedImages[2];
  for (int i = 0; i < 2; ++i) {
    threads[i] = std::thread([&, i] { sharedImages[i] = renderTraceImage(shared, field, {&layer, 1}, TraceImageConfig{}); });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(sharedImages[0].rgba, images[0].rgba);
  EXPECT_EQ(sharedImages[1].rgba, images[0].rgba);
}

TEST(TraceImage, AnImageBeyondTheRendererLimitIsAClearError) {
  OffscreenContext context;
  const Trace t = straightTrace();
  const TraceLayer layer{&t, ""};
  TraceImageConfig options;
  options.pxPerCm = 100.0;
  try {
    (void)renderTraceImage(context, Field{}, {&layer, 1}, options);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("limit of 1 to 16384 px per side"), std::string::npos) << e.what();
  }
  EXPECT_NE(std::string(context.rendererName()), "");
}

TEST(TraceImage, ManyEpisodesAreSampledFromFirstToLast) {
  EXPECT_EQ(shownLayers(0), std::vector<std::size_t>{});
  EXPECT_EQ(shownLayers(3), (std::vector<std::size_t>{0, 1, 2}));
  const std::vector<std::size_t> shown = shownLayers(1000);
  ASSERT_EQ(shown.size(), kMaxTraceLayers);
  EXPECT_EQ(shown.front(), 0u);
  EXPECT_EQ(shown.back(), 999u);
  EXPECT_TRUE(std::is_sorted(shown.begin(), shown.end()));
  EXPECT_EQ(std::adjacent_find(shown.begin(), shown.end()), shown.end()) << "no episode twice";
}

TEST(TraceImage, ALongCaptionBreaksBetweenItsPartsToFitTheImage) {
  const Field field;
  TraceImageConfig options;
  options.pxPerCm = 2.0;
  options.caption = "short";
  const TraceImageLayout one(field, options, 1);
  options.caption = "a_scenario_with_a_long_name | kinematic | fuzzy_rl | seed 1 | 1000000 steps | 8 of 2000 episodes drawn";
  const TraceImageLayout layout(field, options, 1);
  const std::vector<std::string> lines = layout.captionLines(options.caption);
  ASSERT_GT(lines.size(), 1u);
  std::string joined;
  for (const std::string& l : lines) {
    EXPECT_LE(Canvas::textWidth(l, 2.0), layout.width() - layout.toPixel({0.0, 0.0}).x()) << l;
    joined += (joined.empty() ? "" : " | ") + l;
  }
  EXPECT_EQ(joined, options.caption) << "nothing lost";
  EXPECT_GT(layout.height(), one.height()) << "the footer has room for every line";
}

}  // namespace gnplab
