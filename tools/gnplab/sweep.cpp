#include "tools/gnplab/sweep.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "evolution/batch.hpp"
#include "render/offscreen_context.hpp"
#include "sim/number_text.hpp"
#include "sim/csv.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/version.hpp"
#include "tools/gnplab/evolution_run.hpp"
#include "tools/gnplab/pictures.hpp"

namespace gnplab {

MeanSd meanSd(const std::vector<double>& values) {
  MeanSd m;
  for (double v : values) {
    if (std::isnan(v)) continue;
    m.mean += v;
    ++m.n;
  }
  if (m.n == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), 0};
  m.mean /= m.n;
  if (m.n > 1) {
    double ss = 0.0;
    for (double v : values) {
      if (!std::isnan(v)) ss += (v - m.mean) * (v - m.mean);
    }
    m.sd = std::sqrt(ss / (m.n - 1));
  }
  return m;
}

namespace {

std::array<MeanSd, kSpanMetrics.size()> statistics(const std::vector<const SweepRun*>& runs,
                                                   const MetricValues* (*pick)(const SweepRun&)) {
  std::array<MeanSd, kSpanMetrics.size()> out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::vector<double> values;
    for (const SweepRun* r : runs) {
      if (const MetricValues* v = pick(*r)) values.push_back((*v)[i]);
    }
    out[i] = meanSd(values);
  }
  return out;
}

double lastBestFitness(const SweepRun& run) {
  return run.generations.empty() ? std::numeric_limits<double>::quiet_NaN() : run.generations.back().best;
}

double top3Mean(const evolution::GenerationStats& g) { return (g.top[0] + g.top[1] + g.top[2]) / 3.0; }

double lastTop3Fitness(const SweepRun& run) {
  return run.generations.empty() ? std::numeric_limits<double>::quiet_NaN() : top3Mean(run.generations.back());
}

}  // namespace

