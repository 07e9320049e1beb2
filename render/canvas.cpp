#include "render/canvas.hpp"

#define GL_GLEXT_PROTOTYPES 1  // glBlendFuncSeparate (OpenGL 1.4)
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/font.hpp"
#include "sim/angles.hpp"

namespace gnplab {

double Canvas::fontSizePx(double scale) { return textHeight(scale) / Font::standard().capHeightRatio(); }

double Canvas::textWidth(std::string_view s, double scale) { return Font::standard().width(s, fontSizePx(scale)); }

namespace {

void color(Rgba c) { glColor4ub(c.r, c.g, c.b, c.a); }
void vertex(double x, double y) { glVertex2d(x, y); }
void vertex(const Eigen::Vector2d& p) { glVertex2d(p.x(), p.y()); }

/// Draws shapes with OpenGL 1.x on the bound context.
class GlPainter {
 public:
  void operator()(const shape::Rect& r) {
    color(r.color);
    glBegin(GL_QUADS);
    vertex(r.x0, r.y0);
    vertex(r.x1, r.y0);
    vertex(r.x1, r.y1);
    vertex(r.x0, r.y1);
    glEnd();
  }
  void operator()(const shape::Line& l) { segment(l.a, l.b, l.width, l.color); }
  void operator()(const shape::Polyline& l) {
    const auto& p = l.points;
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (p[i - 1].allFinite() && p[i].allFinite()) {
        segment(p[i - 1], p[i], l.width, l.color);
        if (i + 1 < p.size() && p[i + 1].allFinite()) disc(p[i], 0.5 * l.width, l.color);  // round joints
      }
    }
  }
  void operator()(const shape::Disc& d) { disc(d.centre, d.radius, d.color); }
  void operator()(const shape::Ring& r) {
    const int segments = std::clamp(static_cast<int>(r.radius * 4.0), 12, 96);
    const double r0 = r.radius - 0.5 * r.width, r1 = r.radius + 0.5 * r.width;
    color(r.color);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= segments; ++i) {
      const double t = 2.0 * kPi * i / segments;
      vertex(r.centre.x() + r0 * std::cos(t), r.centre.y() + r0 * std::sin(t));
      vertex(r.centre.x() + r1 * std::cos(t), r.centre.y() + r1 * std::sin(t));
    }
    glEnd();
  }
  void operator()(const shape::Polygon& p) { polygon(p.corners, p.color); }
  void operator()(const shape::Text& t) {
    // The line rasterised by FreeType, drawn as one textured quad tinted with the text's colour.
    const TextBitmap b = Font::standard().rasterise(t.text, t.sizePx);
    if (b.width == 0 || b.height == 0) return;
    const double cap = t.sizePx * Font::standard().capHeightRatio();
    const double advance = Font::standard().width(t.text, t.sizePx);
    const double start = t.align == TextAlign::Left ? 0.0 : t.align == TextAlign::Centre ? -0.5 * advance : -advance;
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, b.width, b.height, 0, GL_ALPHA, GL_UNSIGNED_BYTE, b.alpha.data());
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    // To the baseline's left end, on whole pixels.
    glPushMatrix();
    if (t.vertical) {
      glTranslated(std::round(t.x - 0.5 * cap), std::round(t.top), 0.0);
      glRotated(-90.0, 0.0, 0.0, 1.0);  // y points down: −90° turns the baseline upwards
      glTranslated(std::round(start), std::round(cap), 0.0);
    } else {
      glTranslated(std::round(t.x + start), std::round(t.top + cap), 0.0);
    }
    const double x0 = -b.originX, y0 = -b.originY, x1 = x0 + b.width, y1 = y0 + b.height;
    color(t.color);
    glBegin(GL_QUADS);
    glTexCoord2d(0, 0), vertex(x0, y0);
    glTexCoord2d(1, 0), vertex(x1, y0);
    glTexCoord2d(1, 1), vertex(x1, y1);
    glTexCoord2d(0, 1), vertex(x0, y1);
    glEnd();
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &texture);
  }
  void operator()(const shape::Group&) {}

 private:
  void segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width, Rgba c) {
    const Eigen::Vector2d d = b - a;
    const double length = d.norm();
    if (length == 0.0) return;
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) * (0.5 * width / length);
    const std::vector<Eigen::Vector2d> corners{a + n, b + n, b - n, a - n};
    polygon(corners, c);
  }
  void polygon(const std::vector<Eigen::Vector2d>& corners, Rgba c) {
    color(c);
    glBegin(GL_POLYGON);
    for (const Eigen::Vector2d& p : corners) vertex(p);
    glEnd();
  }
  void disc(const Eigen::Vector2d& centre, double radius, Rgba c) {
    const int segments = std::clamp(static_cast<int>(radius * 4.0), 8, 64);
    color(c);
    glBegin(GL_TRIANGLE_FAN);
    vertex(centre);
    for (int i = 0; i <= segments; ++i) {
      const double t = 2.0 * kPi * i / segments;
      vertex(centre.x() + radius * std::cos(t), centre.y() + radius * std::sin(t));
    }
    glEnd();
    // llvmpipe bins every primitive until a flush: a trail of 10^5 dots would hold ~100 MB of
    // scene memory. Flushing every few thousand dots bounds it at a few MB (measured: 10 M-step
    // run's peak RSS 164 → 97 MB).
    if (++m_discsSinceFlush == kFlushEvery) {
      glFlush();
      m_discsSinceFlush = 0;
    }
  }
  static constexpr int kFlushEvery = 1024;
  int m_discsSinceFlush = 0;
};

