#include "tools/experiment/evolution_run.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "evolution/pareto.hpp"
#include "tools/experiment/services.hpp"

namespace gnplab {

gnp::GnpController controllerFor(const Scenario& scenario, const gnp::Individual& individual) {
  gnp::GnpConfig config = *scenario.controller.gnp;
  config.individual = individual;
  return gnp::GnpController(std::move(config));
}

double choiceScore(ChoiceMeasure measure, const MetricValues& test) {
  const double angle = test[kBallAngleMetric], speed = test[kDesiredSpeedMetric];
  switch (measure) {
    case ChoiceMeasure::PursuitScore: return speed + (1.0 - angle / 180.0);
    case ChoiceMeasure::BallAngle: return -angle;
    case ChoiceMeasure::DesiredSpeed: return speed;
    case ChoiceMeasure::WallsPursuitScore: return speed + (1.0 - angle / 180.0) - test[metricIndex("wall_contact_steps")] / 100.0;
  }
  return 0.0;
}

namespace {

/// Evaluation packets of up to this many jobs per worker thread: on the main job, 2 ranks, 1 and
/// 2 jobs took 30.2 and 27.9 s, 4 and 8 27.8 and 27.7 s (docs/results.md, MPI).
constexpr std::size_t kJobsPerThread = 4;

/// The evaluation cache's memory bound (summary.json's execution says what a run used).
constexpr std::size_t kEvaluationCacheBytes = std::size_t{256} << 20;

/// A worker's twin of rank 0's evaluator.
class EvaluationService : public distributed::Service {
 public:
  explicit EvaluationService(distributed::ByteReader& setup)
      : m_scenario(evolvingScenario(setup)),
        m_evaluator({m_scenario.world, m_scenario.task, m_scenario.evolution->fitness}, *m_scenario.controller.gnp,
                    m_scenario.evolution->threads) {}
  void run(std::size_t, std::size_t count, distributed::ByteReader& jobs, distributed::ByteWriter& results) override {
    m_evaluator.serve(count, jobs, results);
  }

 private:
  static Scenario evolvingScenario(distributed::ByteReader& setup) {
    Scenario s = getScenario(setup);
    if (!s.evolution || !s.controller.gnp) throw std::logic_error(s.sourcePath + " does not evolve");
    return s;
  }

