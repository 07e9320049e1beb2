#pragma once
/// 2-D drawing in pixels, with the origin at the top-left corner and y pointing down (image
/// coordinates). A Canvas records shapes into a Drawing; the Drawing is then rasterised headless
/// by OSMesa (`rasterise`, a PNG's pixels) or written as SVG (render/svg.hpp): one picture, the
/// same content in both. A line's width and a dot's radius are exact in pixels; text is DejaVu
/// Sans (render/font.hpp), anti-aliased.
#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "render/color.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"

namespace gnplab {

enum class TextAlign { Left, Centre, Right };

namespace shape {
struct Rect { double x0 = 0, y0 = 0, x1 = 0, y1 = 0; Rgba color{}; };
struct Line { Eigen::Vector2d a{0, 0}, b{0, 0}; double width = 1; Rgba color{}; };
/// Connected segments with round joints; a point with a NaN coordinate breaks the line.
struct Polyline { std::vector<Eigen::Vector2d> points{}; double width = 1; Rgba color{}; };
struct Disc { Eigen::Vector2d centre{0, 0}; double radius = 1; Rgba color{}; };
struct Ring { Eigen::Vector2d centre{0, 0}; double radius = 1, width = 1; Rgba color{}; };
struct Polygon { std::vector<Eigen::Vector2d> corners{}; Rgba color{}; };
/// A line of text: its capitals' top edge at `top`, aligned on x, in DejaVu Sans of `sizePx`;
/// `vertical`: turned 90° counter-clockwise (reading upwards) and centred on (x, top).
struct Text { double x = 0, top = 0; std::string text{}; double sizePx = 12; Rgba color{}; TextAlign align = TextAlign::Left; bool vertical = false; };
/// The start (`name` not empty) or end of a named group of shapes: an SVG <g data-group="NAME">
/// (e.g. one series of a plot, so that a reader of the SVG finds its points).
struct Group { std::string name{}; };
}  // namespace shape

using Shape = std::variant<shape::Rect, shape::Line, shape::Polyline, shape::Disc, shape::Ring, shape::Polygon, shape::Text, shape::Group>;

/// A picture as shapes, in drawing order over a background.
struct Drawing {
  int width = 0, height = 0;
  Rgba background = colors::kPaper;
  std::vector<Shape> shapes;
};

class Canvas {
 public:
  Canvas(int width, int height) { m_drawing.width = width, m_drawing.height = height; }

  int width() const { return m_drawing.width; }
  int height() const { return m_drawing.height; }

  void clear(Rgba c) {
    m_drawing.background = c;
    m_drawing.shapes.clear();
  }
  /// Axis-aligned filled rectangle between two corners.
  void fillRect(double x0, double y0, double x1, double y1, Rgba c) { add(shape::Rect{x0, y0, x1, y1, c}); }
  /// A straight segment of the given width.
  void line(Eigen::Vector2d a, Eigen::Vector2d b, double width, Rgba c) { add(shape::Line{a, b, width, c}); }
  /// Connected segments with round joints; a point with a NaN coordinate breaks the line.
  void polyline(std::span<const Eigen::Vector2d> points, double width, Rgba c) {
    add(shape::Polyline{{points.begin(), points.end()}, width, c});
  }
  void disc(Eigen::Vector2d centre, double radius, Rgba c) { add(shape::Disc{centre, radius, c}); }
  void ring(Eigen::Vector2d centre, double radius, double width, Rgba c) { add(shape::Ring{centre, radius, width, c}); }
  /// A filled convex polygon.
  void convexPolygon(std::span<const Eigen::Vector2d> corners, Rgba c) { add(shape::Polygon{{corners.begin(), corners.end()}, c}); }
  /// Text with its capitals' top edge at y. `scale` sets the size: capitals 7 × scale pixels tall.
  void text(double x, double y, std::string_view s, double scale, Rgba c, TextAlign align = TextAlign::Left) {
    add(shape::Text{x, y, std::string(s), fontSizePx(scale), c, align, false});
  }
  /// Text turned 90° counter-clockwise (reading bottom to top), centred on (x, y).
  void textVertical(double x, double y, std::string_view s, double scale, Rgba c) {
    add(shape::Text{x, y, std::string(s), fontSizePx(scale), c, TextAlign::Centre, true});
  }
  /// Start a named group of the shapes that follow (an SVG <g class="name">); end it with endGroup().
  void beginGroup(std::string name) { add(shape::Group{std::move(name)}); }
  void endGroup() { add(shape::Group{}); }

  /// Width in pixels of a line of text at a scale.
  static double textWidth(std::string_view s, double scale);
  /// Height in pixels of capital letters at a scale.
  static double textHeight(double scale) { return 7.0 * scale; }
  /// The font size in pixels whose capitals are textHeight(scale) tall.
  static double fontSizePx(double scale);

  /// The shapes drawn.
  Drawing finish() { return std::move(m_drawing); }

 private:
  template <typename T>
  void add(T&& s) {
    m_drawing.shapes.emplace_back(std::forward<T>(s));
  }
  Drawing m_drawing;
};

/// The drawing rasterised by OSMesa. Throws RenderError.
Image rasterise(OffscreenContext& context, const Drawing& drawing);

/// Drawings tiled on one page, row by row, each in a cell as large as the largest, `gapPx` apart
/// (a contact sheet: Figures 4.9–4.16 at a glance). Throws std::invalid_argument without drawings or with columns < 1.
Drawing drawingSheet(const std::vector<Drawing>& drawings, int columns, int gapPx = 12, Rgba background = colors::kPaper);

}  // namespace gnplab
