#pragma once
/// Hill climbing on an individual's connections (thesis chapter 5, Pseudo code 14): for each node, for
/// each of its connections in turn, try every node but the start node as its end, evaluate,
/// and keep the best (ties go to the later candidate, as the code's ≥ does). The candidates of
/// one connection are evaluated in parallel on the same episode seeds, so the result does not
/// depend on the thread count.
///
/// A connection that the individual's episodes never read cannot change them: every candidate
/// for it has the parent's fitness exactly, so with `skipUnused` it is set to the last candidate
/// (where the full search, ties going later, would put it) without simulating any (a test
/// checks both searches give the same individual and fitness).
#include <cstdint>
#include <vector>

#include "controllers/gnp/individual.hpp"
#include "evolution/gnp_evaluator.hpp"
#include "evolution/node_operators.hpp"

namespace gnplab::evolution {

struct HillClimbResult {
  gnp::Individual individual;
  double fitness = 0.0;
  long evaluations = 0;        ///< candidates simulated
  long skippedEvaluations = 0; ///< candidates not simulated: their connection was never read
  std::vector<std::uint8_t> used;  ///< per connection: read by the result's episodes
};

/// Which individuals a generation climbs, given them `ranked` fittest first: the first `count`
/// or, with `distinctFitness`, the first of each of `count` different fitness values.
/// Evaluation is deterministic, so two individuals of exactly one fitness are almost always one
/// behaviour (a kept elite and its clone, or a variant differing in connections never read):
/// climbing both would reach one optimum twice.
std::vector<std::size_t> hillClimbTargets(const std::vector<std::size_t>& ranked, const std::vector<double>& fitness, int count,
                                          bool distinctFitness);

/// Climb from `start` (evaluated first, on the seeds of (generation, index)).
HillClimbResult hillClimb(const gnp::Individual& start, const gnp::NodeLibrary& library, GnpEvaluator& evaluator,
                          std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index, bool skipUnused = true);
/// Climb from each of `starts` at once, climb r on the seeds of (generation, firstIndex + r): the
/// climbs go through the connections together, so that one batch holds every climb's candidates
/// for a connection (ten climbs: 160 jobs for the threads and ranks instead of 16). Each climb
/// is exactly the one hillClimb makes (a test checks it).
std::vector<HillClimbResult> hillClimbTogether(const std::vector<gnp::Individual>& starts, const gnp::NodeLibrary& library,
                                               GnpEvaluator& evaluator, std::uint64_t runSeed, std::uint64_t generation,
                                               std::uint64_t firstIndex, bool skipUnused = true);

/// Pseudo code 14 extended to the node attributes [ours] (individuals with their own node lists,
/// after hillClimbTogether): node by node, each attribute of a node the climb's episodes ran tries
/// one step either way (attributeSteps); the best candidate that is strictly fitter replaces the
/// climb's individual. One batch per node holds every climb's candidates; climb r runs on the
/// seeds of (generation, firstIndex + r), as its connection climb did.
void climbAttributes(std::vector<HillClimbResult>& climbs, const gnp::NodeLibrary& library, GnpEvaluator& evaluator,
                     const AttributeBounds& bounds, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t firstIndex);

}  // namespace gnplab::evolution
