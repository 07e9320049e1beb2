/// gnplab: the command line. Loads and validates scenarios, runs them, writes outputs.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/fuzzy/fll_export.hpp"
#include "render/offscreen_context.hpp"
#include "render/render_error.hpp"
#include "render/trace_image.hpp"
#include "tools/gnplab/atomic_file.hpp"
#include "tools/gnplab/config_node.hpp"
#include "tools/gnplab/pictures.hpp"
#include "tools/gnplab/run_scenario.hpp"
#include "tools/gnplab/scenario.hpp"
#include "tools/gnplab/sweep.hpp"

namespace {

using namespace gnplab;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the run itself failed (I/O, physics)
constexpr int kExitUsage = 2;    // bad command line or invalid input file

constexpr const char* kMainHelp = R"(gnplab - Genetic Network Programming with Fuzzy-RL nodes for FIRA robot soccer

usage: gnplab <command> [options]

commands:
  run SCENARIO.yaml --out DIR           run a scenario and write its numbers and pictures into DIR
  validate SCENARIO.yaml...             check scenario files without running them
  render TRACE.csv... --out PNG         redraw saved traces (several: one image, a legend)
  sweep SCENARIO.yaml... --out DIR      many seeds (and backends) in parallel: mean and spread
  export-fll SCENARIO.yaml --out DIR    write the scenario's fuzzy systems as fuzzylite FLL
  help [COMMAND]                        show help (also: gnplab COMMAND --help)

exit status: 0 success, 1 the run failed, 2 bad command line or invalid input.
The scenario format and every key's default are documented in README.md.
)";

constexpr const char* kRunHelp = R"(usage: gnplab run SCENARIO.yaml --out DIR [options]

Runs the scenario's episode and writes into DIR (created if needed; every file is written
under a temporary name and renamed, so earlier results are never left half-overwritten):
  summary.json   scenario, backend, seed, steps, wall time and the metrics of the run
  trace.csv      one row per step: robot pose, speed, wheel commands, ball position
  trace.png      the trace on the pitch (robot white, ball red), unless output.trace_png is false
  windows.csv    per-window metrics, when metrics.window_steps > 0
  windows_ball_angle.png/.csv   plot of mean |angle from ball| per window, and its data

Pictures are drawn headless (OSMesa). If they cannot be drawn, the numeric outputs are
still written, the error is reported and the exit status is 1.

options:
  --out DIR                 output folder (required)
  --seed N                  override run.seed (a non-negative integer)
  --backend kinematic|box2d override world.backend
  --steps N                 override run.steps
  --quiet                   print nothing but errors
  -h, --help                show this help
)";

constexpr const char* kValidateHelp = R"(usage: gnplab validate SCENARIO.yaml...

Checks each file: YAML syntax, unknown keys, types and ranges. Prints "ok: FILE" for each
valid file and a located error (file:line:column: key: problem) for the first problem of
an invalid one. Exit status 2 if any file is invalid.
)";

constexpr const char* kRenderHelp = R"(usage: gnplab render TRACE.csv [TRACE.csv...] --out FILE.png [options]

Redraws traces written by gnplab run. Several traces go into one image, each in its own
colour with a legend (e.g. the kinematic and Box2D runs of one scenario).

options:
  --out FILE.png        the image to write (required)
  --label NAME          legend name of the next trace, once per trace (default: the
                        trace's folder name for trace.csv, else the file name)
  --caption TEXT        a line under the pitch
  --px-per-cm N         scale (default 4: the pitch is 880 x 720 px)
  --width-px N          image width instead: the scale is chosen to fill it
  --from STEP, --to STEP   draw only the steps in this range (e.g. early learning)
  --scenario S.yaml     take the pitch size and render settings from a scenario
  -h, --help            show this help
)";

constexpr const char* kExportFllHelp = R"(usage: gnplab export-fll SCENARIO.yaml --out DIR

Writes every fuzzy system of the scenario's controller as DIR/NAME.fll (steering.fll,
speed.fll) in fuzzylite's FLL format: a Takagi-Sugeno engine with Constant outputs and the
WeightedAverage defuzzifier, which computes the same centre of mass as gnplab.
)";

constexpr const char* kSweepHelp = R"(usage: gnplab sweep SCENARIO.yaml [SCENARIO.yaml...] --out DIR [options]

Runs every scenario for several seeds (and backends) in parallel and writes into DIR:
  sweep.csv      one row per run: scenario, backend, seed and its metrics
  sweep.json     per scenario and backend: mean and sample standard deviation of each metric
                 (late_mean_abs_ball_angle_deg: from metrics.late_from_step on)
  windows_ball_angle.png/.csv   the per-window mean |angle from ball|, averaged over seeds
