#include "tools/experiment/report/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "sim/csv.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab {

namespace {

using Json = nlohmann::ordered_json;

/// transfer.md and transfer.csv: per scenario and backend trained on, the held-out tests on
/// that backend and on the other, every metric as mean ± sd over the seeds.
GroupTable transferTable(const SweepResult& result) {
  GroupTable table({"scenario", "trained on", "tested on"}, {"scenario", "trained_on", "tested_on"});
  for (const SweepGroup& g : result.groups) {
    if (!g.hasTest) continue;
    const auto row = [&](Backend testedOn, const std::array<MeanSd, kSpanMetrics.size()>& stats) {
      const std::string trained(backendName(g.backend)), tested(backendName(testedOn));
      table.add({g.scenario, trained, testedOn == g.backend ? tested : "**" + tested + "**"}, {csvField(g.scenario), trained, tested}, g, stats);
    };
    row(g.backend, g.test);
    if (g.hasTransfer) row(otherBackend(g.backend), g.transferTest);
  }
  return table;
}

Json meanSdJson(const MeanSd& m) {
  Json one = {{"n", m.n}};
  one["mean"] = m.n > 0 ? Json(m.mean) : Json(nullptr);
  one["sd"] = m.n > 0 ? Json(m.sd) : Json(nullptr);
  return one;
}

Json statsJson(const std::array<MeanSd, kSpanMetrics.size()>& stats) {
  Json j = Json::object();
  for (std::size_t i = 0; i < stats.size(); ++i) j[std::string(kSpanMetrics[i].name)] = meanSdJson(stats[i]);
  return j;
}

}  // namespace

std::vector<std::filesystem::path> writeSweepOutputs(const SweepResult& result, const std::filesystem::path& outDir) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) throw std::runtime_error(outDir.string() + ": cannot create the output folder: " + ec.message());
  bool anyTest = false, anyTransfer = false;
  for (const SweepRun& r : result.runs) {
    anyTest = anyTest || r.test.has_value();
    anyTransfer = anyTransfer || r.transferTest.has_value();
  }
  std::string csv = "scenario,backend,seed";
  for (const char* prefix : {"", "late_", "test_", "transfer_test_"}) {
    if (std::string_view(prefix) == "test_" && !anyTest) continue;
    if (std::string_view(prefix) == "transfer_test_" && !anyTransfer) continue;
    for (const SpanMetricInfo& m : kSpanMetrics) csv.append(",").append(prefix).append(m.name);
  }
  const bool anyEvolution = std::any_of(result.runs.begin(), result.runs.end(), [](const SweepRun& r) { return !r.generations.empty(); });
  if (anyEvolution) csv += ",best_fitness,top3_fitness";
  csv += ",wall_time_s,training_wall_time_s,training_steps\n";
  for (const SweepRun& r : result.runs) {
    csv += csvField(r.scenario) + "," + std::string(backendName(r.backend)) + "," + std::to_string(r.seed);
    for (double v : r.total) appendCsvNumber(csv, v);
    for (double v : r.late) appendCsvNumber(csv, v);
    for (const auto& [any, values] : {std::pair{anyTest, &r.test}, std::pair{anyTransfer, &r.transferTest}}) {
      if (!any) continue;
      for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) {
        appendCsvNumber(csv, *values ? (**values)[i] : std::numeric_limits<double>::quiet_NaN());
      }
    }
    if (anyEvolution) {
      appendCsvNumber(csv, lastBestFitness(r));
      appendCsvNumber(csv, lastTop3Fitness(r));
    }
    appendCsvNumber(csv, r.wallTimeS);
    appendCsvNumber(csv, r.trainingWallTimeS);
    csv += ',' + std::to_string(r.trainingSteps) + '\n';
  }
  Json json;
  json["format_version"] = 2;
  json["gnplab_version"] = kGnplabVersion;
  json["runs"] = result.runs.size();
  json["threads"] = result.threads;  // on each MPI rank
  json["mpi_ranks"] = result.ranks;
  json["wall_time_s"] = result.wallTimeS;
  Json groups = Json::array();
  for (const SweepGroup& g : result.groups) {
    Json gj = {{"scenario", g.scenario}, {"backend", backendName(g.backend)}, {"seeds", g.runCount}};
    gj["late_from_step"] = result.runs[g.firstRun].lateFromStep;  // a group has at least one run
    gj["metrics"] = statsJson(g.total);
    gj["late_metrics"] = statsJson(g.late);
    if (g.hasTest) gj["test_metrics"] = statsJson(g.test);
    if (g.bestFitness.n > 0) {
      gj["generations"] = result.runs[g.firstRun].generations.size();
      gj["best_fitness"] = meanSdJson(g.bestFitness);
      gj["top3_fitness"] = meanSdJson(g.top3Fitness);
    }
    if (g.hasTransfer) {
      gj["transfer_tested_on"] = backendName(otherBackend(g.backend));
      gj["transfer_test_metrics"] = statsJson(g.transferTest);
    }
    groups.push_back(std::move(gj));
  }
  json["groups"] = std::move(groups);
  writeFileAtomically(outDir / "sweep.csv", csv);
  writeFileAtomically(outDir / "sweep.json", json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  std::vector<std::filesystem::path> written{outDir / "sweep.csv", outDir / "sweep.json"};
  if (anyTransfer) {
    const GroupTable table = transferTable(result);
    writeFileAtomically(outDir / "transfer.md", table.markdown());
    writeFileAtomically(outDir / "transfer.csv", table.csv());
    written.push_back(outDir / "transfer.md");
    written.push_back(outDir / "transfer.csv");
  }
  return written;
}

