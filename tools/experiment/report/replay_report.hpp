#pragma once
/// replay.html, the page that animates a run's traces (render/replay_page.hpp): what it is made
/// of — trace files, their node logs, the run's summary.json and graph beside them — and writing it.
#include <filesystem>
#include <string>
#include <vector>

#include "render/replay_page.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {

/// A trace file for the page and where it goes in the list.
struct ReplayTraceFile {
  std::filesystem::path path;
  std::string label;  ///< default: the file's environment (test_trace_random1.csv: random1)
  std::string set;    ///< default: the label
};

/// The environment a trace file is of, by its name: trace_wall1.csv and test_trace_wall1.csv →
/// wall1; trace.csv → its folder's name.
std::string traceFileEnvironment(const std::filesystem::path& path);
/// The node log written beside a trace (test_trace_X.csv → test_nodes_X.csv), if it is there.
std::filesystem::path nodeLogBeside(const std::filesystem::path& trace);
/// A node log (step,node,function,kind) as the rows where the node in charge changes. Throws
/// ConfigError naming the file and line of a malformed row.
std::vector<ReplayNodeStep> readNodeLog(const std::filesystem::path& path);

/// What a page shows beside its traces: its graph as SVG (individual.svg beside the first trace), or
/// else as DOT (individual.dot) for writeReplayPage to draw.
struct ReplayInputs {
  ReplayPage page;
  std::string graphDot;
};

/// The page of trace files: each trace with its node log beside it, and from the first trace's
/// folder the run's numbers (summary.json: the run's and each trace's metrics) and its graph.
/// In bounded memory whatever the traces' length (every k-th step). Throws ConfigError.
ReplayInputs replayOfFiles(const std::vector<ReplayTraceFile>& files, const Field& field, const TraceImageConfig& pitch,
                           std::string title);

/// The trace files a run wrote into `folder` (its held-out tests first, then its training
/// episodes: at most kMaxTraceLayers of them, evenly spaced), labelled and grouped for its page.
std::vector<ReplayTraceFile> runTraceFiles(const Scenario& scenario, const std::filesystem::path& folder);

/// A run's page title: scenario, backend, controller and seed.
std::string replayTitle(const Scenario& scenario);

/// Write the page (the graph drawn to SVG by Graphviz, when it is small enough to lay out).
/// Throws RenderError (PicturesNotBuilt in a gnplab built without pictures).
void writeReplayPage(const std::filesystem::path& path, ReplayInputs inputs);
/// replay.html of a run into its folder (once its traces, summary.json and individual.dot are
/// there), unless the scenario turns it off or wrote no traces; returns the files written.
/// Throws RenderError only (an unreadable trace is one: the run's numbers stay).
std::vector<std::filesystem::path> writeRunReplay(const Scenario& scenario, const std::filesystem::path& outDir);

}  // namespace gnplab
