#include "render/heat_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/canvas.hpp"
#include "render/color.hpp"

namespace gnplab {

namespace {

constexpr double kText = 2.0;
constexpr double kGap = 8.0;
constexpr double kCellW = 64.0, kCellH = 26.0;
constexpr Rgba kHot{8, 48, 107};             ///< the most visited cell
constexpr Rgba kNever{214, 39, 40};          ///< the outline of a zero cell

}  // namespace

Drawing drawHeatMap(const HeatMap& map) {
  const int rows = static_cast<int>(map.rowLabels.size()), cols = static_cast<int>(map.columnLabels.size());
  if (rows == 0 || cols == 0 || map.values.size() != map.rowLabels.size() * map.columnLabels.size()) {
    throw std::invalid_argument("a heat map's values must fill its grid");
  }
  const auto at = [](const std::vector<std::string>& labels, int i) -> const std::string& { return labels[static_cast<std::size_t>(i)]; };
  double labelW = 0.0;
  for (const std::string& l : map.rowLabels) labelW = std::max(labelW, Canvas::textWidth(l, kText));
  const double textH = Canvas::textHeight(kText);
  const double left = kGap + labelW + kGap, top = kGap + textH + kGap + textH + kGap;
  double textW = Canvas::textWidth(map.title, kText);
  for (const std::string& line : map.caption) textW = std::max(textW, Canvas::textWidth(line, kText));
  textW += 2 * kGap;
  const int width = static_cast<int>(std::ceil(std::max(left + cols * kCellW + kGap, textW)));
  const double lineH = textH + kGap / 2;
  const int height = static_cast<int>(std::ceil(top + rows * kCellH + kGap + static_cast<double>(map.caption.size()) * lineH + kGap));
  Canvas canvas(width, height);
  canvas.clear(colors::kPaper);
  canvas.text(kGap, kGap, map.title, kText, colors::kInk);
  const double maxValue = *std::max_element(map.values.begin(), map.values.end());
  const double scale = std::log1p(std::max(maxValue, 1.0));
  for (int c = 0; c < cols; ++c) {
    canvas.text(left + (c + 0.5) * kCellW, top - textH - kGap / 2, at(map.columnLabels, c), kText, colors::kInk, TextAlign::Centre);
  }
  for (int r = 0; r < rows; ++r) {
    const double y = top + r * kCellH;
    canvas.text(left - kGap, y + (kCellH - textH) / 2, at(map.rowLabels, r), kText, colors::kInk, TextAlign::Right);
    for (int c = 0; c < cols; ++c) {
      const double v = map.values[static_cast<std::size_t>(r * cols + c)];
      const double t = std::log1p(v) / scale;  // 0 … 1, logarithmic: rare states stay visible
      const double x = left + c * kCellW;
      canvas.fillRect(x + 1, y + 1, x + kCellW - 1, y + kCellH - 1, lighten(kHot, 1.0 - 0.9 * t));
      if (v == 0.0) {
        for (double w : {0.0, 1.0}) canvas.line({x + 2 + w, y + 2}, {x + kCellW - 2 - w, y + kCellH - 2}, 1.5, kNever);
      }
      const std::string label = std::to_string(static_cast<long long>(std::llround(v)));
      canvas.text(x + kCellW / 2, y + (kCellH - textH) / 2, label, kText, t > 0.55 ? colors::kWhite : colors::kInk, TextAlign::Centre);
    }
  }
  for (std::size_t i = 0; i < map.caption.size(); ++i) {
    canvas.text(kGap, top + rows * kCellH + kGap + static_cast<double>(i) * lineH, map.caption[i], kText, colors::kInk);
  }
  return canvas.finish();
}

Image renderHeatMap(OffscreenContext& context, const HeatMap& map) { return rasterise(context, drawHeatMap(map)); }

}  // namespace gnplab