std::string markdownCell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

GroupTable::GroupTable(const std::vector<std::string>& markdownColumns, const std::vector<std::string>& csvColumns) {
  for (const std::string& c : markdownColumns) m_markdown += "| " + c + " ";
  m_markdown += "| seeds | training (s) | training steps |";
  for (const std::string& c : csvColumns) m_csv += c + ",";
  m_csv += "seeds,training_wall_time_s,training_steps";
  for (const SpanMetricInfo& m : kSpanMetrics) {
    m_markdown.append(" ").append(markdownCell(m.label)).append(" |");
    m_csv.append(",").append(m.name).append("_mean,").append(m.name).append("_sd");
  }
  m_markdown += "\n|";
  for (std::size_t i = 0; i < markdownColumns.size() + 3 + kSpanMetrics.size(); ++i) m_markdown += "---|";
  m_markdown += "\n";
  m_csv += "\n";
}

void GroupTable::add(const std::vector<std::string>& markdownCells, const std::vector<std::string>& csvCells, const SweepGroup& group,
                     const std::array<MeanSd, kSpanMetrics.size()>& stats) {
  const double wall = group.trainingWallTimeS, steps = group.trainingSteps;
  char text[96];
  for (const std::string& c : markdownCells) m_markdown += "| " + c + " ";
  std::snprintf(text, sizeof text, "| %zu | %.3g | %.3g |", group.runCount, wall, steps);
  m_markdown += text;
  for (const std::string& c : csvCells) m_csv += c + ",";
  m_csv += std::to_string(group.runCount);
  appendCsvNumber(m_csv, wall);
  appendCsvNumber(m_csv, steps);
  for (const MeanSd& m : stats) {
    if (m.n == 0) {
      m_markdown += " – |";
    } else {
      std::snprintf(text, sizeof text, " %.3g ± %.2g |", m.mean, m.sd);
      m_markdown += text;
    }
    appendCsvNumber(m_csv, m.n > 0 ? m.mean : std::numeric_limits<double>::quiet_NaN());
    appendCsvNumber(m_csv, m.n > 1 ? m.sd : std::numeric_limits<double>::quiet_NaN());
  }
  m_markdown += "\n";
  m_csv += "\n";
}

std::string sweepTable(const SweepResult& result) {
  std::string out;
  char cell[96];
  const auto column = [&](const char* text, int width) {
    std::snprintf(cell, sizeof cell, "%-*s", width, text);
    out += cell;
  };
  column("scenario", 30);
  column("backend", 10);
  column("seeds", 6);
  column("late |angle| (deg)", 20);
  for (const SpanMetricInfo& m : kSpanMetrics) column(std::string(m.label).c_str(), 20);
  out += '\n';
  const auto stat = [&](const MeanSd& m) {
    char text[64];
    if (m.n == 0) {
      std::snprintf(text, sizeof text, "-");
    } else {
      std::snprintf(text, sizeof text, "%.2f +- %.2f", m.mean, m.sd);
    }
    column(text, 20);
  };
  for (const SweepGroup& g : result.groups) {
    column(g.scenario.substr(0, 29).c_str(), 30);
    column(std::string(backendName(g.backend)).c_str(), 10);
    column(std::to_string(g.runCount).c_str(), 6);
    stat(g.late[0]);
    for (const MeanSd& m : g.total) stat(m);
    out += '\n';
  }
  if (result.ranks > 1) {
    std::snprintf(cell, sizeof cell, "%zu runs in %.2f s on %d MPI ranks of %d threads\n", result.runs.size(), result.wallTimeS, result.ranks,
                  result.threads);
  } else {
    std::snprintf(cell, sizeof cell, "%zu runs in %.2f s on %d threads\n", result.runs.size(), result.wallTimeS, result.threads);
  }
  out += cell;
  return out;
}

}  // namespace gnplab
