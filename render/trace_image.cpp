#include "render/trace_image.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/canvas.hpp"
#include "sim/angles.hpp"

namespace gnplab {

namespace {

constexpr double kText = 2.0;  // text scale: 14 px capitals
constexpr double kGap = 8.0;
constexpr double kLine = 12.0 * kText;  // a text line's advance

double tickLabelWidth(const Field& f) {
  return Canvas::textWidth(std::to_string(static_cast<int>(std::max(f.widthCm, f.heightCm))), kText);
}

}  // namespace

std::vector<std::string> TraceImageLayout::captionLines(const std::string& caption) const {
  // Break at the " | " between the caption's parts, as few lines as the width allows.
  std::vector<std::string> lines;
  const double room = m_width - m_left;
  std::size_t from = 0;
  while (from < caption.size()) {
    std::size_t end = caption.size();
    while (Canvas::textWidth(std::string_view(caption).substr(from, end - from), kText) > room) {
      const std::size_t cut = caption.rfind(" | ", end - 1);
      if (cut == std::string::npos || cut <= from) break;  // one part wider than the image: keep it whole
      end = cut;
    }
    lines.push_back(caption.substr(from, end - from));
    from = end == caption.size() ? end : end + 3;
  }
  return lines;
}

TraceImageLayout::TraceImageLayout(const Field& field, const TraceImageConfig& options, int layerCount)
    : m_field(field), m_scale(options.pxPerCm) {
  const double textH = Canvas::textHeight(kText);
  const double ticks = options.grid ? tickLabelWidth(field) + kGap : 0.0;
  const auto margins = [&](double scale) {
    m_wall = std::max(4.0, 0.8 * scale);
    m_left = std::ceil(kGap + textH + kGap + ticks + m_wall);  // whole pixels: grid lines land on pixel rows
    return m_left + m_wall + kGap + textH + kGap;               // left + right
  };
  if (options.widthPx > 0) {
    // The scale that fills the requested width: the margins grow with the wall bars, so
    // iterate (it settles in two or three rounds) and keep the largest scale that fits.
    for (int i = 0; i < 4; ++i) m_scale = std::max(0.05, (options.widthPx - margins(m_scale)) / field.widthCm);
    while (m_scale > 0.05 && margins(m_scale) + field.widthCm * m_scale > options.widthPx) m_scale *= 0.999;
  }
  const double right = margins(m_scale) - m_left;
  m_top = std::ceil(kGap + textH + kGap + m_wall);
  const double pitchBottom = m_top + field.heightCm * m_scale;
  m_footerTop = pitchBottom + m_wall + kGap + (options.grid ? textH + kGap : 0.0) + textH + kGap;
  m_width = options.widthPx > 0 ? options.widthPx : static_cast<int>(std::ceil(m_left + field.widthCm * m_scale + right));
  const int footerLines = static_cast<int>(captionLines(options.caption).size()) + (layerCount > 1 ? layerCount : 0);
  m_height = static_cast<int>(std::ceil(m_footerTop + footerLines * kLine + kGap));
}

Rgba robotTrailColor(int layer, int layerCount) {
  return layerCount <= 1 ? colors::kWhite : colors::kSeries[static_cast<std::size_t>(layer) % colors::kSeries.size()];
}

Rgba ballTrailColor(int layer, int layerCount) {
  return layerCount <= 1 ? colors::kRed : lighten(robotTrailColor(layer, layerCount), 0.55);
}

Image renderTraceImage(OffscreenContext& context, const Field& field, std::span<const TraceLayer> layers,
                       const TraceImageConfig& options) {
  return rasterise(context, drawTraceImage(field, layers, options));
}

Drawing drawTraceImage(const Field& field, std::span<const TraceLayer> layers, const TraceImageConfig& options) {
  const int n = static_cast<int>(layers.size());
  const TraceImageLayout layout(field, options, n);
  Canvas canvas(layout.width(), layout.height());
  canvas.clear(colors::kPaper);

  const Eigen::Vector2d p00 = layout.toPixel({0.0, 0.0});
  const Eigen::Vector2d p11 = layout.toPixel({field.widthCm, field.heightCm});
  const double w = layout.wallThicknessPx();
  const double textH = Canvas::textHeight(kText);

  // Pitch, grid, walls.
  canvas.fillRect(p00.x(), p11.y(), p11.x(), p00.y(), colors::kPitch);
  if (options.grid) {
    for (int major = 0; major < 2; ++major) {
      const Rgba c = major ? colors::kGridMajor : colors::kGridMinor;
      const double step = major ? 50.0 : 10.0;
      for (double x = step; x < field.widthCm; x += step) {
        const double px = std::floor(layout.toPixel({x, 0}).x());
        canvas.fillRect(px, p11.y(), px + 1, p00.y(), c);
      }
      for (double y = step; y < field.heightCm; y += step) {
        const double py = std::floor(layout.toPixel({0, y}).y());
        canvas.fillRect(p00.x(), py, p11.x(), py + 1, c);
      }
    }
    for (double x = 0; x <= field.widthCm + 1e-9; x += 50.0) {
      canvas.text(layout.toPixel({x, 0}).x(), p00.y() + w + kGap, std::to_string(static_cast<int>(x)), kText,
                  colors::kInk, TextAlign::Centre);
    }
    for (double y = 0; y <= field.heightCm + 1e-9; y += 50.0) {
      canvas.text(p00.x() - w - kGap, layout.toPixel({0, y}).y() - 0.5 * textH, std::to_string(static_cast<int>(y)),
                  kText, colors::kInk, TextAlign::Right);
    }
  }
  canvas.fillRect(p00.x() - w, p11.y() - w, p11.x() + w, p11.y(), colors::kWall);  // Wall 1, top
  canvas.fillRect(p11.x(), p11.y() - w, p11.x() + w, p00.y() + w, colors::kWall);  // Wall 2, right
  canvas.fillRect(p00.x() - w, p00.y(), p11.x() + w, p00.y() + w, colors::kWall);  // Wall 3, bottom
  canvas.fillRect(p00.x() - w, p11.y() - w, p00.x(), p00.y() + w, colors::kWall);  // Wall 4, left
  const double midX = 0.5 * (p00.x() + p11.x()), midY = 0.5 * (p00.y() + p11.y());
  canvas.text(midX, p11.y() - w - kGap - textH, "Wall 1", kText, colors::kInk, TextAlign::Centre);
  canvas.textVertical(p11.x() + w + kGap + 0.5 * textH, midY, "Wall 2", kText, colors::kInk);
  canvas.text(midX, layout.footerTop() - kGap - textH, "Wall 3", kText, colors::kInk, TextAlign::Centre);
  canvas.textVertical(kGap + 0.5 * textH, midY, "Wall 4", kText, colors::kInk);

  // Trails, then start markers and final poses on top.
  const double r = options.dotRadiusPx;
  const int every = std::max(1, options.dotEvery);
  for (int i = 0; i < n; ++i) {
    const Trace& t = *layers[static_cast<std::size_t>(i)].trace;
    canvas.beginGroup("robot: " + layers[static_cast<std::size_t>(i)].label);
    for (std::size_t k = 0; k < t.rows.size(); k += static_cast<std::size_t>(every)) {
      canvas.disc(layout.toPixel({t.rows[k].robotX, t.rows[k].robotY}), r, robotTrailColor(i, n));
    }
    canvas.endGroup();
  }
  for (int i = 0; i < n; ++i) {
    const Trace& t = *layers[static_cast<std::size_t>(i)].trace;
    canvas.beginGroup("ball: " + layers[static_cast<std::size_t>(i)].label);
    for (std::size_t k = 0; k < t.rows.size(); k += static_cast<std::size_t>(every)) {
      canvas.disc(layout.toPixel({t.rows[k].ballX, t.rows[k].ballY}), r, ballTrailColor(i, n));
    }
    canvas.endGroup();
  }
  const double half = field.robotHalfCm();
  for (int i = 0; i < n; ++i) {
    const Trace& t = *layers[static_cast<std::size_t>(i)].trace;
    if (t.rows.empty()) continue;
    const TraceRow& first = t.rows.front();
    const TraceRow& last = t.rows.back();
    if (options.startMarkers) {
      canvas.ring(layout.toPixel({first.robotX, first.robotY}), half * layout.scale(), 1.5, robotTrailColor(i, n));
      canvas.ring(layout.toPixel({first.ballX, first.ballY}), field.ballDiameterCm * layout.scale(), 1.5,
                  ballTrailColor(i, n));
    }
    if (options.finalPose) {
      const double th = degToRad(last.headingDeg);
      const Eigen::Vector2d c{last.robotX, last.robotY}, f{std::cos(th), std::sin(th)}, s{-f.y(), f.x()};
      const Eigen::Vector2d corners[4] = {layout.toPixel(c + half * (f + s)), layout.toPixel(c + half * (-f + s)),
                                          layout.toPixel(c + half * (-f - s)), layout.toPixel(c + half * (f - s))};
      canvas.convexPolygon(corners, robotTrailColor(i, n));
      canvas.line(layout.toPixel(c), layout.toPixel(c + half * f), std::max(2.0, 0.4 * layout.scale()), colors::kPitch);
      const Eigen::Vector2d ball = layout.toPixel({last.ballX, last.ballY});
      canvas.disc(ball, field.ballRadiusCm() * layout.scale() + 1.0, colors::kBlack);
      canvas.disc(ball, field.ballRadiusCm() * layout.scale(), ballTrailColor(i, n));
    }
  }

  // Caption and legend.
  double y = layout.footerTop();
  for (const std::string& line : layout.captionLines(options.caption)) {
    canvas.text(p00.x(), y, line, kText, colors::kInk);
    y += kLine;
  }
  if (n > 1) {
    for (int i = 0; i < n; ++i) {
      const double cy = y + 0.5 * textH;
      canvas.disc({p00.x() + 6, cy}, 6, robotTrailColor(i, n));
      canvas.disc({p00.x() + 22, cy}, 6, ballTrailColor(i, n));
      canvas.text(p00.x() + 36, y, layers[static_cast<std::size_t>(i)].label + "  (robot, ball)", kText, colors::kInk);
      y += kLine;
    }
  }
  return canvas.finish();
}

}  // namespace gnplab
