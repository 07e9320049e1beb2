#pragma once
/// What pictures are drawn with and how many, without drawing anything: the options a scenario
/// gives its pictures and the limits the renderer has. Header-only, so that the layers above
/// read and check a scenario's `render` section and keep the traces a picture would show
/// whether or not gnplab is built with its renderer (GNPLAB_WITH_RENDER).
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace gnplab {

/// Largest image side the off-screen renderer draws (OSMESA_MAX_WIDTH/HEIGHT of Mesa's gallium OSMesa).
inline constexpr int kMaxImageSide = 16384;

/// How a trace image is drawn (the scenario keys under `render`).
struct TraceImageConfig {
  double pxPerCm = 4.0;        ///< scale: the 220 × 180 cm pitch is 880 × 720 px at 4
  int widthPx = 0;             ///< if > 0, the image width in pixels: the scale is chosen to fill it
  double dotRadiusPx = 1.5;    ///< radius of a trail dot
  int dotEvery = 1;            ///< draw every n-th row of a trace
  bool grid = true;            ///< 10 cm grid, stronger every 50 cm, with cm ticks
  bool startMarkers = true;    ///< rings at the robot's and the ball's start
  bool finalPose = true;       ///< robot square with heading mark and ball disc at the end
  std::string caption;         ///< a line under the pitch (scenario, backend, controller, seed, steps)
};

/// Which files a picture is written as: the PNG (rasterised by OSMesa), the SVG (vector, for
/// papers: the same shapes, text as text) or both, side by side (fitness.png and fitness.svg).
enum class PictureFormat { Png, Svg, Both };
inline constexpr bool writesPng(PictureFormat f) { return f != PictureFormat::Svg; }
inline constexpr bool writesSvg(PictureFormat f) { return f != PictureFormat::Png; }

/// A plot's size.
struct PlotConfig {
  int widthPx = 800;
  int heightPx = 480;
};

/// The most edges a graph picture is drawn with [ours]. Graphviz's dot layout grows fast with the
/// edges and cannot be stopped once started: measured on a GNP individual, 130 connections lay
/// out in 0.1 s, 370 in 3 s, and a judgment of 1000 thresholds ran for more than 10 minutes.
/// A larger graph is not drawn (its DOT file still is), and `gnplab validate` warns of it.
inline constexpr int kMaxDrawnEdges = 256;

/// The most layers one trace image draws: one colour each (colors::kSeries) and a legend line.
inline constexpr std::size_t kMaxTraceLayers = 8;
/// Which of `count` layers an image draws: all of them, or kMaxTraceLayers evenly spaced from
/// the first to the last (a long training run shows how its behaviour changed).
inline std::vector<std::size_t> shownLayers(std::size_t count) {
  std::vector<std::size_t> out;
  const std::size_t n = std::min(count, kMaxTraceLayers);
  for (std::size_t i = 0; i < n; ++i) out.push_back(n == 1 ? 0 : i * (count - 1) / (n - 1));
  return out;
}

}  // namespace gnplab
