/// gnplab replay TRACE.csv... --out replay.html
#include <iostream>
#include <optional>

#include "tools/experiment/report/replay_report.hpp"
#include "tools/experiment/report/run_report.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::cli {

namespace {

struct ReplayOptions {
  std::vector<std::string> traces;
  std::vector<std::string> labels;
  std::filesystem::path out;
  std::optional<std::string> scenario;
  std::string title;
  bool overlay = false;
};

int replay(const ReplayOptions& o) {
  if (o.labels.size() > o.traces.size()) throw UsageError("replay: more --label options than traces");
  std::vector<std::string> inputs = o.traces;
  // The pitch: the named scenario's, else that of the run the first trace is from.
  std::optional<std::string> scenarioFile = o.scenario;
  if (!scenarioFile) {
    const std::filesystem::path beside = std::filesystem::path(o.traces.front()).parent_path() / "scenario.resolved.yaml";
    std::error_code ec;
    if (std::filesystem::is_regular_file(beside, ec)) scenarioFile = beside.string();
  }
  if (scenarioFile) inputs.push_back(*scenarioFile);
  checkOutputPath(o.out, inputs);
  Field field;
  TraceImageConfig pitch;
  std::string title = o.title;
  if (scenarioFile) {
    const Scenario scenario = loadScenario(*scenarioFile);
    field = scenario.world.field;
    pitch = scenario.render.trace;
    if (title.empty()) title = replayTitle(scenario);
  }
  std::vector<ReplayTraceFile> files;
  for (std::size_t i = 0; i < o.traces.size(); ++i) {
    ReplayTraceFile f{o.traces[i], i < o.labels.size() ? o.labels[i] : std::string(), {}};
    if (o.overlay) f.set = "together";
    files.push_back(std::move(f));
  }
  if (title.empty()) title = "gnplab replay: " + std::filesystem::path(o.traces.front()).filename().string();
  ReplayInputs page = replayOfFiles(files, field, pitch, title);  // every input read and checked before anything is written
  writeReplayPage(o.out, std::move(page));
  std::cout << o.out.string() << '\n';
  return kExitOk;
}

}  // namespace

void addReplayCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "an HTML page that animates saved traces (one file, works offline)");
  cmd->add_option("traces", o->traces, "trace.csv files written by gnplab run")->required();
  cmd->add_option("--out", o->out, "the page to write (replay.html)")->required();
  cmd->add_option("--label", o->labels, "the name of the next trace in the page's list, once per trace (default: its environment)");
  cmd->add_option("--scenario", o->scenario, "take the pitch and its drawing from a scenario (default: scenario.resolved.yaml beside the first trace)");
  cmd->add_option("--title", o->title, "the page's title (default: scenario, backend, controller and seed)");
  cmd->add_flag("--overlay", o->overlay, "show every trace together on the pitch from the start (default: one at a time)");
  cmd->footer("The page plays the traces on the pitch with their time series (angle from the ball, speed,\n"
              "distance from the nearest wall). A node log beside a trace (test_nodes_ENV.csv beside\n"
              "test_trace_ENV.csv) adds the node in charge per step, and individual.dot and summary.json\n"
              "beside them the graph and the run's numbers. Keys: space, arrows, Home, End, + and -.\n"
              "Nothing is fetched: the page opens offline and can be sent as it is. See docs/replay.md.");
  cmd->callback([o, &status] { status = replay(*o); });
}

}  // namespace gnplab::cli
