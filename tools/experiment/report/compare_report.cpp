#include "tools/experiment/report/compare_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sim/csv.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/experiment/report/summary_json.hpp"

namespace gnplab {

namespace {

using Json = nlohmann::ordered_json;

std::string name(Backend b) { return std::string(backendName(b)); }

/// The mean of every metric over a run's compared episodes.
MetricValues meanOfEpisodes(const RunResult& run) {
  std::vector<MetricValues> all;
  for (const EpisodeResult& e : run.episodes) all.push_back(metricValues(e.total));
  return meanMetrics(all);
}

Json deviationJson(const DeviationSummary& d) {
  return {{"steps", d.steps},
          {"robot_rms_cm", d.robotRmsCm},
          {"robot_max_cm", d.robotMaxCm},
          {"heading_rms_deg", d.headingRmsDeg},
          {"heading_max_deg", d.headingMaxDeg},
          {"ball_rms_cm", d.ballRmsCm},
          {"ball_max_cm", d.ballMaxCm},
          {"first_step_robots_apart", d.firstStepRobotApart < 0 ? Json(nullptr) : Json(d.firstStepRobotApart)}};
}

/// A number for the Markdown report: 3 significant digits, "–" for none.
}  // namespace

std::string compareCell(double v) {
  if (std::isnan(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

namespace {

std::string compareMarkdown(const Scenario& scenario, const CompareResult& result, const CompareConfig& config) {
  std::string md = "# " + scenario.name + ": kinematic model against Box2D\n\n";
  md += result.basis + ". Seed " + std::to_string(scenario.seed) + "; robots more than " + compareCell(config.apartCm) +
        " cm apart have diverged.\n\n";
  md += "## Deviation, kinematic against Box2D\n\n";
  md += "| episode | steps | robot RMS (cm) | robot max (cm) | heading RMS (deg) | ball RMS (cm) | ball max (cm) | apart from step |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < result.summaries.size(); ++i) {
    const DeviationSummary& d = result.summaries[i];
    md += "| " + result.runs[0].episodes[i].environment + " | " + std::to_string(d.steps) + " | " + compareCell(d.robotRmsCm) + " | " +
          compareCell(d.robotMaxCm) + " | " + compareCell(d.headingRmsDeg) + " | " + compareCell(d.ballRmsCm) + " | " + compareCell(d.ballMaxCm) + " | " +
          (d.firstStepRobotApart < 0 ? std::string("never") : std::to_string(d.firstStepRobotApart)) + " |\n";
  }
  if (result.recording) {
    md += "\nEach replay against the recording: ";
    for (std::size_t k = 0; k < 2; ++k) {
      const DeviationSummary& d = result.fromRecording[k];
      md += std::string(k ? "; " : "") + name(kComparedBackends[k]) + " robot RMS " + compareCell(d.robotRmsCm) + " cm, max " + compareCell(d.robotMaxCm) +
            " cm";
    }
    md += ".\n";
  }
  md += "\n## Behaviour, side by side\n\n| episode | backend |";
  for (const SpanMetricInfo& m : kSpanMetrics) md.append(" ").append(m.name).append(" |");
  md += "\n|---|---|";
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) md += "---|";
  md += "\n";
  const auto row = [&](const std::string& episode, std::size_t k, const MetricValues& v) {
    md += "| " + episode + " | " + name(kComparedBackends[k]) + " |";
    for (double x : v) md.append(" ").append(compareCell(x)).append(" |");  // (not " " + compareCell(x): a GCC 12 -Wrestrict false alarm)
    md += "\n";
  };
  for (std::size_t i = 0; i < result.runs[0].episodes.size(); ++i) {
    for (std::size_t k = 0; k < 2; ++k) row(result.runs[k].episodes[i].environment, k, metricValues(result.runs[k].episodes[i].total));
  }
  for (std::size_t k = 0; k < 2; ++k) row("**mean**", k, meanOfEpisodes(result.runs[k]));
  return md;
}

}  // namespace

std::vector<std::filesystem::path> writeCompareOutputs(const Scenario& scenario, const CompareResult& result,
                                                       const CompareConfig& config, const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  const auto write = [&](const std::string& file, const std::string& content) {
    writeFileAtomically(outDir / file, content);
    written.push_back(outDir / file);
  };
  Json j = summaryJsonHead(scenario);
  j["seed"] = scenario.seed;
  j["mode"] = result.replay ? "replay" : "controller";
  j["source_backend"] = name(result.source);
  j["basis"] = result.basis;
  j["apart_cm"] = config.apartCm;
  Json episodes = Json::array();
  std::string csv = "environment,backend";
  for (const SpanMetricInfo& m : kSpanMetrics) csv.append(",").append(m.name);
  csv += ",robot_rms_cm,robot_max_cm,heading_rms_deg,heading_max_deg,ball_rms_cm,ball_max_cm,first_step_robots_apart\n";
  for (std::size_t i = 0; i < result.summaries.size(); ++i) {
    const DeviationSummary& d = result.summaries[i];
    Json e = {{"environment", result.runs[0].episodes[i].environment}, {"deviation", deviationJson(d)}};
    for (std::size_t k = 0; k < 2; ++k) {
      const EpisodeResult& ep = result.runs[k].episodes[i];
      const MetricValues v = metricValues(ep.total);
      e["metrics"][name(kComparedBackends[k])] = metricsJson(v);
      csv += csvField(ep.environment) + "," + name(kComparedBackends[k]);
      for (double x : v) appendCsvNumber(csv, x);
      for (double x : {d.robotRmsCm, d.robotMaxCm, d.headingRmsDeg, d.headingMaxDeg, d.ballRmsCm, d.ballMaxCm}) appendCsvNumber(csv, x);
      csv += ',' + (d.firstStepRobotApart < 0 ? std::string() : std::to_string(d.firstStepRobotApart)) + '\n';
    }
    episodes.push_back(std::move(e));
  }
  j["episodes"] = std::move(episodes);
  for (std::size_t k = 0; k < 2; ++k) j["mean_metrics"][name(kComparedBackends[k])] = metricsJson(meanOfEpisodes(result.runs[k]));
  if (result.recording) {
    for (std::size_t k = 0; k < 2; ++k) j["from_recording"][name(kComparedBackends[k])] = deviationJson(result.fromRecording[k]);
  }
  std::string steps = "environment,step,robot_cm,heading_deg,ball_cm\n";
  for (std::size_t i = 0; i < result.deviations.size(); ++i) {
    const std::string env = csvField(result.runs[0].episodes[i].environment);
    for (const StepDeviation& d : result.deviations[i]) {
      steps += env + ',' + std::to_string(d.step);
      for (double x : {d.robotCm, d.headingDeg, d.ballCm}) appendCsvNumber(steps, x);
      steps += '\n';
    }
  }
  write("compare.json", j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  write("compare.csv", csv);
  write("deviation.csv", steps);
  write("compare.md", compareMarkdown(scenario, result, config));
  write("scenario.resolved.yaml", scenario.resolvedYaml);
  return written;
}

}  // namespace gnplab
