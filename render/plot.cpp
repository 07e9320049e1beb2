#include "render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/canvas.hpp"
#include "sim/number_text.hpp"

namespace gnplab {

namespace {

constexpr double kText = 2.0;
constexpr double kGap = 8.0;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
};

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

PlotAxis niceAxis(double lo, double hi, int targetTicks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double pad = std::max(1.0, 0.1 * std::abs(hi));
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, targetTicks - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw * (1.0 - 1e-9)) {
      step = m * magnitude;
      break;
    }
  }
  PlotAxis a;
  a.step = step;
  a.lo = std::floor(lo / step + 1e-9) * step;
  a.hi = std::ceil(hi / step - 1e-9) * step;
  return a;
}

std::string tickLabel(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < 0.5 * step * 1e-6) value = 0.0;  // no "-0"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

PlotLayout::PlotLayout(const LinePlot& plot, const PlotConfig& options) {
  Range xs, ys;
  for (const PlotSeries& s : plot.series) {
    for (double v : s.x) xs.add(v);
    for (std::size_t k = 0; k < s.y.size(); ++k) {
      const double e = k < s.yError.size() && std::isfinite(s.yError[k]) ? s.yError[k] : 0.0;
      ys.add(s.y[k] - e);
      ys.add(s.y[k] + e);
    }
  }
  for (const PlotMarker& m : plot.markers) xs.add(m.x);
  // A categorical plot's legend sits above the data (the top-right category has no room beside it).
  if (!plot.xCategories.empty() && plot.series.size() > 1 && ys.hi > ys.lo) ys.add(ys.hi + 0.3 * (ys.hi - std::min(ys.lo, plot.yMin.value_or(ys.lo))));
  m_x = plot.xCategories.empty() ? niceAxis(plot.xMin.value_or(xs.lo), plot.xMax.value_or(xs.hi))
                                 : PlotAxis{-0.5, static_cast<double>(plot.xCategories.size()) - 0.5, 1.0};
  m_y = niceAxis(plot.yMin.value_or(ys.lo), plot.yMax.value_or(ys.hi));
  if (plot.xMin) m_x.lo = *plot.xMin;
  if (plot.xMax) m_x.hi = *plot.xMax;
  if (plot.yMin) m_y.lo = *plot.yMin;
  if (plot.yMax) m_y.hi = *plot.yMax;

  double tickWidth = 0.0;
  for (double v = m_y.lo; v <= m_y.hi + 0.5 * m_y.step; v += m_y.step) {
    tickWidth = std::max(tickWidth, Canvas::textWidth(tickLabel(v, m_y.step), kText));
  }
  const double textH = Canvas::textHeight(kText);
  m_left = std::ceil(kGap + (plot.yLabel.empty() ? 0.0 : textH + kGap) + tickWidth + kGap);
  // Room for half the last x tick label, which is centred on the right edge.
  const std::string lastTick = plot.xCategories.empty() ? tickLabel(m_x.hi, m_x.step) : std::string();
  m_right = options.widthPx - std::max(2.0 * kGap + 8.0, 0.5 * Canvas::textWidth(lastTick, kText) + 2.0 * kGap);
  m_top = std::ceil(kGap + (plot.title.empty() ? 0.0 : textH + 2 * kGap) + (plot.markers.empty() ? 0.0 : textH + kGap));
  m_bottom = std::floor(options.heightPx - (kGap + textH + kGap + (plot.xLabel.empty() ? 0.0 : textH + kGap)));

  if (plot.series.size() > 1 || (plot.series.size() == 1 && !plot.series[0].name.empty())) {
    const double line = 12.0 * kText;
    double width = 0.0;
    for (const PlotSeries& s : plot.series) width = std::max(width, Canvas::textWidth(s.name, kText));
    const double w = width + 40.0 + kGap, h = line * static_cast<double>(plot.series.size()) + kGap;
    for (int corner = 0; corner < 4 && !m_legend; ++corner) {
      const double x0 = corner % 2 == 0 ? m_right - kGap - w : m_left + kGap, y0 = corner < 2 ? m_top + kGap : m_bottom - kGap - h;
      LegendBox box{x0, y0, x0 + w, y0 + h, false, {}};
      for (std::size_t i = 0; i < plot.series.size(); ++i) box.entries.emplace_back(x0, y0 + kGap + line * static_cast<double>(i));
      if (!coversData(plot, box)) m_legend = std::move(box);
    }
    if (!m_legend) {
      // Under the title, above the event markers' labels.
      const double top = std::ceil(kGap + (plot.title.empty() ? 0.0 : textH + 2 * kGap));
      LegendBox box{m_left, top, m_right, top, true, {}};
      double x = m_left, y = top;
      for (const PlotSeries& s : plot.series) {
        const double entry = 34.0 + Canvas::textWidth(s.name, kText) + 2.0 * kGap;
        if (x > m_left && x + entry > m_right) x = m_left, y += line;
        box.entries.emplace_back(x, y);
        x += entry;
      }
      box.y1 = y + line;
      m_top = std::ceil(m_top + (box.y1 - top) + kGap);
      m_legend = std::move(box);
    }
  }
}

