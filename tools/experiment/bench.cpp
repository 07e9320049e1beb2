#include "tools/experiment/bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "controllers/chase_controller.hpp"
#include "evolution/gnp_evaluator.hpp"
#include "sim/episode.hpp"
#include "sim/random.hpp"
#include "tools/experiment/evolution_run.hpp"

namespace gnplab {

namespace {

using Clock = std::chrono::steady_clock;

/// The best of `repeats` timings of f (seconds): the least disturbed by the machine.
template <class F>
double bestOf(int repeats, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

}  // namespace

double referenceLoopNs(long steps) {
  // Turn half the angle to the ball, at most 25°, at a constant speed.
  double x = 110, y = 90, th = 1.0, sink = 0.0;
  const double bx = 30, by = 150, v = 1.0, halfPi = 1.5707963267948966;
  const double seconds = bestOf(5, [&] {
    for (long k = 0; k < steps; ++k) {
      const double angle = std::remainder(std::atan2(by - y, bx - x) - th, 2.0 * 3.141592653589793);
      th += std::clamp(0.5 * angle, -0.4363, 0.4363);
      x = std::clamp(x + v * std::cos(th), 3.75, 216.25);
      y = std::clamp(y + v * std::sin(th), 3.75, 176.25);
      if (x <= 3.75 || x >= 216.25) th = halfPi - th;  // keep it moving
      sink += x;
    }
  });
  volatile double keep = sink;  // the loop's result is used: the compiler keeps the loop
  (void)keep;
  return 1e9 * seconds / static_cast<double>(steps);
}

double episodeLoopNs(const WorldConfig& config, long steps) {
  const std::unique_ptr<World> world = makeWorld(config);
  ChaseController concrete(ChaseConfig{0.5, 25.0, 1.0, config.field.wheelSeparationCm});
  Controller* chase = &concrete;  // called as every controller is: through the interface
  StartState start;
  start.ballPosition = {30, 150};
  Rng rng(1);
  long simulated = 0;
  const double seconds = bestOf(5, [&] {
    world->reset(start);
    chase->reset(1);
    simulated = runEpisode(*world, *chase, steps, RewardFunction{}, TerminationRule{}, BallPlacementRule{}, rng, [](const StepView&) {}).steps;
  });
  return 1e9 * seconds / static_cast<double>(simulated);
}

EvaluationTiming timeEvaluation(const Scenario& scenario, Backend backend) {
  const gnp::GnpConfig& prototype = *scenario.controller.gnp;
  evolution::Problem problem{scenario.world, scenario.task, scenario.evolution->fitness};
  problem.world.backend = backend;
  Rng rng(7);
  std::vector<gnp::Individual> population;
  for (int i = 0; i < scenario.evolution->generation.populationSize(); ++i) population.push_back(gnp::randomIndividual(*prototype.library, rng));
  EvaluationTiming timing;
  for (int t = 1; t <= 2; ++t) {
    evolution::GnpEvaluator evaluator(problem, prototype, t);
    std::vector<double> fitness;
    std::vector<gnp::Individual> copy = population;
    (t == 1 ? timing.oneThreadS : timing.twoThreadsS) = bestOf(3, [&] { evaluator.evaluate(copy, fitness, 1, 1); });
    timing.worldSteps = evaluator.worldSteps() / 3;
  }
  return timing;
}

WorkloadTiming timeWorkload(const Scenario& scenario, Backend backend, int threads, int generations) {
  Scenario s = withOverrides(scenario, {.backend = backend, .threads = threads});
  s.evolution->generation.generations = generations;  // not a scenario key of its own: the run is timed, never written
  const EvolutionResult r = runEvolution(s, RunRecording{.keepTraces = false, .traceFolder = {}}, {});
  WorkloadTiming timing{.wallTimeS = r.evolutionWallTimeS, .worldSteps = r.worldSteps, .simulatedSteps = r.simulatedSteps,
                        .cacheHits = r.cacheHits, .bestFitness = r.generations.back().best};
  for (const auto& g : r.generations) {
    timing.hillClimbEvaluated += g.hillClimbEvaluations;
    timing.hillClimbSkipped += g.hillClimbSkipped;
  }
  return timing;
}

}  // namespace gnplab
