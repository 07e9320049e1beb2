#include "tools/gnplab/sweep.hpp"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "render/offscreen_context.hpp"
#include "sim/number_text.hpp"
#include "tools/gnplab/atomic_file.hpp"
#include "tools/gnplab/json_writer.hpp"
#include "tools/gnplab/pictures.hpp"

namespace gnplab {

MeanSd meanSd(const std::vector<double>& values) {
  MeanSd m;
  if (values.empty()) return m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  if (values.size() > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - m.mean) * (v - m.mean);
    m.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
  }
  return m;
}

SweepResult runSweep(const SweepOptions& options) {
  struct Job {
    const Scenario* scenario;
    Backend backend;
    std::uint64_t seed;
  };
  std::vector<Scenario> scenarios;
  for (const std::string& path : options.scenarioPaths) scenarios.push_back(loadScenario(path));
  std::vector<Job> jobs;
  for (const Scenario& s : scenarios) {
    const std::vector<Backend> backends = options.backends.empty() ? std::vector<Backend>{s.world.backend} : options.backends;
    for (Backend b : backends) {
      for (int k = 0; k < options.seeds; ++k) jobs.push_back({&s, b, options.firstSeed + static_cast<std::uint64_t>(k)});
    }
  }

  SweepResult result;
  result.runs.resize(jobs.size());
  result.threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  std::atomic<long> done{0};
  const bool progress = !options.quiet && ::isatty(2);  // a live counter on a terminal only
  const auto t0 = std::chrono::steady_clock::now();
  const long n = static_cast<long>(jobs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(result.threads)
  for (long i = 0; i < n; ++i) {
    const Job& job = jobs[static_cast<std::size_t>(i)];
    Scenario s = *job.scenario;
    s.world.backend = job.backend;
    s.seed = job.seed;
    if (options.steps) s.steps = *options.steps;
    const RunResult r = runScenario(s);
    SweepRun& out = result.runs[static_cast<std::size_t>(i)];
    out = {s.name, job.backend, job.seed, r.total, r.late, r.windows, r.wallTimeS};
    const long finished = ++done;
    if (progress) {
#pragma omp critical(gnplab_progress)
      std::fprintf(stderr, "\rgnplab sweep: %ld/%ld runs", finished, n);
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  result.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  for (const SweepRun& run : result.runs) {
    if (result.groups.empty() || result.groups.back().scenario != run.scenario || result.groups.back().backend != run.backend) {
      result.groups.push_back({run.scenario, run.backend, {}, {}, {}, {}, {}, {}, {}, 0});
    }
    result.groups.back().runs.push_back(&run);
  }
  std::size_t scenarioIndex = 0;
  for (SweepGroup& g : result.groups) {
    while (scenarios[scenarioIndex].name != g.scenario) ++scenarioIndex;
    g.windowSteps = scenarios[scenarioIndex].metrics.windowSteps;
    std::vector<double> late, total, dist, speed, close, coll;
    for (const SweepRun* r : g.runs) {
      late.push_back(r->late.meanAbsBallAngleDeg);
      total.push_back(r->total.meanAbsBallAngleDeg);
      dist.push_back(r->total.finalBallDistanceCm);
      speed.push_back(r->total.desiredSpeedFraction);
      close.push_back(static_cast<double>(r->total.wallCloseSteps));
      coll.push_back(static_cast<double>(r->total.wallCollisions));
    }
    g.lateAngle = meanSd(late);
    g.totalAngle = meanSd(total);
    g.finalDistance = meanSd(dist);
    g.desiredSpeed = meanSd(speed);
    g.wallCloseSteps = meanSd(close);
    g.collisions = meanSd(coll);
  }
  return result;
}

namespace {

void field(std::string& out, double v) {
  appendNumber(out, v);
  out += ',';
}

void writeMeanSd(JsonWriter& json, std::string_view key, const MeanSd& m) {
  json.key(key).beginObject().field("mean", m.mean).field("sd", m.sd).endObject();
}

}  // namespace

std::vector<std::filesystem::path> writeSweepOutputs(const SweepResult& result, const std::filesystem::path& outDir) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) throw std::runtime_error(outDir.string() + ": cannot create the output folder: " + ec.message());
  std::string csv =
      "scenario,backend,seed,mean_abs_ball_angle_deg,late_mean_abs_ball_angle_deg,desired_speed_fraction,"
      "wall_close_steps,wall_collisions,final_ball_distance_cm,wall_time_s\n";
  for (const SweepRun& r : result.runs) {
    csv += r.scenario + "," + std::string(backendName(r.backend)) + "," + std::to_string(r.seed) + ",";
    for (double v : {r.total.meanAbsBallAngleDeg, r.late.meanAbsBallAngleDeg, r.total.desiredSpeedFraction,
                     static_cast<double>(r.total.wallCloseSteps), static_cast<double>(r.total.wallCollisions),
                     r.total.finalBallDistanceCm, r.wallTimeS}) {
      field(csv, v);
    }
    csv.back() = '\n';
  }
  JsonWriter json;
  json.beginObject().field("format_version", 1).field("runs", static_cast<long>(result.runs.size()));
  json.field("threads", result.threads).field("wall_time_s", result.wallTimeS);
  json.key("groups").beginArray();
  for (const SweepGroup& g : result.groups) {
    json.beginObject().field("scenario", g.scenario).field("backend", backendName(g.backend));
    json.field("seeds", static_cast<long>(g.runs.size()));
    json.field("late_from_step", g.runs.empty() ? 0L : g.runs.front()->late.startStep);
    writeMeanSd(json, "late_mean_abs_ball_angle_deg", g.lateAngle);
    writeMeanSd(json, "mean_abs_ball_angle_deg", g.totalAngle);
    writeMeanSd(json, "desired_speed_fraction", g.desiredSpeed);
    writeMeanSd(json, "wall_close_steps", g.wallCloseSteps);
    writeMeanSd(json, "wall_collisions", g.collisions);
    writeMeanSd(json, "final_ball_distance_cm", g.finalDistance);
    json.endObject();
  }
  json.endArray().endObject();
  writeFileAtomically(outDir / "sweep.csv", csv);
  writeFileAtomically(outDir / "sweep.json", json.str());
  return {outDir / "sweep.csv", outDir / "sweep.json"};
}

std::vector<std::filesystem::path> writeSweepPictures(const SweepResult& result, const std::filesystem::path& outDir) {
  LinePlot plot;
  long windowSteps = 0;
  for (const SweepGroup& g : result.groups) {
    if (g.windowSteps <= 0 || g.runs.empty()) continue;
    windowSteps = g.windowSteps;
    // The first run's plot gives the labels and window positions; y becomes the mean over seeds.
    LinePlot one = windowBallAnglePlot(g.runs.front()->windows, g.windowSteps, "");
    PlotSeries s = std::move(one.series.front());
    s.name = g.scenario + " (" + std::string(backendName(g.backend)) + ", mean of " + std::to_string(g.runs.size()) + ")";
    s.points = false;
    for (std::size_t k = 0; k < s.y.size(); ++k) {
      double sum = 0.0;
      for (const SweepRun* r : g.runs) sum += k < r->windows.size() ? r->windows[k].meanAbsBallAngleDeg : 0.0;
      s.y[k] = sum / static_cast<double>(g.runs.size());
    }
    plot.xLabel = one.xLabel;
    plot.yLabel = one.yLabel;
    plot.yMin = one.yMin;
    plot.series.push_back(std::move(s));
  }
  if (plot.series.empty()) return {};
  plot.title = "Mean |angle from ball| per " + std::to_string(windowSteps) + "-step window, mean over seeds";
  OffscreenContext context;
  writePng(outDir / "windows_ball_angle.png", renderPlot(context, plot, PlotOptions{900, 520}));
  writeFileAtomically(outDir / "windows_ball_angle.csv", plotCsv(plot));
  return {outDir / "windows_ball_angle.png", outDir / "windows_ball_angle.csv"};
}

std::string sweepTable(const SweepResult& result) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-9s %5s  %-22s %-22s %-16s\n", "scenario", "backend", "seeds",
                "late |angle| (deg)", "all |angle| (deg)", "final dist (cm)");
  out += line;
  for (const SweepGroup& g : result.groups) {
    char late[64], all[64], dist[64];
    std::snprintf(late, sizeof late, "%.2f +- %.2f", g.lateAngle.mean, g.lateAngle.sd);
    std::snprintf(all, sizeof all, "%.2f +- %.2f", g.totalAngle.mean, g.totalAngle.sd);
    std::snprintf(dist, sizeof dist, "%.1f +- %.1f", g.finalDistance.mean, g.finalDistance.sd);
    std::snprintf(line, sizeof line, "%-28s %-9s %5zu  %-22s %-22s %-16s\n", g.scenario.c_str(),
                  std::string(backendName(g.backend)).c_str(), g.runs.size(), late, all, dist);
    out += line;
  }
  std::snprintf(line, sizeof line, "%zu runs in %.2f s on %d threads\n", result.runs.size(), result.wallTimeS, result.threads);
  out += line;
  return out;
}

}  // namespace gnplab
