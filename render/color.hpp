#pragma once
/// 8-bit RGBA colours and the palettes of gnplab's figures.
#include <array>
#include <cstdint>

namespace gnplab {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend constexpr bool operator==(const Rgba&, const Rgba&) = default;
};

namespace colors {
inline constexpr Rgba kWhite{255, 255, 255};
inline constexpr Rgba kBlack{0, 0, 0};
inline constexpr Rgba kRed{230, 40, 40};            ///< the thesis's ball trail
inline constexpr Rgba kPitch{24, 70, 38};           ///< dark green pitch
inline constexpr Rgba kGridMinor{36, 88, 52};       ///< every 10 cm
inline constexpr Rgba kGridMajor{58, 116, 76};      ///< every 50 cm
inline constexpr Rgba kWall{80, 80, 80};
inline constexpr Rgba kPaper{250, 250, 250};        ///< figure background
inline constexpr Rgba kInk{30, 30, 30};             ///< text and axes
inline constexpr Rgba kPlotGrid{225, 225, 225};
inline constexpr Rgba kMarker{150, 150, 150};

/// Distinct series colours (Tableau 10), for plots and for several trails in one image.
inline constexpr std::array<Rgba, 8> kSeries{{{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                                              {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207}}};
}  // namespace colors

/// A colour mixed towards white by t in [0, 1].
constexpr Rgba lighten(Rgba c, double t) {
  const auto mix = [t](std::uint8_t v) { return static_cast<std::uint8_t>(v + (255 - v) * t + 0.5); };
  return {mix(c.r), mix(c.g), mix(c.b), c.a};
}

}  // namespace gnplab
