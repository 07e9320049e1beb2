#include "tools/gnplab/run_scenario.hpp"

#include <chrono>
#include <nlohmann/json.hpp>

#include "sim/csv.hpp"
#include "sim/number_text.hpp"
#include "sim/random.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/q_table_file.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab {

namespace {

EpisodeResult runEpisodeOf(World& world, Controller& controller, const Environment& env, const Scenario& scenario,
                           bool test, std::uint64_t seed) {
  world.reset(env.start);
  controller.reset(seed);
  TraceRecorder trace(env.steps);
  MetricsAccumulator metrics(scenario.metrics, env.steps);
  trace.start(world.state());
  const RewardFunction reward = test ? RewardFunction{} : scenario.task.reward;
  EpisodeResult out;
  out.environment = env.name;
  out.test = test;
  out.end = runEpisode(world, controller, env.steps, reward, scenario.task.termination, [&](const StepView& v) {
    trace.record(v.state, v.command);
    metrics.add(v.after, v.state);
  });
  metrics.finish();
  out.trace = trace.take();
  out.total = metrics.total();
  out.late = metrics.late();
  out.windows = metrics.windows();
  return out;
}

}  // namespace

RunResult runScenario(const Scenario& scenario) {
  const std::unique_ptr<World> world = makeWorld(scenario.world);
  const std::unique_ptr<Controller> controller = scenario.controller.make();
  RunResult result;
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t index = 0;
  for (const Environment& env : scenario.task.environments) {
    // Episode k of the run draws from its own stream of the run seed.
    result.episodes.push_back(runEpisodeOf(*world, *controller, env, scenario, false, deriveSeed(scenario.seed, {index++})));
  }
  for (const Environment& env : scenario.task.testEnvironments) {
    result.episodes.push_back(runEpisodeOf(*world, *controller, env, scenario, true, deriveSeed(scenario.seed, {index++})));
  }
  result.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.artefacts = controller->artefacts();
  return result;
}

long RunResult::steps() const {
  long n = 0;
  for (const EpisodeResult& e : episodes) n += e.end.steps;
  return n;
}

MetricValues RunResult::mean(bool test, SpanMetrics EpisodeResult::*span) const {
  std::vector<MetricValues> spans;
  for (const EpisodeResult& e : episodes) {
    if (e.test == test) spans.push_back(metricValues(e.*span));
  }
  return meanMetrics(spans);
}

namespace {

using Json = nlohmann::ordered_json;

Json metricsJson(const MetricValues& values) {
  Json j = Json::object();
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) {
      j[std::string(kSpanMetrics[i].name)] = nullptr;
    } else if (kSpanMetrics[i].integer && v == std::floor(v)) {
      j[std::string(kSpanMetrics[i].name)] = static_cast<long long>(v);
    } else {
      j[std::string(kSpanMetrics[i].name)] = v;
    }
  }
  return j;
}

Json spanJson(const SpanMetrics& m) {
  Json j = {{"start_step", m.startStep}, {"steps", m.steps}};
  j.update(metricsJson(metricValues(m)));
  return j;
}

}  // namespace

std::string summaryJson(const Scenario& scenario, const RunResult& result) {
  Json j;
  j["format_version"] = 2;
  j["gnplab_version"] = kGnplabVersion;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.sourcePath;
  j["backend"] = backendName(scenario.world.backend);
  j["controller"] = scenario.controller.type;
  j["reward"] = rewardName(scenario.task.reward.kind);
  j["seed"] = scenario.seed;
  j["steps"] = result.steps();
  j["wall_time_s"] = result.wallTimeS;
  j["steps_per_second"] = result.wallTimeS > 0 ? static_cast<double>(result.steps()) / result.wallTimeS : 0.0;
  j["metrics"] = metricsJson(result.meanTotal(false));
  j["late_metrics"] = metricsJson(result.meanLate());
  if (!scenario.task.testEnvironments.empty()) j["test_metrics"] = metricsJson(result.meanTotal(true));
  Json episodes = Json::array();
  for (const EpisodeResult& e : result.episodes) {
    Json ej = {{"environment", e.environment}, {"test", e.test}, {"steps", e.end.steps}, {"terminated", e.end.terminated}};
    ej["metrics"] = spanJson(e.total);
    ej["late_metrics"] = spanJson(e.late);
    if (scenario.metrics.windowSteps > 0 && !e.test) {
      Json windows = Json::array();
      for (const SpanMetrics& w : e.windows) windows.push_back(spanJson(w));
      ej["window_steps"] = scenario.metrics.windowSteps;
      ej["windows"] = std::move(windows);
    }
    episodes.push_back(std::move(ej));
  }
  j["episodes"] = std::move(episodes);
  // Invalid UTF-8 in a name is replaced, never written raw: the file stays JSON.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string windowsCsv(const RunResult& result) {
  std::string out = "environment,start_step,steps";
  for (const SpanMetricInfo& m : kSpanMetrics) out.append(",").append(m.name);
  out += '\n';
  for (const EpisodeResult& e : result.episodes) {
    if (e.test) continue;
    for (const SpanMetrics& w : e.windows) {
      out += csvField(e.environment) + "," + std::to_string(w.startStep) + "," + std::to_string(w.steps);
      for (double v : metricValues(w)) appendCsvNumber(out, v);
      out += '\n';
    }
  }
  return out;
}

std::string traceFileName(const RunResult& result, const EpisodeResult& episode) {
  if (result.episodes.size() == 1) return "trace.csv";
  return (episode.test ? "test_trace_" : "trace_") + episode.environment + ".csv";
}

std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) throw std::runtime_error(outDir.string() + ": cannot create the output folder: " + ec.message());
  std::vector<std::filesystem::path> written;
  const auto write = [&](const std::string& name, const std::string& content) {
    writeFileAtomically(outDir / name, content);
    written.push_back(outDir / name);
  };
  write("scenario.resolved.yaml", scenario.resolvedYaml);
  if (scenario.output.traceCsv) {
    for (const EpisodeResult& e : result.episodes) write(traceFileName(result, e), traceToCsv(e.trace));
  }
  if (scenario.metrics.windowSteps > 0) write("windows.csv", windowsCsv(result));
  for (const Artefact& a : result.artefacts) {
    write(a.name + ".yaml", std::visit([](const auto& content) { return qTableYaml(content); }, a.content));
  }
  if (scenario.output.summaryJson) write("summary.json", summaryJson(scenario, result));
  return written;
}

}  // namespace gnplab