bool PlotLayout::coversData(const LinePlot& plot, const LegendBox& box) const {
  const double pad = 4.0;  // a line's half width and a dot's radius, and a little air
  const auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= box.x0 - pad && p.x() <= box.x1 + pad && p.y() >= box.y0 - pad && p.y() <= box.y1 + pad;
  };
  const auto segmentInside = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int samples = std::max(1, static_cast<int>((b - a).norm() / 2.0));
    for (int i = 0; i <= samples; ++i) {
      if (inside(a + (b - a) * (static_cast<double>(i) / samples))) return true;
    }
    return false;
  };
  for (const PlotSeries& s : plot.series) {
    const std::size_t count = std::min(s.x.size(), s.y.size());
    Eigen::Vector2d last(0.0, 0.0);
    bool joined = false;  // the point before was drawn: a line joins it to this one
    for (std::size_t k = 0; k < count; ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        joined = false;
        continue;
      }
      const Eigen::Vector2d p = toPixel(s.x[k], s.y[k]);
      if (inside(p) || (s.lines && joined && segmentInside(last, p))) return true;
      if (k < s.yError.size() && std::isfinite(s.yError[k]) &&
          segmentInside(toPixel(s.x[k], s.y[k] - s.yError[k]), toPixel(s.x[k], s.y[k] + s.yError[k]))) {
        return true;
      }
      last = p;
      joined = true;
    }
  }
  return false;
}

Eigen::Vector2d PlotLayout::toPixel(double x, double y) const {
  return {m_left + (x - m_x.lo) / (m_x.hi - m_x.lo) * (m_right - m_left),
          m_bottom - (y - m_y.lo) / (m_y.hi - m_y.lo) * (m_bottom - m_top)};
}

Rgba seriesColor(const LinePlot& plot, std::size_t i) {
  return plot.series[i].color.value_or(colors::kSeries[i % colors::kSeries.size()]);
}

Image renderPlot(OffscreenContext& context, const LinePlot& plot, const PlotConfig& options) {
  return rasterise(context, drawPlot(plot, options));
}