Results are the same whatever the thread count: every run is a pure function of its
scenario, backend and seed.

options:
  --out DIR                 output folder (required)
  --seeds N                 seeds per scenario and backend (default 10)
  --first-seed S            the first seed (default 1)
  --backend kinematic|box2d|both   backends to run (default: each scenario's own)
  --steps N                 override run.steps
  --threads N               worker threads (default: all cores)
  --quiet                   print nothing but errors
)";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Walks a command's arguments: options, their values, positional arguments.
class ArgReader {
 public:
  explicit ArgReader(const std::vector<std::string>& args) : m_args(args) {}
  /// The next argument, or nullptr at the end.
  const std::string* next() { return m_i < m_args.size() ? &m_args[m_i++] : nullptr; }
  /// The value of the option just read.
  const std::string& value() {
    if (m_i >= m_args.size()) throw UsageError(m_args[m_i - 1] + ": expects a value");
    return m_args[m_i++];
  }

 private:
  const std::vector<std::string>& m_args;
  std::size_t m_i = 0;
};

bool isHelp(const std::string& a) { return a == "-h" || a == "--help"; }
bool isOption(const std::string& a) { return !a.empty() && a[0] == '-'; }
[[noreturn]] void unknownOption(const std::string& a, const char* command) {
  throw UsageError("unknown option '" + a + "' (see gnplab " + command + " --help)");
}

double parseNumber(std::string_view option, std::string_view text) {
  double value = 0.0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc{} || res.ptr != text.data() + text.size()) {
    throw UsageError(std::string(option) + ": expected a number, got '" + std::string(text) + "'");
  }
  return value;
}

template <class T>
T parseInteger(std::string_view option, std::string_view text) {
  T value{};
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc{} || res.ptr != text.data() + text.size()) {
    throw UsageError(std::string(option) + ": expected a non-negative integer, got '" + std::string(text) + "'");
  }
  return value;
}

/// Draw the pictures once the numbers are written: a drawing failure is reported, keeps the
/// numbers and makes the exit status 1.
template <class Draw>
int drawPictures(Draw&& draw, const std::filesystem::path& out, std::vector<std::filesystem::path>& written) {
  try {
    const auto pictures = draw();
    written.insert(written.end(), pictures.begin(), pictures.end());
    return kExitOk;
  } catch (const RenderError& e) {
    std::cerr << "gnplab: error: cannot draw the pictures: " << e.what() << "\n"
              << "gnplab: the numeric outputs were written to " << out.string() << '\n';
    return kExitFailure;
  }
}

int cmdRun(const std::vector<std::string>& args) {
  std::optional<std::string> scenarioPath;
  std::optional<std::filesystem::path> out;
  RunOverrides overrides;
  bool quiet = false;
  ArgReader reader(args);
  while (const std::string* arg = reader.next()) {
    const std::string& a = *arg;
    if (isHelp(a)) {
      std::cout << kRunHelp;
      return kExitOk;
    } else if (a == "--out") {
      out = reader.value();
    } else if (a == "--seed") {
      overrides.seed = parseInteger<std::uint64_t>(a, reader.value());
    } else if (a == "--steps") {
      overrides.steps = parseInteger<long>(a, reader.value());
      if (*overrides.steps < 1) throw UsageError("--steps: expected at least 1");
    } else if (a == "--backend") {
      const std::string& name = reader.value();
      overrides.backend = parseBackend(name);
      if (!overrides.backend) throw UsageError("--backend: expected kinematic or box2d, got '" + name + "'");
    } else if (a == "--quiet") {
      quiet = true;
    } else if (isOption(a)) {
      unknownOption(a, "run");
    } else if (!scenarioPath) {
      scenarioPath = a;
    } else {
      throw UsageError("unexpected argument '" + a + "': run takes one scenario");
    }
  }
  if (!scenarioPath) throw UsageError("run: missing SCENARIO.yaml (see gnplab run --help)");
  if (!out) throw UsageError("run: missing --out DIR (see gnplab run --help)");

  Scenario scenario = loadScenario(*scenarioPath);  // nothing is written before this succeeds
  applyOverrides(scenario, overrides);
  if (!quiet) {
    std::cerr << "gnplab: running " << scenario.name << " (" << backendName(scenario.world.backend) << ", "
              << controllerTypeName(scenario.controller.type) << ", " << scenario.steps << " steps, seed "
              << scenario.seed << ")\n";
  }
  const RunResult result = runScenario(scenario);
  auto written = writeRunOutputs(scenario, result, *out);
  const int status = drawPictures([&] { return writeRunPictures(scenario, result, *out); }, *out, written);
  if (!quiet) {
    const SpanMetrics& m = result.total;
    std::fprintf(stderr,
                 "gnplab: %ld steps in %.3f s (%.0f steps/s): mean |angle from ball| %.2f deg, "
                 "final distance %.1f cm, desired speed %.0f%%, %ld steps near a wall, %ld collisions\n",
                 scenario.steps, result.wallTimeS, result.wallTimeS > 0 ? static_cast<double>(scenario.steps) / result.wallTimeS : 0.0,
                 m.meanAbsBallAngleDeg, m.finalBallDistanceCm, 100.0 * m.desiredSpeedFraction, m.wallCloseSteps,
                 m.wallCollisions);
    for (const auto& path : written) std::cout << path.string() << '\n';
  }
  return status;
}

