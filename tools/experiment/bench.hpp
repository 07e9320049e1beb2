#pragma once
/// The workload figures of `gnplab bench`: the inner loop against a hand-written one, the
/// parallel evaluation of a population, and generations of an evolution as `gnplab run` runs
/// them. Timings only: they assert nothing (the micro figures are Google Benchmark's,
/// tests/bench).
#include "sim/world_factory.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {

/// The machine's limit for this kind of loop: a hand-written kinematic step (turn, move,
/// clamp to the pitch) with a trivial controller, no observation struct, no metrics, no
/// virtual calls. ns per step, the best of 5.
double referenceLoopNs(long steps);

/// gnplab's own episode loop (World, observation, controller, metrics callback) with the chase
/// controller: ns per step on `world`'s backend, the best of 5.
double episodeLoopNs(const WorldConfig& world, long steps);

/// The scenario's fitness of a random population on `backend`, on 1 and 2 threads (best of 3 each).
struct EvaluationTiming {
  double oneThreadS = 0.0, twoThreadsS = 0.0;
  long worldSteps = 0;  ///< of one evaluation
};
EvaluationTiming timeEvaluation(const Scenario& scenario, Backend backend);

/// `generations` generations of the scenario's evolution on `backend` and `threads`.
struct WorkloadTiming {
  double wallTimeS = 0.0;
  long worldSteps = 0;      ///< of every evaluation (the cache's answers counted)
  long simulatedSteps = 0;  ///< of those simulated
  long cacheHits = 0;       ///< evaluations the cache answered
  long hillClimbEvaluated = 0, hillClimbSkipped = 0;
  double bestFitness = 0.0;  ///< at the last generation
};
WorkloadTiming timeWorkload(const Scenario& scenario, Backend backend, int threads, int generations);

}  // namespace gnplab