SweepResult runSweep(const SweepConfig& options) {
  struct Job {
    std::size_t scenario;
    Backend backend;
    std::uint64_t seed;
  };
  ScenarioOverrides overrides;
  overrides.steps = options.steps;
  std::vector<Scenario> scenarios;
  for (const std::string& path : options.scenarioPaths) scenarios.push_back(loadScenario(path, overrides));
  std::optional<std::vector<Environment>> suite;
  if (options.testsFrom) {
    const Scenario from = loadScenario(*options.testsFrom, overrides);
    if (from.task.testEnvironments.empty()) throw ConfigError(*options.testsFrom + ": error: it has no test environments to measure on");
    for (const Scenario& s : scenarios) {
      if (s.world.field.widthCm != from.world.field.widthCm || s.world.field.heightCm != from.world.field.heightCm) {
        throw ConfigError(*options.testsFrom + ": error: its pitch is not the pitch of " + s.sourcePath);
      }
    }
    suite = from.task.testEnvironments;
  }
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = scenarios[i];
    const std::vector<Backend> backends = options.backends.empty() ? std::vector<Backend>{s.world.backend} : options.backends;
    for (Backend b : backends) {
      for (int k = 0; k < options.seeds; ++k) jobs.push_back({i, b, options.firstSeed + static_cast<std::uint64_t>(k)});
    }
  }

  SweepResult result;
  result.runs.resize(jobs.size());
  result.threads = evolution::resolveThreads(options.threads);
  std::atomic<long> done{0};
  const bool progress = !options.quiet && ::isatty(2);  // a live counter on a terminal only
  const auto t0 = std::chrono::steady_clock::now();
  const long n = static_cast<long>(jobs.size());
  evolution::parallelBatch(
      jobs.size(), result.threads,
      [&](std::size_t i, int) {
        if (options.stopRequested && options.stopRequested()) return;  // the sweep is stopped: its outputs are not written
        const Job& job = jobs[i];
        Scenario s = scenarios[job.scenario];
        s.world.backend = job.backend;
        s.seed = job.seed;
        const bool tested = suite || !s.task.testEnvironments.empty();
        const bool transfer = options.transfer && tested;
        const std::optional<Backend> other = transfer ? std::optional(otherBackend(job.backend)) : std::nullopt;
        SweepRun& out = result.runs[i];
        const auto onGeneration = [&out](const evolution::GenerationStats& g) { out.generations.push_back(g); };
        TransferredRun run;
        try {
          run = runAndTransfer(s, other, RunRecording{.keepTraces = false, .traceFolder = {}, .stopRequested = options.stopRequested, .stopEndsRun = true},
                               onGeneration, suite ? &*suite : nullptr);
        } catch (const RunStopped&) {
          return;  // stopped (in its evolution, episodes or tests): the sweep ends below
        }
        const RunResult& r = run.source;
        if (transfer) out.transferTest = run.transferred.meanTotal(true);
        out.scenarioIndex = job.scenario;
        out.scenario = s.name;
        out.backend = job.backend;
        out.seed = job.seed;
        out.total = r.meanTotal(false);
        out.late = r.meanLate();
        if (tested) out.test = r.meanTotal(true);
        out.lateFromStep = r.episodes.front().late.startStep;
        out.windows = r.trainingWindows();
        out.wallTimeS = r.wallTimeS;
        out.trainingWallTimeS = run.trainingWallTimeS;
        out.trainingSteps = run.trainingSteps;
        const long finished = ++done;
        if (progress) {
#pragma omp critical(gnplab_progress)
          std::fprintf(stderr, "\rgnplab sweep: %ld/%ld runs", finished, n);
        }
      },
      [&](std::size_t i) {
        const Job& job = jobs[i];
        return "sweep run failed: " + options.scenarioPaths[job.scenario] + " (" + std::string(backendName(job.backend)) + ", seed " +
               std::to_string(job.seed) + ")";
      });
  if (progress) std::fprintf(stderr, "\n");
  if (options.stopRequested && options.stopRequested()) {
    throw RunStopped("after " + std::to_string(done.load()) + " of " + std::to_string(n) + " sweep runs");
  }
  result.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  for (const SweepRun& run : result.runs) {
    if (result.groups.empty() || result.groups.back().scenarioIndex != run.scenarioIndex ||
        result.groups.back().backend != run.backend) {
      SweepGroup g;
      g.scenarioIndex = run.scenarioIndex;
      g.scenario = run.scenario;
      g.backend = run.backend;
      g.windowSteps = scenarios[run.scenarioIndex].metrics.windowSteps;
      g.hasTest = run.test.has_value();
      g.hasTransfer = run.transferTest.has_value();
      result.groups.push_back(std::move(g));
    }
    result.groups.back().runs.push_back(&run);
  }
  for (SweepGroup& g : result.groups) {
    g.total = statistics(g.runs, [](const SweepRun& r) -> const MetricValues* { return &r.total; });
    g.late = statistics(g.runs, [](const SweepRun& r) -> const MetricValues* { return &r.late; });
    g.test = statistics(g.runs, [](const SweepRun& r) -> const MetricValues* { return r.test ? &*r.test : nullptr; });
    g.transferTest = statistics(g.runs, [](const SweepRun& r) -> const MetricValues* { return r.transferTest ? &*r.transferTest : nullptr; });
    std::vector<double> best, top3;
    for (const SweepRun* r : g.runs) {
      best.push_back(lastBestFitness(*r));
      top3.push_back(lastTop3Fitness(*r));
    }
    g.bestFitness = meanSd(best);
    g.top3Fitness = meanSd(top3);
  }
  return result;
}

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
  json["threads"] = result.threads;
  json["wall_time_s"] = result.wallTimeS;
  Json groups = Json::array();
  for (const SweepGroup& g : result.groups) {
    Json gj = {{"scenario", g.scenario}, {"backend", backendName(g.backend)}, {"seeds", g.runs.size()}};
    gj["late_from_step"] = g.runs.front()->lateFromStep;  // a group has at least one run
    gj["metrics"] = statsJson(g.total);
    gj["late_metrics"] = statsJson(g.late);
    if (g.hasTest) gj["test_metrics"] = statsJson(g.test);
    if (g.bestFitness.n > 0) {
      gj["generations"] = g.runs.front()->generations.size();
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

namespace {

/// Each evolving group's top-3 fitness (the mean of the three fittest, Figures 5.12, 5.13) per
/// generation, mean over its seeds, with a bar of one standard deviation at every tenth of the
/// run (each group's a little later than the one before, so that they do not hide each other);
/// the first hill-climbing group's generations marked. Empty when nothing evolves.
LinePlot sweepFitnessPlot(const SweepResult& result) {
  LinePlot plot;
  bool marked = false;
  std::size_t drawn = 0;
  for (const SweepGroup& g : result.groups) {
    const std::vector<evolution::GenerationStats>& first = g.runs.front()->generations;
    if (first.empty()) continue;
    const std::string seeds = std::to_string(g.runs.size()) + (g.runs.size() == 1 ? " seed" : " seeds");
    PlotSeries top3{.name = g.scenario + " (" + std::string(backendName(g.backend)) + ", " + seeds + ")"};
    const std::size_t barEvery = std::max<std::size_t>(1, first.size() / 10);
    const std::size_t barShift = drawn++ * std::max<std::size_t>(1, barEvery / 4) % barEvery;
    for (std::size_t k = 0; k < first.size(); ++k) {
      std::vector<double> values;
      for (const SweepRun* r : g.runs) {
        if (k < r->generations.size()) values.push_back(top3Mean(r->generations[k]));
      }
      const MeanSd m = meanSd(values);
      top3.x.push_back(static_cast<double>(k + 1));
      top3.y.push_back(m.mean);
      const bool bar = (k + 1 + barEvery - barShift) % barEvery == 0;
      top3.yError.push_back(bar && m.n > 1 ? m.sd : std::numeric_limits<double>::quiet_NaN());
    }
    plot.series.push_back(std::move(top3));
    const bool climbs = std::any_of(first.begin(), first.end(), [](const evolution::GenerationStats& s) { return s.hillClimbed; });
    if (!marked && climbs) {
      marked = true;
      for (const evolution::GenerationStats& s : first) {
        if (s.hillClimbed) plot.markers.push_back({static_cast<double>(s.generation), s.generation == 1 ? "hill climbing" : ""});
      }
    }
  }
  plot.title = "top-3 fitness per generation, mean over seeds (bars: 1 sd)";
  plot.xLabel = "generation";
  plot.yLabel = "fitness";
  return plot;
}

}  // namespace

std::vector<std::filesystem::path> writeSweepPictures(const SweepResult& result, const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written;
  OffscreenContext context;
  if (const LinePlot fitness = sweepFitnessPlot(result); !fitness.series.empty()) {
    writePng(outDir / "fitness.png", renderPlot(context, fitness, PlotConfig{900, 520}));
    writeFileAtomically(outDir / "fitness.csv", plotCsv(fitness));
    written.push_back(outDir / "fitness.png");
    written.push_back(outDir / "fitness.csv");
  }
  for (const WindowPlotKind& kind : kWindowPlots) {
    LinePlot plot;
    long windowSteps = 0;
    for (const SweepGroup& g : result.groups) {
      if (g.windowSteps <= 0 || g.runs.empty()) continue;
      windowSteps = g.windowSteps;
      // The first run's plot gives the labels and window positions; y becomes the mean over seeds.
      LinePlot one = windowMetricPlot(g.runs.front()->windows, g.windowSteps, "", kind);
      PlotSeries s = std::move(one.series.front());
      s.name = g.scenario + " (" + std::string(backendName(g.backend)) + ", mean of " + std::to_string(g.runs.size()) + ")";
      s.points = false;
      for (std::size_t w = 0; w < s.y.size(); ++w) {
        double sum = 0.0;
        for (const SweepRun* r : g.runs) sum += w < r->windows.size() ? kSpanMetrics[kind.metric].value(r->windows[w]) : 0.0;
        s.y[w] = sum / static_cast<double>(g.runs.size());
      }
      plot.series.push_back(std::move(s));
      if (one.series.size() > 1) plot.series.push_back(runningMeanOf(plot.series.back(), plot.series.back().name + ", running mean"));
      plot.xLabel = one.xLabel;
      plot.yLabel = one.yLabel;
      plot.yMin = one.yMin;
    }
    if (plot.series.empty()) continue;
    plot.title = std::string(kind.title) + " per " + std::to_string(windowSteps) + "-step window, mean over seeds";
    const std::string stem = "windows_" + std::string(kind.fileStem);
    writePng(outDir / (stem + ".png"), renderPlot(context, plot, PlotConfig{900, 520}));
    writeFileAtomically(outDir / (stem + ".csv"), plotCsv(plot));
    written.push_back(outDir / (stem + ".png"));
    written.push_back(outDir / (stem + ".csv"));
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
  double wall = 0.0, steps = 0.0;
  for (const SweepRun* r : group.runs) {
    wall += r->trainingWallTimeS;
    steps += static_cast<double>(r->trainingSteps);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, group.runs.size()));
  wall /= n;
  steps /= n;
  char text[96];
  for (const std::string& c : markdownCells) m_markdown += "| " + c + " ";
  std::snprintf(text, sizeof text, "| %zu | %.3g | %.3g |", group.runs.size(), wall, steps);
  m_markdown += text;
  for (const std::string& c : csvCells) m_csv += c + ",";
  m_csv += std::to_string(group.runs.size());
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
    column(std::to_string(g.runs.size()).c_str(), 6);
    stat(g.late[0]);
    for (const MeanSd& m : g.total) stat(m);
    out += '\n';
  }
  std::snprintf(cell, sizeof cell, "%zu runs in %.2f s on %d threads\n", result.runs.size(), result.wallTimeS, result.threads);
  out += cell;
  return out;
}

}  // namespace gnplab