int cmdRender(const std::vector<std::string>& args) {
  std::vector<std::string> traces;
  std::vector<std::string> labels;
  std::optional<std::filesystem::path> out;
  std::optional<std::string> scenarioPath;
  std::optional<double> pxPerCm;
  std::optional<int> widthPx;
  long from = 0, to = std::numeric_limits<long>::max();
  std::string caption;
  ArgReader reader(args);
  while (const std::string* arg = reader.next()) {
    const std::string& a = *arg;
    if (isHelp(a)) {
      std::cout << kRenderHelp;
      return kExitOk;
    } else if (a == "--out") {
      out = reader.value();
    } else if (a == "--label") {
      labels.push_back(reader.value());
    } else if (a == "--caption") {
      caption = reader.value();
    } else if (a == "--scenario") {
      scenarioPath = reader.value();
    } else if (a == "--px-per-cm") {
      pxPerCm = parseNumber(a, reader.value());
      if (!(*pxPerCm >= 0.5 && *pxPerCm <= 100.0)) throw UsageError("--px-per-cm: expected a number in [0.5, 100]");
    } else if (a == "--width-px") {
      widthPx = parseInteger<int>(a, reader.value());
      if (*widthPx < 200 || *widthPx > OffscreenContext::kMaxSide) throw UsageError("--width-px: expected 200 to 16384");
    } else if (a == "--from") {
      from = parseInteger<long>(a, reader.value());
    } else if (a == "--to") {
      to = parseInteger<long>(a, reader.value());
    } else if (isOption(a)) {
      unknownOption(a, "render");
    } else {
      traces.push_back(a);
    }
  }
  if (traces.empty()) throw UsageError("render: missing TRACE.csv (see gnplab render --help)");
  if (!out) throw UsageError("render: missing --out FILE.png (see gnplab render --help)");
  if (labels.size() > traces.size()) throw UsageError("render: more --label options than traces");

  Field field;
  TraceImageOptions options;
  if (scenarioPath) {
    const Scenario scenario = loadScenario(*scenarioPath);
    field = scenario.world.field;
    options = scenario.render.trace;
  }
  if (pxPerCm) options.pxPerCm = *pxPerCm;
  if (widthPx) options.widthPx = *widthPx;
  if (from > to) throw UsageError("render: --from is after --to");
  options.caption = caption;

  std::vector<Trace> loaded;
  loaded.reserve(traces.size());
  for (const std::string& path : traces) {
    std::ifstream in(path);
    if (!in) throw UsageError(path + ": cannot open file");
    try {
      loaded.push_back(parseTraceCsv(in, path));
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    std::erase_if(loaded.back().rows, [&](const TraceRow& r) { return r.step < from || r.step > to; });
    if (loaded.back().rows.empty()) throw UsageError(path + ": no steps between --from and --to");
  }
  std::vector<TraceLayer> layers;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const std::filesystem::path p(traces[i]);
    const std::string fallback = p.stem() == "trace" && p.has_parent_path() ? p.parent_path().filename().string()
                                                                            : p.stem().string();
    layers.push_back({&loaded[i], i < labels.size() ? labels[i] : fallback});
  }
  OffscreenContext context;
  writePng(*out, renderTraceImage(context, field, layers, options));
  std::cout << out->string() << '\n';
  return kExitOk;
}

int cmdValidate(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("validate: missing SCENARIO.yaml (see gnplab validate --help)");
  int status = kExitOk;
  for (const std::string& a : args) {
    if (isHelp(a)) {
      std::cout << kValidateHelp;
      return kExitOk;
    }
  }
  for (const std::string& path : args) {
    try {
      (void)loadScenario(path);
      std::cout << "ok: " << path << '\n';
    } catch (const ConfigError& e) {
      std::cerr << e.what() << '\n';
      status = kExitUsage;
    }
  }
  return status;
}