  Scenario m_scenario;
  evolution::GnpEvaluator m_evaluator;
};

}  // namespace

void putScenario(distributed::ByteWriter& w, const Scenario& scenario) {
  w.putString(scenario.sourcePath);
  w.putString(scenario.resolvedYaml);
  w.put<int>(scenario.evolution ? scenario.evolution->threads : 0);  // --threads is not in the resolved YAML
}

Scenario getScenario(distributed::ByteReader& r) {
  const std::string path = r.getString();
  const std::string yaml = r.getString();
  const int threads = r.get<int>();
  Scenario s = parseScenario(yaml, path);
  if (s.evolution) s.evolution->threads = threads;
  return s;
}

distributed::Bytes evaluationSetup(const Scenario& scenario) {
  distributed::ByteWriter w;
  putScenario(w, scenario);
  return w.take();
}

distributed::ServiceMaker evaluationService() {
  return [](distributed::ByteReader& setup) { return std::make_unique<EvaluationService>(setup); };
}

distributed::ServiceTable experimentServices() { return {{kEvaluationService, evaluationService()}, {kSweepRunsService, sweepRunsService()}}; }

EvolutionResult runEvolution(const Scenario& scenario, const RunRecording& recording, const GenerationCallback& onGeneration,
                             const EvolutionControl& control) {
  const EvolutionSettings& settings = *scenario.evolution;
  const gnp::GnpConfig& prototype = *scenario.controller.gnp;
  evolution::Problem problem{scenario.world, scenario.task, settings.fitness};
  evolution::GnpEvaluator evaluator(problem, prototype, settings.threads);
  if (settings.evaluationCache) evaluator.useCache(kEvaluationCacheBytes);
  EvolutionResult result;
  distributed::Farm* farm = distributed::currentFarm();
  if (farm != nullptr && farm->workers() == 0) farm = nullptr;
  const distributed::Farm::Traffic trafficBefore = farm ? farm->traffic() : distributed::Farm::Traffic{};
  if (farm) {
    evaluator.farmOut(*farm, kEvaluationService, evaluationSetup(scenario), kJobsPerThread * static_cast<std::size_t>(evaluator.threads()));
    result.ranks = farm->ranks();
  }
  evolution::GnpEvolution evolution(settings.generation, prototype.library, evaluator, scenario.seed);
  result.threads = evaluator.threads();
  double before = 0.0;  // evolving time before the resume
  std::vector<evolution::EvaluationFault> earlierFaults;
  if (const Checkpoint* c = control.resumeFrom) {
    evolution.restore(c->state);
    evaluator.restoreWorldSteps(c->worldSteps);
    result.generations = c->generations;
    earlierFaults = c->faults;
    before = c->wallTimeS;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const auto allFaults = [&] {
    std::vector<evolution::EvaluationFault> all = earlierFaults;
    all.insert(all.end(), evaluator.faults().begin(), evaluator.faults().end());
    return all;
  };
  while (!evolution.done()) {
    result.generations.push_back(evolution.runGeneration());
    if (onGeneration) onGeneration(result.generations.back());
    const bool stop = control.stopRequested && control.stopRequested();
    const int g = evolution.generation();
    if (control.writeCheckpoint && !evolution.done() &&
        (stop || (control.checkpointEvery > 0 && g % control.checkpointEvery == 0))) {
      control.writeCheckpoint(Checkpoint{scenario.sourcePath, scenario.resolvedYaml, evolution.state(), result.generations,
                                         allFaults(), evaluator.worldSteps(), elapsed(), std::nullopt, scenario.inputs});
    }
    if (stop && !evolution.done()) {
      result.interrupted = true;
      break;
    }
  }
  // A stop asked during the last generation is one asked during the evolution: the run ends as
  // an interrupted one does, with its re-tests and outputs (it has done every generation).
  if (!result.interrupted && control.stopRequested && control.stopRequested()) result.interrupted = true;
  result.evolutionWallTimeS = elapsed();
  result.worldSteps = evaluator.worldSteps();
  result.simulatedSteps = evaluator.simulatedSteps();
  result.cacheHits = evaluator.cacheHits();
  if (const evolution::EvaluationCache* cache = evaluator.cache()) {
    result.cacheBytes = static_cast<long>(cache->bytes());
    result.cacheRestarts = cache->restarts();
  }
  if (farm) result.traffic = farm->traffic().since(trafficBefore);
  result.faults = allFaults();
  if (settings.generation.structure.changesSize()) {
    result.finalFitness = evolution.fitness();
    result.finalSizes = evolution.sizes();
    result.finalFront = evolution::paretoOrder(result.finalFitness, result.finalSizes).front;
  }

  // Re-test the fittest on the held-out tests, all on the same episode seeds, and rank them by
  // the measurement (ties: the fitter first).
  // With size as an objective the front holds many copies of a point: each is re-tested once.
  const std::vector<std::size_t> order = evolution.distinctRanking();
  const std::size_t top = std::min(order.size(), static_cast<std::size_t>(settings.top));
  result.tested.resize(top);
  // A stop asked for while the fittest of a finished evolution are re-tested ends the run
  // (RunStopped); after an interrupted evolution the re-tests are part of what it hands out.
  RunRecording measureOnly{.keepTraces = false, .traceFolder = {}};
  if (!result.interrupted) measureOnly.stopRequested = control.stopRequested;
  for (std::size_t r = 0; r < top; ++r) {
    TestedIndividual& t = result.tested[r];
    t.index = order[r];
    t.fitness = evolution.fitness()[t.index];
    // Its place by fitness (NSGA-II's order is not one by fitness).
    t.fitnessRank = settings.generation.structure.sizeObjective
                        ? 1 + static_cast<int>(std::count_if(evolution.fitness().begin(), evolution.fitness().end(), [&](double f) { return f > t.fitness; }))
                        : static_cast<int>(r + 1);
    t.individual = evolution.population()[t.index];
    gnp::GnpController controller = controllerFor(scenario, t.individual);
    try {
      t.test = runController(scenario, controller, measureOnly, false).meanTotal(true);
      t.score = choiceScore(settings.choose, t.test);
    } catch (const PhysicsFault& fault) {  // never chosen; reported with the evolution's skips
      t.test.fill(std::numeric_limits<double>::quiet_NaN());
      t.score = evolution::kSkippedFitness;
      result.faults.push_back({static_cast<std::uint64_t>(evolution.generation()), t.index, false,
                               std::string("re-testing: ") + fault.what()});
    }
  }
  std::stable_sort(result.tested.begin(), result.tested.end(),
                   [](const TestedIndividual& a, const TestedIndividual& b) { return a.score > b.score; });
  gnp::GnpController chosen = controllerFor(scenario, result.tested.front().individual);
  RunRecording chosenRecording = recording;
  // The chosen individual's run is part of what was done after an interrupted evolution; after a
  // finished one, a stop anywhere in it ends the run.
  chosenRecording.stopRequested = result.interrupted ? std::function<bool()>{} : control.stopRequested;
  chosenRecording.stopEndsRun = true;
  result.chosenRun = runController(scenario, chosen, chosenRecording, true);
  return result;
}

ScenarioController scenarioController(const Scenario& scenario, const GenerationCallback& onGeneration,
                                      const std::function<bool()>& stopRequested) {
  if (!scenario.evolution) return {scenario.controller.make()};
  EvolutionControl control;
  control.stopRequested = stopRequested;
  const EvolutionResult evolved = runEvolution(scenario, RunRecording{.keepTraces = false, .traceFolder = {}}, onGeneration, control);
  if (evolved.interrupted) throw RunStopped("during an evolution");
  return {std::make_unique<gnp::GnpController>(controllerFor(scenario, evolved.tested.front().individual)), evolved.evolutionWallTimeS,
          evolved.worldSteps};
}

TransferredRun runAndTransfer(const Scenario& scenario, std::optional<Backend> other, const RunRecording& recording,
                              const GenerationCallback& onGeneration, const std::vector<Environment>* measuredOn) {
  const ScenarioController made = scenarioController(scenario, onGeneration, recording.stopEndsRun ? recording.stopRequested : std::function<bool()>{});
  Controller& controller = *made.controller;
  Scenario measured = scenario;
  if (measuredOn) measured.task.testEnvironments = *measuredOn;
  TransferredRun out;
  out.source = runController(measured, controller, recording, true);
  out.trainingWallTimeS = made.evolutionWallTimeS + out.source.trainingWallTimeS;
  out.trainingSteps = made.evolutionSteps + out.source.trainingSteps();
  if (!other) return out;
  // A copy only this function runs (its tests may be another scenario's: no resolved YAML
  // describes it, and none is written or checkpointed).
  Scenario elsewhere = measured;
  elsewhere.world.backend = *other;
  out.transferred = runController(elsewhere, controller, recording, false);
  return out;
}

}  // namespace gnplab
