#include "render/contact_sheet.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace gnplab {

Image contactSheet(const std::vector<Image>& images, int columns, int gapPx, Rgba background) {
  if (images.empty() || columns < 1) throw std::invalid_argument("a contact sheet needs images and at least one column");
  int cellW = 0, cellH = 0;
  for (const Image& i : images) {
    cellW = std::max(cellW, i.width);
    cellH = std::max(cellH, i.height);
  }
  const int n = static_cast<int>(images.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  Image sheet;
  sheet.width = cols * cellW + (cols + 1) * gapPx;
  sheet.height = rows * cellH + (rows + 1) * gapPx;
  sheet.rgba.resize(4 * static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height));
  for (std::size_t p = 0; p < sheet.rgba.size(); p += 4) {
    sheet.rgba[p] = background.r;
    sheet.rgba[p + 1] = background.g;
    sheet.rgba[p + 2] = background.b;
    sheet.rgba[p + 3] = background.a;
  }
  for (int k = 0; k < n; ++k) {
    const Image& img = images[static_cast<std::size_t>(k)];
    const int x0 = gapPx + (k % cols) * (cellW + gapPx), y0 = gapPx + (k / cols) * (cellH + gapPx);
    for (int y = 0; y < img.height; ++y) {
      const std::size_t from = 4 * static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width);
      const std::size_t to = 4 * (static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(sheet.width) + static_cast<std::size_t>(x0));
      std::memcpy(sheet.rgba.data() + to, img.rgba.data() + from, 4 * static_cast<std::size_t>(img.width));
    }
  }
  return sheet;
}

}  // namespace gnplab
