#pragma once
/// An RGBA image in memory, top row first.
#include <cstdint>
#include <vector>

#include "render/color.hpp"

namespace gnplab {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width·height·4 bytes, row-major, top row first

  /// The pixel at column x, row y (y = 0 is the top row).
  Rgba at(int x, int y) const {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

}  // namespace gnplab
