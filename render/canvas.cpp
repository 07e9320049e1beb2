#include "render/canvas.hpp"

#include <GL/gl.h>
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/angles.hpp"

namespace gnplab {

namespace {

void color(Rgba c) { glColor4ub(c.r, c.g, c.b, c.a); }
void vertex(double x, double y) { glVertex2d(x, y); }

/// The text with unprintable characters replaced, as stb_easy_font indexes its table by c − 32.
std::string printable(std::string_view s) {
  std::string out(s);
  for (char& ch : out) {
    if (ch < 32 || ch > 126) ch = '?';
  }
  return out;
}

}  // namespace

Canvas::Canvas(OffscreenContext& context, int width, int height)
    : m_context(context), m_lock(context.m_mutex), m_width(width), m_height(height) {
  m_context.bind(width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void Canvas::clear(Rgba c) {
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Canvas::fillRect(double x0, double y0, double x1, double y1, Rgba c) {
  color(c);
  glBegin(GL_QUADS);
  vertex(x0, y0);
  vertex(x1, y0);
  vertex(x1, y1);
  vertex(x0, y1);
  glEnd();
}

void Canvas::line(Eigen::Vector2d a, Eigen::Vector2d b, double width, Rgba c) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (length == 0.0) return;
  const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) * (0.5 * width / length);
  const Eigen::Vector2d corners[4] = {a + n, b + n, b - n, a - n};
  convexPolygon(corners, c);
}

void Canvas::polyline(std::span<const Eigen::Vector2d> points, double width, Rgba c) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (points[i - 1].allFinite() && points[i].allFinite()) {
      line(points[i - 1], points[i], width, c);
      if (i + 1 < points.size() && points[i + 1].allFinite()) disc(points[i], 0.5 * width, c);  // round joints
    }
  }
}

void Canvas::disc(Eigen::Vector2d centre, double radius, Rgba c) {
  const int segments = std::clamp(static_cast<int>(radius * 4.0), 8, 64);
  color(c);
  glBegin(GL_TRIANGLE_FAN);
  vertex(centre.x(), centre.y());
  for (int i = 0; i <= segments; ++i) {
    const double t = 2.0 * kPi * i / segments;
    vertex(centre.x() + radius * std::cos(t), centre.y() + radius * std::sin(t));
  }
  glEnd();
  // llvmpipe bins every primitive until a flush: a trail of 10^5 dots would hold ~100 MB of
  // scene memory. Flushing every few thousand dots bounds it at a few MB (measured: 10 M-step
  // run's peak RSS 164 → 97 MB).
  if (++m_primitivesSinceFlush == kFlushEvery) {
    glFlush();
    m_primitivesSinceFlush = 0;
  }
}

void Canvas::ring(Eigen::Vector2d centre, double radius, double width, Rgba c) {
  const int segments = std::clamp(static_cast<int>(radius * 4.0), 12, 96);
  const double r0 = radius - 0.5 * width, r1 = radius + 0.5 * width;
  color(c);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= segments; ++i) {
    const double t = 2.0 * kPi * i / segments;
    vertex(centre.x() + r0 * std::cos(t), centre.y() + r0 * std::sin(t));
    vertex(centre.x() + r1 * std::cos(t), centre.y() + r1 * std::sin(t));
  }
  glEnd();
}

void Canvas::convexPolygon(std::span<const Eigen::Vector2d> corners, Rgba c) {
  color(c);
  glBegin(GL_POLYGON);
  for (const Eigen::Vector2d& p : corners) vertex(p.x(), p.y());
  glEnd();
}

double Canvas::textWidth(std::string_view s, double scale) {
  std::string t = printable(s);
  // stb_easy_font counts the trailing one-pixel gap of the last glyph; drop it.
  return t.empty() ? 0.0 : (stb_easy_font_width(t.data()) - 1) * scale;
}

void Canvas::drawText(std::string_view s, double scale, Rgba c) {
  std::string t = printable(s);
  // stb_easy_font's "~270 bytes a character" is an average: "20000" overflowed 300 bytes a
  // character and lost its last glyph. A quad is 64 bytes and no glyph has more than 16.
  std::vector<char> quads(64 * 16 * (t.size() + 1));
  const int count = stb_easy_font_print(0.0f, 0.0f, t.data(), nullptr, quads.data(), static_cast<int>(quads.size()));
  glPushMatrix();
  glScaled(scale, scale, 1.0);
  color(c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 16, quads.data());
  glDrawArrays(GL_QUADS, 0, count * 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopMatrix();
}

void Canvas::text(double x, double y, std::string_view s, double scale, Rgba c, TextAlign align) {
  const double w = textWidth(s, scale);
  const double left = align == TextAlign::Left ? x : align == TextAlign::Centre ? x - 0.5 * w : x - w;
  glPushMatrix();
  glTranslated(std::round(left), std::round(y), 0.0);
  drawText(s, scale, c);
  glPopMatrix();
}

void Canvas::textVertical(double x, double y, std::string_view s, double scale, Rgba c) {
  const double w = textWidth(s, scale);
  glPushMatrix();
  glTranslated(std::round(x - 0.5 * textHeight(scale)), std::round(y + 0.5 * w), 0.0);
  glRotated(-90.0, 0.0, 0.0, 1.0);  // y points down: −90° turns the baseline upwards
  drawText(s, scale, c);
  glPopMatrix();
}

Image Canvas::finish() { return m_context.read(); }

}  // namespace gnplab
