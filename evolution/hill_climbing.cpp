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
  return std::move(hillClimbTogether({start}, library, evaluator, runSeed, generation, index, skipUnused).front());
}

std::vector<HillClimbResult> hillClimbTogether(const std::vector<gnp::Individual>& starts, const gnp::NodeLibrary& library,
                                               GnpEvaluator& evaluator, std::uint64_t runSeed, std::uint64_t generation,
                                               std::uint64_t firstIndex, bool skipUnused) {
  const std::size_t climbs = starts.size();
  std::vector<HillClimbResult> out(climbs);
  std::vector<gnp::Individual> candidates = starts;
  std::vector<std::uint64_t> indices(climbs);
  for (std::size_t r = 0; r < climbs; ++r) indices[r] = firstIndex + r;
  std::vector<double> fitness;
  std::vector<std::vector<std::uint8_t>> used;
  evaluator.evaluateAlike(candidates, fitness, used, runSeed, generation, indices);
  std::vector<std::vector<std::uint8_t>> usedByBest(climbs);
  for (std::size_t r = 0; r < climbs; ++r) {
    out[r].individual = starts[r];
    out[r].fitness = fitness[r];
    out[r].evaluations = 1;
    usedByBest[r] = used[r];
  }
  const int lastNode = library.size() - 1;
  const auto block = static_cast<std::size_t>(lastNode);  // a climb's candidates for a connection: every end but the start node
  const std::size_t connections = climbs > 0 ? starts.front().connections.size() : 0;
  std::vector<std::size_t> climbing;  // the climbs whose candidates are in this connection's batch, in order
  for (std::size_t c = 0; c < connections; ++c) {
    climbing.clear();
    indices.clear();
    for (std::size_t r = 0; r < climbs; ++r) {
      if (skipUnused && usedByBest[r][c] == 0) {
        out[r].individual.connections[c] = lastNode;  // every candidate ties with the parent: the last one wins
        out[r].skippedEvaluations += lastNode;
        continue;
      }
      climbing.push_back(r);
    }
    if (climbing.empty()) continue;
    candidates.resize(climbing.size() * block);
    for (std::size_t j = 0; j < climbing.size(); ++j) {
      const HillClimbResult& climb = out[climbing[j]];
      for (int to = 1; to <= lastNode; ++to) {
        gnp::Individual& k = candidates[j * block + static_cast<std::size_t>(to - 1)];
        k.connections = climb.individual.connections;  // same size: no allocation once the batch has been this large
        k.q = climb.individual.q;
        k.connections[c] = to;
        indices.push_back(firstIndex + climbing[j]);
      }
    }
    evaluator.evaluateAlike(candidates, fitness, used, runSeed, generation, indices);
    for (std::size_t j = 0; j < climbing.size(); ++j) {
      HillClimbResult& climb = out[climbing[j]];
      std::size_t best = j * block;
      for (std::size_t i = best + 1; i < (j + 1) * block; ++i) {
        if (fitness[i] >= fitness[best]) best = i;  // ties go to the later candidate, as the code's >= does
      }
      climb.individual.connections[c] = static_cast<int>(best - j * block) + 1;
      climb.fitness = fitness[best];
      climb.evaluations += lastNode;
      usedByBest[climbing[j]] = used[best];
    }
  }
  return out;
}

}  // namespace gnplab::evolution
