#include "tools/experiment/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "evolution/batch.hpp"
#include "tools/experiment/evolution_run.hpp"
#include "tools/experiment/services.hpp"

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

namespace {

struct SweepJob {
  std::size_t scenario;
  Backend backend;
  std::uint64_t seed;
};

/// The runs in (scenario, backend, seed) order.
std::vector<SweepJob> sweepJobs(const SweepConfig& options) {
  std::vector<SweepJob> jobs;
  for (std::size_t i = 0; i < options.scenarios.size(); ++i) {
    const Scenario& s = options.scenarios[i];
    const std::vector<Backend> backends = options.backends.empty() ? std::vector<Backend>{s.world.backend} : options.backends;
    for (Backend b : backends) {
      for (int k = 0; k < options.seeds; ++k) jobs.push_back({i, b, options.firstSeed + static_cast<std::uint64_t>(k)});
    }
  }
  return jobs;
}

/// The tests_from scenario's test environments, checked against every scenario's pitch.
std::optional<std::vector<Environment>> sweepSuite(const SweepConfig& options) {
  if (!options.testsFrom) return std::nullopt;
  const Scenario& from = *options.testsFrom;
  if (from.task.testEnvironments.empty()) throw ConfigError(from.sourcePath + ": error: it has no test environments to measure on");
  for (const Scenario& s : options.scenarios) {
    if (s.world.field.widthCm != from.world.field.widthCm || s.world.field.heightCm != from.world.field.heightCm) {
      throw ConfigError(from.sourcePath + ": error: its pitch is not the pitch of " + s.sourcePath);
    }
  }
  return from.task.testEnvironments;
}

/// One run of the sweep into `out`; false if a stop ended it first.
bool runSweepJob(const SweepConfig& options, const std::vector<Environment>* suite, const SweepJob& job, SweepRun& out) {
  const Scenario s = withOverrides(options.scenarios[job.scenario], {.seed = job.seed, .backend = job.backend});
  const bool tested = suite || !s.task.testEnvironments.empty();
  const bool transfer = options.transfer && tested;
  const std::optional<Backend> other = transfer ? std::optional(otherBackend(job.backend)) : std::nullopt;
  const auto onGeneration = [&out](const evolution::GenerationStats& g) { out.generations.push_back(g); };
  TransferredRun run;
  try {
    run = runAndTransfer(s, other, RunRecording{.keepTraces = false, .traceFolder = {}, .stopRequested = options.stopRequested, .stopEndsRun = true},
                         onGeneration, suite);
  } catch (const RunStopped&) {
    return false;  // stopped (in its evolution, episodes or tests): the sweep ends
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
  return true;
}

std::string describeJob(const SweepConfig& options, const SweepJob& job) {
  return "sweep run failed: " + options.scenarios[job.scenario].sourcePath + " (" + std::string(backendName(job.backend)) + ", seed " +
         std::to_string(job.seed) + ")";
}

template <class T>
void putOptional(distributed::ByteWriter& w, const std::optional<T>& v) {
  w.put<std::uint8_t>(v.has_value());
  if (v) w.put(*v);
}
template <class T>
void getOptional(distributed::ByteReader& r, std::optional<T>& v) {
  if (r.get<std::uint8_t>() != 0) v = r.get<T>();
}

void putRun(distributed::ByteWriter& w, const SweepRun& run) {
  w.put<std::uint64_t>(run.scenarioIndex);
  w.putString(run.scenario);
  w.put(run.backend);
  w.put(run.seed);
  w.put(run.total);
  w.put(run.late);
  putOptional(w, run.test);
  putOptional(w, run.transferTest);
  w.put(run.lateFromStep);
  w.putVector(run.windows);
  w.putVector(run.generations);
  w.put(run.wallTimeS);
  w.put(run.trainingWallTimeS);
  w.put(run.trainingSteps);
}

void getRun(distributed::ByteReader& r, SweepRun& run) {
  run.scenarioIndex = static_cast<std::size_t>(r.get<std::uint64_t>());
  run.scenario = r.getString();
  run.backend = r.get<Backend>();
  run.seed = r.get<std::uint64_t>();
  run.total = r.get<MetricValues>();
  run.late = r.get<MetricValues>();
  getOptional(r, run.test);
  getOptional(r, run.transferTest);
  run.lateFromStep = r.get<long>();
  r.getVector(run.windows);
  r.getVector(run.generations);
  run.wallTimeS = r.get<double>();
  run.trainingWallTimeS = r.get<double>();
  run.trainingSteps = r.get<long>();
}

/// A worker's side of a sweep: the same runs, by index.
class SweepService : public distributed::Service {
 public:
  explicit SweepService(distributed::ByteReader& setup) {
    m_config.scenarios.resize(static_cast<std::size_t>(setup.get<std::uint64_t>()));
    for (Scenario& s : m_config.scenarios) s = getScenario(setup);
    setup.getVector(m_config.backends);
    m_config.seeds = setup.get<int>();
    m_config.firstSeed = setup.get<std::uint64_t>();
    m_config.threads = setup.get<int>();
    m_config.transfer = setup.get<std::uint8_t>() != 0;
    if (setup.get<std::uint8_t>() != 0) m_config.testsFrom = getScenario(setup);
    m_jobs = sweepJobs(m_config);
    m_suite = sweepSuite(m_config);
  }
  void run(std::size_t first, std::size_t count, distributed::ByteReader&, distributed::ByteWriter& results) override {
    if (first + count > m_jobs.size()) throw std::logic_error("a sweep packet beyond its runs");
    std::vector<SweepRun> runs(count);
    evolution::parallelBatch(
        count, evolution::resolveThreads(m_config.threads),
        [&](std::size_t k, int) { runSweepJob(m_config, m_suite ? &*m_suite : nullptr, m_jobs[first + k], runs[k]); },
        [&](std::size_t k) { return describeJob(m_config, m_jobs[first + k]); });
    for (const SweepRun& r : runs) putRun(results, r);
  }

 private:
  SweepConfig m_config;
  std::vector<SweepJob> m_jobs;
  std::optional<std::vector<Environment>> m_suite;
};

distributed::Bytes sweepSetup(const SweepConfig& options) {
  distributed::ByteWriter w;
  w.put<std::uint64_t>(options.scenarios.size());
  for (const Scenario& s : options.scenarios) putScenario(w, s);
  w.putVector(options.backends);
  w.put(options.seeds);
  w.put(options.firstSeed);
  w.put(options.threads);
  w.put<std::uint8_t>(options.transfer);
  w.put<std::uint8_t>(options.testsFrom.has_value());
  if (options.testsFrom) putScenario(w, *options.testsFrom);
  return w.take();
}

}  // namespace

distributed::ServiceMaker sweepRunsService() {
  return [](distributed::ByteReader& setup) { return std::make_unique<SweepService>(setup); };
}

SweepResult runSweep(const SweepConfig& options) {
  const std::optional<std::vector<Environment>> suite = sweepSuite(options);
  const std::vector<SweepJob> jobs = sweepJobs(options);
  const std::vector<Environment>* suitePtr = suite ? &*suite : nullptr;

  SweepResult result;
  result.runs.resize(jobs.size());
  result.threads = evolution::resolveThreads(options.threads);
  std::atomic<long> done{0};
  const auto t0 = std::chrono::steady_clock::now();
  const long n = static_cast<long>(jobs.size());
  const auto finished = [&] {
    if (options.onRunDone) {
#pragma omp critical(gnplab_progress)
      options.onRunDone(++done, n);  // counted and reported in one step: the calls come in order
    } else {
      ++done;
    }
  };
  const auto computeRuns = [&](std::size_t first, std::size_t count) {
    const distributed::FarmScope inProcess(nullptr);  // a run here evolves in this process
    evolution::parallelBatch(
        count, result.threads,
        [&](std::size_t k, int) {
          if (options.stopRequested && options.stopRequested()) return;  // the sweep is stopped: its outputs are not written
          if (runSweepJob(options, suitePtr, jobs[first + k], result.runs[first + k])) finished();
        },
        [&](std::size_t k) { return describeJob(options, jobs[first + k]); });
  };
  distributed::Farm* farm = distributed::currentFarm();
  if (farm == nullptr || farm->workers() == 0) {
    computeRuns(0, jobs.size());
  } else {
    result.ranks = farm->ranks();
    distributed::Farm::Session session(*farm, kSweepRunsService, sweepSetup(options));
    distributed::Farm::Batch batch;
    batch.n = jobs.size();
    batch.packetJobs = batch.localJobs = static_cast<std::size_t>(result.threads);
    batch.encode = [](std::size_t, distributed::ByteWriter&) {};  // the index is the job: every rank has the runs' list
    batch.local = computeRuns;
    batch.decode = [&](std::size_t i, distributed::ByteReader& r) {
      getRun(r, result.runs[i]);
      finished();
    };
    batch.describe = [&](std::size_t i) { return describeJob(options, jobs[i]); };
    batch.stopRequested = options.stopRequested;
    session.run(batch);
  }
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
      g.windowSteps = options.scenarios[run.scenarioIndex].metrics.windowSteps;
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
