#include "tools/experiment/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "evolution/batch.hpp"
#include "tools/experiment/evolution_run.hpp"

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

std::array<MeanSd, kSpanMetrics.size()> statistics(std::span<const SweepRun> runs, const MetricValues* (*pick)(const SweepRun&)) {
  std::array<MeanSd, kSpanMetrics.size()> out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::vector<double> values;
    for (const SweepRun& r : runs) {
      if (const MetricValues* v = pick(r)) values.push_back((*v)[i]);
    }
    out[i] = meanSd(values);
  }
  return out;
}

}  // namespace

double lastBestFitness(const SweepRun& run) {
  return run.generations.empty() ? std::numeric_limits<double>::quiet_NaN() : run.generations.back().best;
}

double top3Mean(const evolution::GenerationStats& g) { return (g.top[0] + g.top[1] + g.top[2]) / 3.0; }

double lastTop3Fitness(const SweepRun& run) {
  return run.generations.empty() ? std::numeric_limits<double>::quiet_NaN() : top3Mean(run.generations.back());
}

std::vector<Scenario> loadSweepScenarios(const std::vector<std::string>& paths, std::optional<long> steps) {
  std::vector<Scenario> scenarios;
  for (const std::string& path : paths) scenarios.push_back(loadScenario(path, {.steps = steps}));
  return scenarios;
}

SweepResult runSweep(const SweepConfig& options) {
  struct Job {
    std::size_t scenario;
    Backend backend;
    std::uint64_t seed;
  };
  const std::vector<Scenario>& scenarios = options.scenarios;
  std::optional<std::vector<Environment>> suite;
  if (options.testsFrom) {
    const Scenario& from = *options.testsFrom;
    if (from.task.testEnvironments.empty()) throw ConfigError(from.sourcePath + ": error: it has no test environments to measure on");
    for (const Scenario& s : scenarios) {
      if (s.world.field.widthCm != from.world.field.widthCm || s.world.field.heightCm != from.world.field.heightCm) {
        throw ConfigError(from.sourcePath + ": error: its pitch is not the pitch of " + s.sourcePath);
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
  const auto t0 = std::chrono::steady_clock::now();
  const long n = static_cast<long>(jobs.size());
  evolution::parallelBatch(
      jobs.size(), result.threads,
      [&](std::size_t i, int) {
        if (options.stopRequested && options.stopRequested()) return;  // the sweep is stopped: its outputs are not written
        const Job& job = jobs[i];
        const Scenario s = withOverrides(scenarios[job.scenario], {.seed = job.seed, .backend = job.backend});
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
        if (options.onRunDone) {
#pragma omp critical(gnplab_progress)
          options.onRunDone(++done, n);  // counted and reported in one step: the calls come in order
        } else {
          ++done;
        }
      },
      [&](std::size_t i) {
        const Job& job = jobs[i];
        return "sweep run failed: " + scenarios[job.scenario].sourcePath + " (" + std::string(backendName(job.backend)) + ", seed " +
               std::to_string(job.seed) + ")";
      });
  if (options.stopRequested && options.stopRequested()) {
    throw RunStopped("after " + std::to_string(done.load()) + " of " + std::to_string(n) + " sweep runs");
  }
  result.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    const SweepRun& run = result.runs[i];
    if (result.groups.empty() || result.groups.back().scenarioIndex != run.scenarioIndex ||
        result.groups.back().backend != run.backend) {
      SweepGroup g;
      g.firstRun = i;
      g.scenarioIndex = run.scenarioIndex;
      g.scenario = run.scenario;
      g.backend = run.backend;
      g.windowSteps = scenarios[run.scenarioIndex].metrics.windowSteps;
      g.hasTest = run.test.has_value();
      g.hasTransfer = run.transferTest.has_value();
      result.groups.push_back(std::move(g));
    }
    ++result.groups.back().runCount;
  }
  for (SweepGroup& g : result.groups) {
    const std::span<const SweepRun> runs = result.runsOf(g);
    g.total = statistics(runs, [](const SweepRun& r) -> const MetricValues* { return &r.total; });
    g.late = statistics(runs, [](const SweepRun& r) -> const MetricValues* { return &r.late; });
    g.test = statistics(runs, [](const SweepRun& r) -> const MetricValues* { return r.test ? &*r.test : nullptr; });
    g.transferTest = statistics(runs, [](const SweepRun& r) -> const MetricValues* { return r.transferTest ? &*r.transferTest : nullptr; });
    std::vector<double> best, top3;
    for (const SweepRun& r : runs) {
      best.push_back(lastBestFitness(r));
      top3.push_back(lastTop3Fitness(r));
      g.trainingWallTimeS += r.trainingWallTimeS;
      g.trainingSteps += static_cast<double>(r.trainingSteps);
    }
    g.trainingWallTimeS /= static_cast<double>(std::max<std::size_t>(1, runs.size()));
    g.trainingSteps /= static_cast<double>(std::max<std::size_t>(1, runs.size()));
    g.bestFitness = meanSd(best);
    g.top3Fitness = meanSd(top3);
  }
  return result;
}

}  // namespace gnplab
