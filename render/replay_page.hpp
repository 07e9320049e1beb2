#pragma once
/// The replay page: one self-contained HTML file (script, styles and data inline, no request
/// leaves it) that animates traces on the pitch — robot and ball, trails, the angle from the
/// ball, the speed and the distance from the nearest wall under the pitch with a cursor, and for
/// a GNP run the node in charge per step beside its graph. docs/replay.md describes the page and
/// its scripting contract (window.gnplabReplay, body[data-state]).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "render/picture_config.hpp"
#include "sim/field.hpp"
#include "sim/trace.hpp"

namespace gnplab {

/// The node in charge from a step on (a row of a nodes*.csv log).
struct ReplayNodeStep {
  long step = 0;
  int node = 0;
  std::string name;  ///< e.g. "P14 speed_control"
};

/// One trace of the page.
struct ReplayTrace {
  std::string label;  ///< its name in the list and the legend (e.g. "random1", "box2d")
  std::string set;    ///< traces of one set are shown together (e.g. an environment's two backends)
  Trace trace;
  std::vector<ReplayNodeStep> nodes;  ///< empty: not a GNP run; else the rows where the node in charge changed
  std::vector<std::pair<std::string, std::string>> metrics;  ///< this trace's own, shown while it is in focus
};

struct ReplayPage {
  std::string title;
  Field field;
  TraceImageConfig pitch;  ///< the pitch is laid out as the trace pictures are (same scale and margins)
  std::vector<ReplayTrace> traces;
  std::string graphSvg;  ///< the GNP graph as SVG (its nodes titled n0, n1, … as in the DOT), or empty
  std::vector<std::pair<std::string, std::string>> metrics;  ///< shown beside the pitch, in order
};

/// The most trace rows a page holds, all traces together [ours]: about 50 bytes of page each, so
/// a page stays at a few MB (measured: a 10^6-step trace's page 2.4 MB; the main job's 18
/// traces, 4800 rows, 0.3 MB). Longer traces keep every k-th row and their last, with their step
/// numbers.
inline constexpr std::size_t kReplayMaxRows = 50'000;

/// The page's HTML. Traces longer than their share of `maxRows` are thinned (every k-th row).
/// Throws std::invalid_argument without traces.
std::string replayHtml(const ReplayPage& page, std::size_t maxRows = kReplayMaxRows);

}  // namespace gnplab
