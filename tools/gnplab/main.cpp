/// gnplab: the command line. Loads and validates scenarios, runs them, writes outputs.
#include <charconv>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/gnplab/config_node.hpp"
#include "tools/gnplab/run_scenario.hpp"
#include "tools/gnplab/scenario.hpp"

namespace {

using namespace gnplab;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the run itself failed (I/O, physics)
constexpr int kExitUsage = 2;    // bad command line or invalid input file

constexpr const char* kMainHelp = R"(gnplab - Genetic Network Programming with Fuzzy-RL nodes for FIRA robot soccer

usage: gnplab <command> [options]

commands:
  run SCENARIO.yaml --out DIR     run a scenario and write its numbers and pictures into DIR
  validate SCENARIO.yaml...       check scenario files without running them
  help [COMMAND]                  show help (also: gnplab COMMAND --help)

exit status: 0 success, 1 the run failed, 2 bad command line or invalid input.
The scenario format and every key's default are documented in README.md.
)";

constexpr const char* kRunHelp = R"(usage: gnplab run SCENARIO.yaml --out DIR [options]

Runs the scenario's episode and writes into DIR (created if needed; every file is written
under a temporary name and renamed, so earlier results are never left half-overwritten):
  summary.json   scenario, backend, seed, steps, wall time and the metrics of the run
  trace.csv      one row per step: robot pose, speed, wheel commands, ball position
  windows.csv    per-window metrics, when metrics.window_steps > 0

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

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T>
T parseInteger(std::string_view option, std::string_view text) {
  T value{};
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc{} || res.ptr != text.data() + text.size()) {
    throw UsageError(std::string(option) + ": expected a non-negative integer, got '" + std::string(text) + "'");
  }
  return value;
}

int cmdRun(const std::vector<std::string>& args) {
  std::optional<std::string> scenarioPath;
  std::optional<std::filesystem::path> out;
  RunOverrides overrides;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto next = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + ": expects a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kRunHelp;
      return kExitOk;
    } else if (a == "--out") {
      out = next();
    } else if (a == "--seed") {
      overrides.seed = parseInteger<std::uint64_t>(a, next());
    } else if (a == "--steps") {
      overrides.steps = parseInteger<long>(a, next());
      if (*overrides.steps < 1) throw UsageError("--steps: expected at least 1");
    } else if (a == "--backend") {
      const std::string& name = next();
      overrides.backend = parseBackend(name);
      if (!overrides.backend) throw UsageError("--backend: expected kinematic or box2d, got '" + name + "'");
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "' (see gnplab run --help)");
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
  const auto written = writeRunOutputs(scenario, result, *out);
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
  return kExitOk;
}

int cmdValidate(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("validate: missing SCENARIO.yaml (see gnplab validate --help)");
  int status = kExitOk;
  for (const std::string& a : args) {
    if (a == "-h" || a == "--help") {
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

int dispatch(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "-h" || argv[0] == "--help") {
    std::cout << kMainHelp;
    return argv.empty() ? kExitUsage : kExitOk;
  }
  const std::string& command = argv[0];
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (command == "run") return cmdRun(rest);
  if (command == "validate") return cmdValidate(rest);
  if (command == "help") {
    const std::string topic = rest.empty() ? "" : rest[0];
    std::cout << (topic == "run" ? kRunHelp : topic == "validate" ? kValidateHelp : kMainHelp);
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