void translate(shape::Rect& r, const Eigen::Vector2d& o) {
  r.x0 += o.x(), r.x1 += o.x(), r.y0 += o.y(), r.y1 += o.y();
}
void translate(shape::Line& l, const Eigen::Vector2d& o) { l.a += o, l.b += o; }
void translate(shape::Polyline& l, const Eigen::Vector2d& o) {
  for (Eigen::Vector2d& p : l.points) p += o;
}
void translate(shape::Disc& d, const Eigen::Vector2d& o) { d.centre += o; }
void translate(shape::Ring& r, const Eigen::Vector2d& o) { r.centre += o; }
void translate(shape::Polygon& p, const Eigen::Vector2d& o) {
  for (Eigen::Vector2d& c : p.corners) c += o;
}
void translate(shape::Text& t, const Eigen::Vector2d& o) { t.x += o.x(), t.top += o.y(); }
void translate(shape::Group&, const Eigen::Vector2d&) {}

}  // namespace

Image rasterise(OffscreenContext& context, const Drawing& drawing) {
  const std::lock_guard<std::mutex> lock(context.m_mutex);
  context.bind(drawing.width, drawing.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  // Colours blend over what is below; coverage adds up, so anti-aliased text leaves an opaque PNG.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, drawing.width, drawing.height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const Rgba c = drawing.background;
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  GlPainter painter;
  for (const Shape& s : drawing.shapes) std::visit(painter, s);
  return context.read();
}

Drawing drawingSheet(const std::vector<Drawing>& drawings, int columns, int gapPx, Rgba background) {
  if (drawings.empty() || columns < 1) throw std::invalid_argument("a sheet needs drawings and at least one column");
  int cellW = 0, cellH = 0;
  for (const Drawing& d : drawings) {
    cellW = std::max(cellW, d.width);
    cellH = std::max(cellH, d.height);
  }
  const int n = static_cast<int>(drawings.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  Drawing sheet;
  sheet.width = cols * cellW + (cols + 1) * gapPx;
  sheet.height = rows * cellH + (rows + 1) * gapPx;
  sheet.background = background;
  for (int k = 0; k < n; ++k) {
    const Drawing& d = drawings[static_cast<std::size_t>(k)];
    const Eigen::Vector2d o(gapPx + (k % cols) * (cellW + gapPx), gapPx + (k / cols) * (cellH + gapPx));
    sheet.shapes.emplace_back(shape::Group{"sheet-cell"});
    sheet.shapes.emplace_back(shape::Rect{o.x(), o.y(), o.x() + d.width, o.y() + d.height, d.background});
    for (Shape s : d.shapes) {
      std::visit([&](auto& v) { translate(v, o); }, s);
      sheet.shapes.push_back(std::move(s));
    }
    sheet.shapes.emplace_back(shape::Group{});
  }
  return sheet;
}

}  // namespace gnplab
