#include "tools/gnplab/run_scenario.hpp"

#include <chrono>

#include "sim/episode.hpp"
#include "sim/number_text.hpp"
#include "tools/gnplab/atomic_file.hpp"
#include "tools/gnplab/json_writer.hpp"
#include "tools/gnplab/q_table_file.hpp"

namespace gnplab {

void applyOverrides(Scenario& scenario, const RunOverrides& overrides) {
  if (overrides.seed) scenario.seed = *overrides.seed;
  if (overrides.backend) scenario.world.backend = *overrides.backend;
  if (overrides.steps) scenario.steps = *overrides.steps;
}

RunResult runScenario(const Scenario& scenario) {
  const std::unique_ptr<World> world = makeWorld(scenario.world);
  const std::unique_ptr<Controller> controller = makeController(scenario);
  world->reset(scenario.start);
  controller->reset(scenario.seed);

  TraceRecorder trace(scenario.steps);
  MetricsAccumulator metrics(scenario.metrics, scenario.steps);
  trace.start(world->state());

  const auto t0 = std::chrono::steady_clock::now();
  runEpisode(*world, *controller, scenario.steps, scenario.reward, [&](const StepView& v) {
    trace.record(v.state, v.command);
    metrics.add(v.after, v.state);
  });
  const auto t1 = std::chrono::steady_clock::now();
  metrics.finish();

  RunResult result;
  result.trace = trace.take();
  result.total = metrics.total();
  result.late = metrics.late();
  if (const auto* rl = dynamic_cast<const FuzzyRlController*>(controller.get()); rl != nullptr && rl->params().learn) {
    result.qTableYaml = qTableYaml(*rl);
  }
  result.windows = metrics.windows();
  result.wallTimeS = std::chrono::duration<double>(t1 - t0).count();
  return result;
}

namespace {

void writeSpan(JsonWriter& json, const SpanMetrics& m) {
  json.field("mean_abs_ball_angle_deg", m.meanAbsBallAngleDeg)
      .field("desired_speed_fraction", m.desiredSpeedFraction)
      .field("wall_close_steps", m.wallCloseSteps)
      .field("wall_collisions", m.wallCollisions)
      .field("final_ball_distance_cm", m.finalBallDistanceCm);
}

}  // namespace

std::string summaryJson(const Scenario& scenario, const RunResult& result) {
  JsonWriter json;
  json.beginObject()
      .field("format_version", 1)
      .field("scenario", scenario.name)
      .field("scenario_file", scenario.sourcePath)
      .field("backend", backendName(scenario.world.backend))
      .field("controller", controllerTypeName(scenario.controller.type))
      .field("reward", rewardName(scenario.reward.kind))
      .field("seed", scenario.seed)
      .field("steps", scenario.steps)
      .field("wall_time_s", result.wallTimeS)
      .field("steps_per_second", result.wallTimeS > 0 ? static_cast<double>(scenario.steps) / result.wallTimeS : 0.0);
  json.key("metrics").beginObject();
  writeSpan(json, result.total);
  json.endObject();
  json.key("late_metrics").beginObject().field("from_step", result.late.startStep).field("steps", result.late.steps);
  writeSpan(json, result.late);
  json.endObject();
  if (scenario.metrics.windowSteps > 0) {
    json.field("window_steps", scenario.metrics.windowSteps);
    json.key("windows").beginArray();
    for (const SpanMetrics& w : result.windows) {
      json.beginObject().field("start_step", w.startStep).field("steps", w.steps);
      writeSpan(json, w);
      json.endObject();
    }
    json.endArray();
  }
  json.endObject();
  return json.str();
}

std::string windowsCsv(const std::vector<SpanMetrics>& windows) {
  std::string out = "start_step,steps,mean_abs_ball_angle_deg,desired_speed_fraction,wall_close_steps,wall_collisions,final_ball_distance_cm\n";
  for (const SpanMetrics& w : windows) {
    const double values[] = {static_cast<double>(w.startStep), static_cast<double>(w.steps), w.meanAbsBallAngleDeg,
                             w.desiredSpeedFraction, static_cast<double>(w.wallCloseSteps),
                             static_cast<double>(w.wallCollisions), w.finalBallDistanceCm};
    for (double v : values) {
      appendNumber(out, v);
      out += ',';
    }
    out.back() = '\n';
  }
  return out;
}

std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) throw std::runtime_error(outDir.string() + ": cannot create the output folder: " + ec.message());
  std::vector<std::filesystem::path> written;
  const auto write = [&](const char* name, const std::string& content) {
    writeFileAtomically(outDir / name, content);
    written.push_back(outDir / name);
  };
  if (scenario.output.traceCsv) write("trace.csv", traceToCsv(result.trace));
  if (scenario.metrics.windowSteps > 0) write("windows.csv", windowsCsv(result.windows));
  if (!result.qTableYaml.empty()) write("q_table.yaml", result.qTableYaml);
  if (scenario.output.summaryJson) write("summary.json", summaryJson(scenario, result));
  return written;
}

}  // namespace gnplab
