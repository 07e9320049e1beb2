#include "evolution/hill_climbing.hpp"

#include <algorithm>

namespace gnplab::evolution {

std::vector<std::size_t> hillClimbTargets(const std::vector<std::size_t>& ranked, const std::vector<double>& fitness, int count,
                                          bool distinctFitness) {
  std::vector<std::size_t> out;
  for (std::size_t i : ranked) {
    if (out.size() >= static_cast<std::size_t>(std::max(0, count))) break;
    if (distinctFitness && !out.empty() && fitness[out.back()] == fitness[i]) continue;  // ranked: equal values are adjacent
    out.push_back(i);
  }
  return out;
}

HillClimbResult hillClimb(const gnp::Individual& start, const gnp::NodeLibrary& library, GnpEvaluator& evaluator,
                          std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index, bool skipUnused) {
  HillClimbResult out;
  std::vector<gnp::Individual> candidates{start};
  std::vector<double> fitness;
  std::vector<std::vector<std::uint8_t>> used;
  evaluator.evaluateAlike(candidates, fitness, used, runSeed, generation, index);
  out.individual = start;
  out.fitness = fitness.front();
  out.evaluations = 1;
  std::vector<std::uint8_t> usedByBest = used.front();
  const int lastNode = library.size() - 1;
  candidates.assign(static_cast<std::size_t>(lastNode), start);
  for (std::size_t c = 0; c < out.individual.connections.size(); ++c) {
    if (skipUnused && usedByBest[c] == 0) {
      out.individual.connections[c] = lastNode;  // every candidate ties with the parent: the last one wins
      out.skippedEvaluations += lastNode;
      continue;
    }
    for (int to = 1; to <= lastNode; ++to) {
      gnp::Individual& k = candidates[static_cast<std::size_t>(to - 1)];
      k.connections = out.individual.connections;  // same size: no allocation after the first
      k.q = out.individual.q;
      k.connections[c] = to;
    }
    evaluator.evaluateAlike(candidates, fitness, used, runSeed, generation, index);
    out.evaluations += lastNode;
    std::size_t best = 0;
    for (std::size_t i = 1; i < fitness.size(); ++i) {
      if (fitness[i] >= fitness[best]) best = i;
    }
    out.individual.connections[c] = static_cast<int>(best) + 1;
    out.fitness = fitness[best];
    usedByBest = used[best];
  }
  return out;
}

}  // namespace gnplab::evolution
