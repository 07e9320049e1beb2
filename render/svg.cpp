#include "render/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/font.hpp"

namespace gnplab {

namespace {

/// A coordinate to 1/100 px, without trailing zeros.
void number(std::string& out, double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
  std::string_view s(text);
  if (s.find('.') != std::string_view::npos) {
    while (s.back() == '0') s.remove_suffix(1);
    if (s.back() == '.') s.remove_suffix(1);
  }
  out += s;
}

std::string hex(Rgba c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

class SvgWriter {
 public:
  explicit SvgWriter(std::string& out) : m_out(out) {}

  void operator()(const shape::Rect& r) {
    m_out += "<rect x=\"";
    number(m_out, std::min(r.x0, r.x1));
    m_out += "\" y=\"";
    number(m_out, std::min(r.y0, r.y1));
    m_out += "\" width=\"";
    number(m_out, std::abs(r.x1 - r.x0));
    m_out += "\" height=\"";
    number(m_out, std::abs(r.y1 - r.y0));
    m_out += "\"";
    paint("fill", r.color);
    m_out += "/>\n";
  }
  void operator()(const shape::Line& l) {
    m_out += "<line x1=\"";
    number(m_out, l.a.x());
    m_out += "\" y1=\"";
    number(m_out, l.a.y());
    m_out += "\" x2=\"";
    number(m_out, l.b.x());
    m_out += "\" y2=\"";
    number(m_out, l.b.y());
    m_out += "\"";
    stroke(l.color, l.width);
    m_out += "/>\n";
  }
  void operator()(const shape::Polyline& l) {
    // One <polyline> per unbroken run (a NaN point breaks the line).
    std::size_t i = 0;
    while (i < l.points.size()) {
      while (i < l.points.size() && !l.points[i].allFinite()) ++i;
      std::size_t end = i;
      while (end < l.points.size() && l.points[end].allFinite()) ++end;
      if (end - i >= 2) {
        m_out += "<polyline points=\"";
        for (std::size_t k = i; k < end; ++k) {
          if (k > i) m_out += ' ';
          number(m_out, l.points[k].x());
          m_out += ',';
          number(m_out, l.points[k].y());
        }
        m_out += "\" fill=\"none\" stroke-linejoin=\"round\"";
        stroke(l.color, l.width);
        m_out += "/>\n";
      }
      i = end;
    }
  }
  void operator()(const shape::Disc& d) {
    circle(d.centre, d.radius);
    paint("fill", d.color);
    m_out += "/>\n";
  }
  void operator()(const shape::Ring& r) {
    circle(r.centre, r.radius);
    m_out += " fill=\"none\"";
    stroke(r.color, r.width);
    m_out += "/>\n";
  }
  void operator()(const shape::Polygon& p) {
    m_out += "<polygon points=\"";
    for (std::size_t k = 0; k < p.corners.size(); ++k) {
      if (k > 0) m_out += ' ';
      number(m_out, p.corners[k].x());
      m_out += ',';
      number(m_out, p.corners[k].y());
    }
    m_out += "\"";
    paint("fill", p.color);
    m_out += "/>\n";
  }
  void operator()(const shape::Text& t) {
    const double cap = t.sizePx * Font::standard().capHeightRatio();
    const char* anchor = t.align == TextAlign::Left ? "start" : t.align == TextAlign::Centre ? "middle" : "end";
    m_out += "<text x=\"";
    number(m_out, t.x);
    m_out += "\" y=\"";
    number(m_out, t.vertical ? t.top + 0.5 * cap : t.top + cap);  // the baseline
    m_out += "\" font-size=\"";
    number(m_out, t.sizePx);
    m_out += "\" text-anchor=\"";
    m_out += anchor;
    m_out += "\"";
    if (t.vertical) {
      m_out += " transform=\"rotate(-90 ";
      number(m_out, t.x);
      m_out += ' ';
      number(m_out, t.top);
      m_out += ")\"";
    }
    paint("fill", t.color);
    m_out += ">";
    appendXmlEscaped(m_out, t.text);
    m_out += "</text>\n";
  }
  void operator()(const shape::Group& g) {
    if (g.name.empty()) {
      m_out += "</g>\n";
      return;
    }
    m_out += "<g data-group=\"";
    appendXmlEscaped(m_out, g.name);
    m_out += "\">\n";
  }

 private:
  void paint(const char* attribute, Rgba c) {
    m_out += ' ';
    m_out += attribute;
    m_out += "=\"" + hex(c) + "\"";
    if (c.a != 255) {
      m_out += ' ';
      m_out += attribute;
      m_out += "-opacity=\"";
      number(m_out, c.a / 255.0);
      m_out += "\"";
    }
  }
  void stroke(Rgba c, double width) {
    paint("stroke", c);
    m_out += " stroke-width=\"";
    number(m_out, width);
    m_out += "\"";
  }
  void circle(const Eigen::Vector2d& c, double r) {
    m_out += "<circle cx=\"";
    number(m_out, c.x());
    m_out += "\" cy=\"";
    number(m_out, c.y());
    m_out += "\" r=\"";
    number(m_out, r);
    m_out += "\"";
  }
  std::string& m_out;
};

}  // namespace

void appendXmlEscaped(std::string& out, std::string_view text) {
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
}

std::string toSvg(const Drawing& drawing) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
                    std::to_string(drawing.width) + "\" height=\"" + std::to_string(drawing.height) + "\" viewBox=\"0 0 " +
                    std::to_string(drawing.width) + " " + std::to_string(drawing.height) + "\" font-family=\"";
  appendXmlEscaped(out, Font::standard().family());
  out += ", sans-serif\">\n";
  SvgWriter writer(out);
  writer(shape::Rect{0.0, 0.0, static_cast<double>(drawing.width), static_cast<double>(drawing.height), drawing.background});
  for (const Shape& s : drawing.shapes) std::visit(writer, s);
  out += "</svg>\n";
  return out;
}

}  // namespace gnplab
