#include "render/replay_page.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "render/svg.hpp"
#include "render/trace_image.hpp"
#include "sim/sensors.hpp"

namespace gnplab {

// The page's template, script and styles (render/replay/*), embedded at build time (embed_text.cmake).
namespace replay_assets {
extern const std::string_view kPageHtml;
extern const std::string_view kScript;
extern const std::string_view kStyle;
}  // namespace replay_assets

namespace {

using nlohmann::json;

/// A value rounded to `decimals` decimals: the page needs no more, and JSON then prints it short.
double rounded(double v, int decimals) {
  const double k = std::pow(10.0, decimals);
  return std::round(v * k) / k;
}

/// The rows a trace keeps on the page: every k-th and its last.
std::vector<std::size_t> keptRows(std::size_t rows, std::size_t share) {
  const std::size_t every = std::max<std::size_t>(1, (rows + share - 1) / std::max<std::size_t>(1, share));
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < rows; i += every) out.push_back(i);
  if (rows > 0 && out.back() != rows - 1) out.push_back(rows - 1);
  return out;
}

json traceJson(const ReplayTrace& t, const Field& field, std::size_t share) {
  json steps = json::array(), rx = json::array(), ry = json::array(), heading = json::array(), speed = json::array(),
       bx = json::array(), by = json::array(), ballAngle = json::array(), wall = json::array(), node = json::array();
  // The node in charge during a step: the log's row of that step (or the last before it).
  std::size_t logRow = 0;
  for (std::size_t i : keptRows(t.trace.rows.size(), share)) {
    const TraceRow& r = t.trace.rows[i];
    WorldState s;
    s.robot.position = {r.robotX, r.robotY};
    s.robot.headingDeg = r.headingDeg;
    s.robot.speed = r.speed;
    s.ball.position = {r.ballX, r.ballY};
    const Observation o = observe(s, field);
    steps.push_back(r.step);
    rx.push_back(rounded(r.robotX, 2));
    ry.push_back(rounded(r.robotY, 2));
    heading.push_back(rounded(r.headingDeg, 1));
    speed.push_back(rounded(r.speed, 3));
    bx.push_back(rounded(r.ballX, 2));
    by.push_back(rounded(r.ballY, 2));
    ballAngle.push_back(rounded(o.ballAngleDeg, 1));
    wall.push_back(rounded(o.wallDistanceCm, 2));
    if (!t.nodes.empty()) {
      while (logRow + 1 < t.nodes.size() && t.nodes[logRow + 1].step <= r.step) ++logRow;
      node.push_back(r.step >= t.nodes[logRow].step ? t.nodes[logRow].node : -1);
    }
  }
  // Each node's name and the steps it was in charge, counted from the log (exact however the
  // trace is thinned): a log row holds from its step to the next row's, the last to the trace's end.
  json names = json::object(), inCharge = json::object();
  const long lastStep = t.trace.rows.empty() ? 0 : t.trace.rows.back().step;
  for (std::size_t k = 0; k < t.nodes.size(); ++k) {
    const ReplayNodeStep& n = t.nodes[k];
    if (n.node < 0) continue;
    const std::string id = std::to_string(n.node);
    names[id] = n.name;
    const long until = k + 1 < t.nodes.size() ? t.nodes[k + 1].step : lastStep + 1;
    inCharge[id] = inCharge.value(id, 0L) + std::max(0L, until - n.step);
  }
  json metrics = json::array();
  for (const auto& [k, v] : t.metrics) metrics.push_back({k, v});
  return {{"label", t.label}, {"set", t.set}, {"metrics", metrics}, {"nodeSteps", inCharge}, {"step", steps}, {"rx", rx}, {"ry", ry},
          {"heading", heading}, {"speed", speed}, {"bx", bx}, {"by", by}, {"ballAngle", ballAngle}, {"wall", wall},
          {"node", node}, {"nodeNames", names}};
}

/// The template with its keys replaced, each found after the one before (so that an inserted
/// value is never searched for a key).
std::string filled(std::string_view text, std::initializer_list<std::pair<std::string_view, std::string_view>> values) {
  std::string out;
  std::size_t from = 0;
  for (const auto& [key, value] : values) {
    const std::size_t at = text.find(key, from);
    if (at == std::string_view::npos) throw std::logic_error("replay template: no " + std::string(key));
    out.append(text.substr(from, at - from)).append(value);
    from = at + key.size();
  }
  return out.append(text.substr(from));
}

/// The graph's SVG without its XML prolog and DOCTYPE (an external DTD), ready to inline.
std::string inlineSvg(const std::string& svg) {
  const std::size_t at = svg.find("<svg");
  return at == std::string::npos ? std::string() : svg.substr(at);
}

}  // namespace

std::string replayHtml(const ReplayPage& page, std::size_t maxRows) {
  if (page.traces.empty()) throw std::invalid_argument("replay page: no traces");
  const TraceImageLayout layout(page.field, page.pitch, 1);
  const Eigen::Vector2d origin = layout.toPixel({0.0, 0.0});
  json data;
  data["title"] = page.title;
  data["field"] = {{"width", page.field.widthCm}, {"height", page.field.heightCm}, {"robot", page.field.robotSizeCm},
                   {"ball", page.field.ballDiameterCm}};
  data["pitch"] = {{"scale", layout.scale()}, {"left", origin.x()}, {"bottom", origin.y()}, {"wall", layout.wallThicknessPx()},
                   {"width", layout.width()}, {"height", std::ceil(layout.footerTop())}, {"grid", page.pitch.grid}};
  const std::size_t share = std::max<std::size_t>(2, maxRows / page.traces.size());
  data["traces"] = json::array();
  for (const ReplayTrace& t : page.traces) data["traces"].push_back(traceJson(t, page.field, share));
  data["graph"] = inlineSvg(page.graphSvg);
  data["metrics"] = json::array();
  for (const auto& [k, v] : page.metrics) data["metrics"].push_back({k, v});
  const std::string dumped = data.dump(-1, ' ', false, json::error_handler_t::replace);
  // Inside <script>, "</script" or "<!--" would change how the element is parsed: every "<"
  // (only ever inside a JSON string) is written as its escape.
  std::string text;
  text.reserve(dumped.size() + dumped.size() / 8);
  for (char c : dumped) {
    if (c == '<') {
      text += "\\u003c";
    } else {
      text += c;
    }
  }
  std::string title;
  appendXmlEscaped(title, page.title);
  return filled(replay_assets::kPageHtml,
                {{"@TITLE@", title}, {"/*@STYLE@*/", replay_assets::kStyle}, {"@DATA@", text}, {"/*@SCRIPT@*/", replay_assets::kScript}});
}

}  // namespace gnplab
