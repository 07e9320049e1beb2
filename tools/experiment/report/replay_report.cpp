#include "tools/experiment/report/replay_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "tools/experiment/run.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/input_file.hpp"

namespace gnplab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A number as the page shows it: whole numbers as they are, others to 4 significant digits
/// (and at most one decimal from 1000 on).
std::string shown(double v) {
  char text[32];
  if (v == std::round(v) && std::abs(v) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", v);
  } else if (std::abs(v) >= 1000) {
    std::snprintf(text, sizeof text, "%.1f", v);
  } else {
    std::snprintf(text, sizeof text, "%.4g", v);
  }
  return text;
}

std::string shown(const json& v) {
  if (v.is_number()) return shown(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

/// The scalar entries of an object, named with a prefix.
void addScalars(std::vector<std::pair<std::string, std::string>>& out, const json& object, const std::string& prefix,
                std::initializer_list<const char*> skip = {}) {
  if (!object.is_object()) return;
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (item.value().is_object() || item.value().is_array() || item.value().is_null()) continue;
    if (std::find_if(skip.begin(), skip.end(), [&](const char* s) { return key == s; }) != skip.end()) continue;
    out.emplace_back(prefix + key, shown(item.value()));
  }
}

/// summary.json beside the traces, or null when there is none (or it cannot be read: the page
/// is drawn without the numbers).
json summaryBeside(const fs::path& trace) {
  const fs::path file = trace.parent_path() / "summary.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return nullptr;
  try {
    return json::parse(readInputFile(file.string()), nullptr, false);
  } catch (const std::exception&) {
    return nullptr;  // too large or unreadable: the page goes without the numbers
  }
}

}  // namespace

std::string traceFileEnvironment(const fs::path& path) {
  const std::string stem = path.stem().string();
  for (const char* prefix : {"test_trace_", "trace_"}) {
    if (stem.rfind(prefix, 0) == 0) return stem.substr(std::string_view(prefix).size());
  }
  if (stem == "trace" && path.has_parent_path() && !fs::absolute(path).parent_path().filename().empty()) {
    return fs::absolute(path).parent_path().filename().string();
  }
  return stem;
}

fs::path nodeLogBeside(const fs::path& trace) {
  std::string name = trace.filename().string();
  const std::size_t at = name.find("trace");
  if (at == std::string::npos) return {};
  name.replace(at, 5, "nodes");
  const fs::path log = trace.parent_path() / name;
  std::error_code ec;
  return fs::is_regular_file(log, ec) ? log : fs::path();
}

std::vector<ReplayNodeStep> readNodeLog(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string() + ": error: cannot be read");
  std::vector<ReplayNodeStep> out;
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line.rfind("step,node,function", 0) != 0) throw ConfigError(path.string() + ":1: error: not a node log (its header is not step,node,function,kind)");
      continue;
    }
    if (line.empty()) continue;
    // step,node,function,kind: node −1 (and no function) for a step no node was in charge of; a
    // function name with a comma or quote is quoted, its quotes doubled (csvField).
    ReplayNodeStep row;
    const auto parsed = [&](std::size_t from, std::size_t to, auto& value) {
      const auto [end, ec] = std::from_chars(line.data() + from, line.data() + to, value);
      return ec == std::errc() && end == line.data() + to;
    };
    const std::size_t c1 = line.find(','), c2 = c1 == std::string::npos ? c1 : line.find(',', c1 + 1);
    bool ok = c2 != std::string::npos && parsed(0, c1, row.step) && parsed(c1 + 1, c2, row.node) && row.node >= -1;
    std::size_t end = ok ? c2 + 1 : 0;
    if (ok && end < line.size() && line[end] == '"') {
      for (++end; end < line.size(); ++end) {
        if (line[end] != '"') {
          row.name += line[end];
        } else if (end + 1 < line.size() && line[end + 1] == '"') {
          row.name += '"';
          ++end;
        } else {
          break;
        }
      }
      ok = end < line.size() && line.find(',', end) == end + 1;
    } else if (ok) {
      const std::size_t c3 = line.find(',', end);
      ok = c3 != std::string::npos;
      if (ok) row.name = line.substr(end, c3 - end);
    }
    if (!ok) throw ConfigError(path.string() + ":" + std::to_string(number) + ": error: expected step,node,function,kind (step and node whole numbers)");
    if (out.empty() || out.back().node != row.node || out.back().name != row.name) out.push_back(std::move(row));
  }
  return out;
}

