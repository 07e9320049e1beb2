#pragma once
/// 2-D drawing on an off-screen context, in pixels with the origin at the top-left
/// corner and y pointing down (image coordinates). Shapes are filled polygons, so a
/// line's width and a dot's radius are exact in pixels.
#include <Eigen/Core>
#include <mutex>
#include <span>
#include <string_view>

#include "render/color.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"

namespace gnplab {

enum class TextAlign { Left, Centre, Right };

class Canvas {
 public:
  /// Start a width × height frame on the context (locked until the canvas is gone).
  Canvas(OffscreenContext& context, int width, int height);
  ~Canvas() = default;
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return m_width; }
  int height() const { return m_height; }

  void clear(Rgba c);
  /// Axis-aligned filled rectangle between two corners.
  void fillRect(double x0, double y0, double x1, double y1, Rgba c);
  /// A straight segment of the given width.
  void line(Eigen::Vector2d a, Eigen::Vector2d b, double width, Rgba c);
  /// Connected segments; a point with a NaN coordinate breaks the line.
  void polyline(std::span<const Eigen::Vector2d> points, double width, Rgba c);
  /// A filled disc.
  void disc(Eigen::Vector2d centre, double radius, Rgba c);
  /// A circle outline.
  void ring(Eigen::Vector2d centre, double radius, double width, Rgba c);
  /// A filled convex polygon.
  void convexPolygon(std::span<const Eigen::Vector2d> corners, Rgba c);

  /// Text with its top edge at y, in stb_easy_font's 7-pixel glyphs scaled by `scale`.
  /// Characters outside printable ASCII are drawn as '?'.
  void text(double x, double y, std::string_view s, double scale, Rgba c, TextAlign align = TextAlign::Left);
  /// Text rotated 90° counter-clockwise (reading bottom to top), centred on (x, y).
  void textVertical(double x, double y, std::string_view s, double scale, Rgba c);
  /// Width in pixels of a line of text at a scale.
  static double textWidth(std::string_view s, double scale);
  /// Height in pixels of capital letters at a scale.
  static double textHeight(double scale) { return 7.0 * scale; }

  /// The finished image.
  Image finish();

 private:
  void drawText(std::string_view s, double scale, Rgba c);

  OffscreenContext& m_context;
  std::unique_lock<std::mutex> m_lock;
  int m_width;
  int m_height;
  static constexpr int kFlushEvery = 1024;
  int m_primitivesSinceFlush = 0;
};

}  // namespace gnplab
