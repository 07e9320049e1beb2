#include "tools/experiment/report/run_report.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include "sim/csv.hpp"
#include "sim/number_text.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/q_table_file.hpp"
#include "tools/scenario/version.hpp"
#include "tools/experiment/report/summary_json.hpp"

namespace gnplab {

namespace {

using Json = nlohmann::ordered_json;

Json spanJson(const SpanMetrics& m) {
  Json j = {{"start_step", m.startStep}, {"steps", m.steps}};
  j.update(metricsJson(metricValues(m)));
  return j;
}

}  // namespace

nlohmann::ordered_json metricsJson(const MetricValues& values) {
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

nlohmann::ordered_json summaryJsonHead(const Scenario& scenario) {
  Json j;
  j["format_version"] = 2;
  j["gnplab_version"] = kGnplabVersion;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.sourcePath;
  j["backend"] = backendName(scenario.world.backend);
  j["controller"] = scenario.controller.type;
  return j;
}

std::string summaryJson(const Scenario& scenario, const RunResult& result) {
  Json j = summaryJsonHead(scenario);
  j["reward"] = rewardName(scenario.task.reward.kind);
  j["seed"] = scenario.seed;
  j["interrupted"] = result.interrupted;  // the training stopped early on SIGINT or SIGTERM
  j["steps"] = result.steps();
  // How it ran, apart from what it computed: the one part of the file that differs between two
  // runs of the same scenario and seed.
  j["execution"] = {{"wall_time_s", result.wallTimeS},
                    {"steps_per_second", result.wallTimeS > 0 ? static_cast<double>(result.steps()) / result.wallTimeS : 0.0}};
  j["metrics"] = metricsJson(result.meanTotal(false));
  j["late_metrics"] = metricsJson(result.meanLate());
  if (!scenario.task.testEnvironments.empty()) j["test_metrics"] = metricsJson(result.meanTotal(true));
  j["episodes"] = episodesJson(scenario, result);
  // Invalid UTF-8 in a name is replaced, never written raw: the file stays JSON.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

nlohmann::ordered_json episodesJson(const Scenario& scenario, const RunResult& result) {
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
  return episodes;
}

std::string stateVisitsCsv(const QTableArtefact& table) {
  long total = 0;
  for (long v : table.visits) total += v;
  std::string out = "state,name,visits,fraction\n";
  for (std::size_t s = 0; s < table.visits.size(); ++s) {
    out += std::to_string(s) + "," + csvField(table.states[s]) + "," + std::to_string(table.visits[s]);
    appendCsvNumber(out, total > 0 ? static_cast<double>(table.visits[s]) / static_cast<double>(total) : 0.0);
    out += '\n';
  }
  return out;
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

std::vector<std::filesystem::path> writeRunOutputs(const Scenario& scenario, const RunResult& result,
                                                   const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written = result.traceFiles;
  const auto write = [&](const std::string& name, const std::string& content) {
    writeFileAtomically(outDir / name, content);
    written.push_back(outDir / name);
  };
  write("scenario.resolved.yaml", scenario.resolvedYaml);
  if (scenario.metrics.windowSteps > 0) write("windows.csv", windowsCsv(result));
  for (const Artefact& a : result.artefacts) {
    write(a.name + ".yaml", std::visit([](const auto& content) { return qTableYaml(content); }, a.content));
    const QTableArtefact& table = std::get<QTableArtefact>(a.content);
    if (!table.visits.empty()) write(a.name + "_visits.csv", stateVisitsCsv(table));
  }
  if (scenario.output.summaryJson) write("summary.json", summaryJson(scenario, result));
  return written;
}

}  // namespace gnplab