int cmdSweep(const std::vector<std::string>& args) {
  SweepOptions options;
  std::optional<std::filesystem::path> out;
  ArgReader reader(args);
  while (const std::string* arg = reader.next()) {
    const std::string& a = *arg;
    if (isHelp(a)) {
      std::cout << kSweepHelp;
      return kExitOk;
    } else if (a == "--out") {
      out = reader.value();
    } else if (a == "--seeds") {
      options.seeds = parseInteger<int>(a, reader.value());
      if (options.seeds < 1) throw UsageError("--seeds: expected at least 1");
    } else if (a == "--first-seed") {
      options.firstSeed = parseInteger<std::uint64_t>(a, reader.value());
    } else if (a == "--steps") {
      options.steps = parseInteger<long>(a, reader.value());
      if (*options.steps < 1) throw UsageError("--steps: expected at least 1");
    } else if (a == "--threads") {
      options.threads = parseInteger<int>(a, reader.value());
      if (options.threads < 1) throw UsageError("--threads: expected at least 1");
    } else if (a == "--backend") {
      const std::string& name = reader.value();
      if (name == "both") {
        options.backends = {Backend::Kinematic, Backend::Box2D};
      } else if (const auto b = parseBackend(name)) {
        options.backends = {*b};
      } else {
        throw UsageError("--backend: expected kinematic, box2d or both, got '" + name + "'");
      }
    } else if (a == "--quiet") {
      options.quiet = true;
    } else if (isOption(a)) {
      unknownOption(a, "sweep");
    } else {
      options.scenarioPaths.push_back(a);
    }
  }
  if (options.scenarioPaths.empty()) throw UsageError("sweep: missing SCENARIO.yaml (see gnplab sweep --help)");
  if (!out) throw UsageError("sweep: missing --out DIR (see gnplab sweep --help)");
  const SweepResult result = runSweep(options);
  auto written = writeSweepOutputs(result, *out);
  const int status = drawPictures([&] { return writeSweepPictures(result, *out); }, *out, written);
  if (!options.quiet) {
    std::cout << sweepTable(result);
    for (const auto& path : written) std::cout << path.string() << '\n';
  }
  return status;
}

int cmdExportFll(const std::vector<std::string>& args) {
  std::optional<std::string> scenarioPath;
  std::optional<std::filesystem::path> out;
  ArgReader reader(args);
  while (const std::string* arg = reader.next()) {
    const std::string& a = *arg;
    if (isHelp(a)) {
      std::cout << kExportFllHelp;
      return kExitOk;
    } else if (a == "--out") {
      out = reader.value();
    } else if (isOption(a)) {
      unknownOption(a, "export-fll");
    } else if (!scenarioPath) {
      scenarioPath = a;
    } else {
      throw UsageError("unexpected argument '" + a + "': export-fll takes one scenario");
    }
  }
  if (!scenarioPath || !out) throw UsageError("export-fll: expected SCENARIO.yaml --out DIR (see gnplab export-fll --help)");
  const Scenario scenario = loadScenario(*scenarioPath);
  std::vector<const FuzzySystem*> systems;
  if (scenario.controller.type == ControllerType::Fuzzy) {
    systems.push_back(&scenario.controller.fuzzy.steering->system);
    if (scenario.controller.fuzzy.speed) systems.push_back(&scenario.controller.fuzzy.speed->system);
  }
  if (systems.empty()) throw UsageError(*scenarioPath + ": the controller has no fuzzy systems");
  std::filesystem::create_directories(*out);
  for (const FuzzySystem* system : systems) {
    const std::filesystem::path path = *out / (fllIdentifier(system->name()) + ".fll");
    writeFileAtomically(path, toFll(*system));
    std::cout << path.string() << '\n';
  }
  return kExitOk;
}

int dispatch(const std::vector<std::string>& argv) {
  if (argv.empty() || isHelp(argv[0])) {
    std::cout << kMainHelp;
    return argv.empty() ? kExitUsage : kExitOk;
  }
  const std::string& command = argv[0];
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (command == "run") return cmdRun(rest);
  if (command == "validate") return cmdValidate(rest);
  if (command == "render") return cmdRender(rest);
  if (command == "export-fll") return cmdExportFll(rest);
  if (command == "sweep") return cmdSweep(rest);
  if (command == "help") {
    const std::string topic = rest.empty() ? "" : rest[0];
    std::cout << (topic == "run"        ? kRunHelp
                  : topic == "validate" ? kValidateHelp
                  : topic == "render"   ? kRenderHelp
                  : topic == "export-fll" ? kExportFllHelp
                  : topic == "sweep"      ? kSweepHelp
                                        : kMainHelp);
    return kExitOk;
  }
  throw UsageError("unknown command '" + command + "' (see gnplab --help)");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "gnplab: error: " << e.what() << '\n';
    return kExitUsage;
  } catch (const ConfigError& e) {
    std::cerr << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "gnplab: error: " << e.what() << '\n';
    return kExitFailure;
  }
}
