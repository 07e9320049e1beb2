#pragma once
/// PNG encoding and decoding with libpng, in memory.
#include <cstdint>
#include <span>
#include <vector>

#include "render/image.hpp"

namespace gnplab {

/// The image as PNG bytes (8-bit RGBA). Throws RenderError.
std::vector<std::uint8_t> encodePng(const Image& image);
/// A PNG decoded to 8-bit RGBA, whatever its colour type. Throws RenderError.
Image decodePng(std::span<const std::uint8_t> bytes);

}  // namespace gnplab