Drawing drawPlot(const LinePlot& plot, const PlotConfig& options) {
  const PlotLayout L(plot, options);
  Canvas canvas(options.widthPx, options.heightPx);
  canvas.clear(colors::kPaper);
  const double textH = Canvas::textHeight(kText);
  const PlotAxis& ax = L.xAxis();
  const PlotAxis& ay = L.yAxis();
  canvas.fillRect(L.left(), L.top(), L.right(), L.bottom(), colors::kWhite);

  // Grid and numbered (or named) ticks.
  const auto xTick = [&](double v, const std::string& label) {
    const double px = std::floor(L.toPixel(v, ay.lo).x());
    canvas.fillRect(px, L.top(), px + 1, L.bottom(), colors::kPlotGrid);
    canvas.fillRect(px, L.bottom(), px + 1, L.bottom() + 5, colors::kInk);
    canvas.text(px, L.bottom() + kGap, label, kText, colors::kInk, TextAlign::Centre);
  };
  if (plot.xCategories.empty()) {
    for (double v = ax.lo; v <= ax.hi + 0.5 * ax.step; v += ax.step) xTick(v, tickLabel(v, ax.step));
  } else {
    for (std::size_t k = 0; k < plot.xCategories.size(); ++k) xTick(static_cast<double>(k), plot.xCategories[k]);
  }
  for (double v = ay.lo; v <= ay.hi + 0.5 * ay.step; v += ay.step) {
    const double py = std::floor(L.toPixel(ax.lo, v).y());
    canvas.fillRect(L.left(), py, L.right(), py + 1, colors::kPlotGrid);
    canvas.fillRect(L.left() - 5, py, L.left(), py + 1, colors::kInk);
    canvas.text(L.left() - kGap, py - 0.5 * textH, tickLabel(v, ay.step), kText, colors::kInk, TextAlign::Right);
  }
  // Axes frame.
  canvas.fillRect(L.left() - 1, L.top(), L.left() + 1, L.bottom() + 1, colors::kInk);
  canvas.fillRect(L.left() - 1, L.bottom() - 1, L.right(), L.bottom() + 1, colors::kInk);

  // Event markers.
  for (const PlotMarker& m : plot.markers) {
    const double px = L.toPixel(m.x, ay.lo).x();
    for (double y = L.top(); y < L.bottom(); y += 8) canvas.fillRect(px - 0.75, y, px + 0.75, std::min(y + 4, L.bottom()), colors::kMarker);
    if (!m.label.empty()) canvas.text(px, L.top() - kGap - textH, m.label, kText, colors::kMarker, TextAlign::Centre);
  }

  // Series.
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const PlotSeries& s = plot.series[i];
    const std::size_t count = std::min(s.x.size(), s.y.size());
    points.clear();
    for (std::size_t k = 0; k < count; ++k) {
      points.push_back(std::isfinite(s.x[k]) && std::isfinite(s.y[k]) ? L.toPixel(s.x[k], s.y[k])
                                                                      : Eigen::Vector2d(NAN, NAN));
    }
    canvas.beginGroup("series: " + s.name);
    if (s.lines) canvas.polyline(points, 2.0, seriesColor(plot, i));
    for (std::size_t k = 0; k < std::min(count, s.yError.size()); ++k) {
      if (!points[k].allFinite() || !std::isfinite(s.yError[k])) continue;
      const double top = L.toPixel(s.x[k], s.y[k] + s.yError[k]).y(), bottom = L.toPixel(s.x[k], s.y[k] - s.yError[k]).y();
      const double px = points[k].x();
      canvas.line({px, top}, {px, bottom}, 1.5, seriesColor(plot, i));
      canvas.line({px - 4, top}, {px + 4, top}, 1.5, seriesColor(plot, i));
      canvas.line({px - 4, bottom}, {px + 4, bottom}, 1.5, seriesColor(plot, i));
    }
    if (s.points || !s.lines || count == 1) {
      for (const auto& p : points) {
        if (p.allFinite()) canvas.disc(p, 3.5, seriesColor(plot, i));
      }
    }
    canvas.endGroup();
  }

  // Title, axis labels, legend.
  if (!plot.title.empty()) canvas.text(0.5 * (L.left() + L.right()), kGap, plot.title, kText, colors::kInk, TextAlign::Centre);
  if (!plot.xLabel.empty()) {
    canvas.text(0.5 * (L.left() + L.right()), options.heightPx - kGap - textH, plot.xLabel, kText, colors::kInk,
                TextAlign::Centre);
  }
  if (!plot.yLabel.empty()) canvas.textVertical(kGap + 0.5 * textH, 0.5 * (L.top() + L.bottom()), plot.yLabel, kText, colors::kInk);
  if (const std::optional<LegendBox>& box = L.legend()) {
    if (!box->outside) {
      canvas.fillRect(box->x0 - 1, box->y0 - 1, box->x1 + 1, box->y1 + 1, colors::kPlotGrid);
      canvas.fillRect(box->x0, box->y0, box->x1, box->y1, colors::kWhite);
    }
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
      const Eigen::Vector2d& at = box->entries[i];
      canvas.line({at.x() + 6, at.y() + 0.5 * textH}, {at.x() + 28, at.y() + 0.5 * textH}, 3.0, seriesColor(plot, i));
      canvas.text(at.x() + 34, at.y(), plot.series[i].name, kText, colors::kInk);
    }
  }
  return canvas.finish();
}

std::string plotCsv(const LinePlot& plot) {
  std::string out = "series,x,y\n";
  for (const PlotSeries& s : plot.series) {
    const std::size_t count = std::min(s.x.size(), s.y.size());
    for (std::size_t k = 0; k < count; ++k) {
      out += csvField(s.name);
      out += ',';
      appendNumber(out, s.x[k]);
      out += ',';
      appendNumber(out, s.y[k]);
      out += '\n';
    }
  }
  for (const PlotMarker& m : plot.markers) {
    out += "marker:" + csvField(m.label) + ",";
    appendNumber(out, m.x);
    out += ",\n";
  }
  return out;
}

}  // namespace gnplab