ReplayInputs replayOfFiles(const std::vector<ReplayTraceFile>& files, const Field& field, const TraceImageConfig& pitch,
                           std::string title) {
  ReplayInputs in;
  in.page.title = std::move(title);
  in.page.field = field;
  in.page.pitch = pitch;
  if (files.empty()) return in;
  // Rows as the page keeps them (a little under its share, so that it thins nothing again).
  const long rowsEach = std::max(2L, static_cast<long>(kReplayMaxRows / files.size()) - 2);
  bool oneFolder = true;
  std::map<fs::path, json> summaries;  // summary.json of each folder, read once
  for (const ReplayTraceFile& f : files) {
    ReplayTrace t;
    t.label = f.label.empty() ? traceFileEnvironment(f.path) : f.label;
    t.set = f.set.empty() ? t.label : f.set;
    t.trace = readTracePicture(f.path.string(), 0, std::numeric_limits<long>::max(), rowsEach);
    if (t.trace.rows.empty()) throw ConfigError(f.path.string() + ": error: no steps");
    if (const fs::path log = nodeLogBeside(f.path); !log.empty()) t.nodes = readNodeLog(log);
    // Its episode in the summary.json beside it: the one of its environment, a test if its file is a test's.
    const fs::path folder = fs::absolute(f.path).parent_path();
    if (!summaries.contains(folder)) summaries[folder] = summaryBeside(f.path);
    const json& summary = summaries[folder];
    if (summary.is_object() && summary.contains("episodes") && summary["episodes"].is_array()) {
      const std::string env = traceFileEnvironment(f.path);
      const bool test = f.path.filename().string().rfind("test_", 0) == 0;
      const bool single = summary["episodes"].size() == 1;
      for (const json& e : summary["episodes"]) {
        if (!e.is_object() || (!single && (e.value("environment", "") != env || e.value("test", false) != test))) continue;
        addScalars(t.metrics, e.value("metrics", json::object()), "", {"start_step"});
        break;
      }
    }
    oneFolder = oneFolder && fs::absolute(f.path).parent_path() == fs::absolute(files.front().path).parent_path();
    in.page.traces.push_back(std::move(t));
  }
  if (!oneFolder) return in;  // the run's numbers and graph only when every trace is of one run
  const json& summary = summaries[fs::absolute(files.front().path).parent_path()];
  if (summary.is_object()) {
    for (const char* key : {"scenario", "backend", "controller", "seed"}) {
      if (summary.contains(key)) in.page.metrics.emplace_back(key, shown(summary[key]));
    }
    if (summary.contains("evolution")) {
      const json& e = summary["evolution"];
      for (const char* key : {"generations_done", "population", "best_fitness"}) {
        if (e.contains(key)) in.page.metrics.emplace_back(key, shown(e[key]));
      }
    }
    if (summary.contains("chosen")) addScalars(in.page.metrics, summary["chosen"], "chosen ");
    addScalars(in.page.metrics, summary.value("test_metrics", json::object()), "tests: ", {"start_step"});
    if (!summary.contains("test_metrics")) addScalars(in.page.metrics, summary.value("metrics", json::object()), "mean: ", {"start_step"});
  }
  // The graph: the run's individual.svg if it drew one (Graphviz lays it out once), else its DOT.
  const auto readBeside = [&](const char* name) {
    const fs::path file = files.front().path.parent_path() / name;
    std::error_code ec;
    try {
      return fs::is_regular_file(file, ec) ? readInputFile(file.string()) : std::string();
    } catch (const std::exception&) {
      return std::string();  // unreadable: the page goes without the graph
    }
  };
  in.page.graphSvg = readBeside("individual.svg");
  if (in.page.graphSvg.empty()) in.graphDot = readBeside("individual.dot");
  return in;
}

std::string replayTitle(const Scenario& scenario) {
  return scenario.name + " | " + std::string(backendName(scenario.world.backend)) + " | " + scenario.controller.type + " | seed " +
         std::to_string(scenario.seed);
}

std::vector<ReplayTraceFile> runTraceFiles(const Scenario& scenario, const fs::path& folder) {
  std::vector<ReplayTraceFile> out;
  if (!scenario.output.traceCsv) return out;
  const auto add = [&](const Environment& e, bool test) {
    const fs::path path = folder / episodeTraceFileName(scenario, e, test);
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) out.push_back({path, test ? e.name : "training " + e.name, {}});  // a label each, even where a test has a training episode's name
  };
  for (const Environment& e : scenario.task.testEnvironments) add(e, true);
  // A long training (chapter 4's 2000 episodes) shows as the trace pictures do: at most
  // kMaxTraceLayers episodes, evenly spaced from the first to the last.
  for (std::size_t i : shownLayers(scenario.task.environments.size())) add(scenario.task.environments[i], false);
  return out;
}

}  // namespace gnplab
