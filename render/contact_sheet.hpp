#pragma once
/// A contact sheet: several images tiled on one page, row by row (Figures 4.9–4.16 at a glance).
#include <vector>

#include "render/color.hpp"
#include "render/image.hpp"

namespace gnplab {

/// The images in rows of `columns`, each in a cell as large as the largest, `gapPx` apart.
/// Throws std::invalid_argument without images or with columns < 1.
Image contactSheet(const std::vector<Image>& images, int columns, int gapPx = 12, Rgba background = colors::kPaper);

}  // namespace gnplab
