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
  // Climbs of individuals with their own node lists may differ in size: each its own ends.
  const auto lastNodeOf = [&](std::size_t r) { return gnp::nodesOf(starts[r], library).size() - 1; };
  std::size_t connections = 0;
  for (const gnp::Individual& s : starts) connections = std::max(connections, s.connections.size());
  std::vector<std::size_t> climbing;  // the climbs whose candidates are in this connection's batch, in order
  std::vector<std::size_t> firstCandidate;  // theirs: from here, lastNode of them
  for (std::size_t c = 0; c < connections; ++c) {
    climbing.clear();
    firstCandidate.clear();
    indices.clear();
    std::size_t total = 0;
    for (std::size_t r = 0; r < climbs; ++r) {
      if (c >= starts[r].connections.size()) continue;
      const int lastNode = lastNodeOf(r);
      if (skipUnused && usedByBest[r][c] == 0) {
        out[r].individual.connections[c] = lastNode;  // every candidate ties with the parent: the last one wins
        out[r].skippedEvaluations += lastNode;
        continue;
      }
      climbing.push_back(r);
      firstCandidate.push_back(total);
      total += static_cast<std::size_t>(lastNode);
    }
    if (climbing.empty()) continue;
    candidates.resize(total);
    for (std::size_t j = 0; j < climbing.size(); ++j) {
      const HillClimbResult& climb = out[climbing[j]];
      for (int to = 1; to <= lastNodeOf(climbing[j]); ++to) {
        gnp::Individual& k = candidates[firstCandidate[j] + static_cast<std::size_t>(to - 1)];
        k.connections = climb.individual.connections;  // same size: no allocation once the batch has been this large
        k.q = climb.individual.q;
        k.nodes = climb.individual.nodes;
        k.connections[c] = to;
        indices.push_back(firstIndex + climbing[j]);
      }
    }
    evaluator.evaluateAlike(candidates, fitness, used, runSeed, generation, indices);
    for (std::size_t j = 0; j < climbing.size(); ++j) {
      HillClimbResult& climb = out[climbing[j]];
      const int lastNode = lastNodeOf(climbing[j]);
      const std::size_t first = firstCandidate[j];
      std::size_t best = first;
      for (std::size_t i = first + 1; i < first + static_cast<std::size_t>(lastNode); ++i) {
        if (fitness[i] >= fitness[best]) best = i;  // ties go to the later candidate, as the code's >= does
      }
      climb.individual.connections[c] = static_cast<int>(best - first) + 1;
      climb.fitness = fitness[best];
      climb.evaluations += lastNode;
      usedByBest[climbing[j]] = used[best];
    }
  }
  for (std::size_t r = 0; r < climbs; ++r) out[r].used = std::move(usedByBest[r]);
  return out;
}

void climbAttributes(std::vector<HillClimbResult>& climbs, const gnp::NodeLibrary& library, GnpEvaluator& evaluator,
                     const AttributeBounds& bounds, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t firstIndex) {
  std::vector<gnp::Individual> candidates;
  std::vector<std::size_t> owner;  // per candidate: its climb
  std::vector<std::uint64_t> indices;
  std::vector<double> fitness;
  std::vector<std::vector<std::uint8_t>> used;
  std::size_t nodes = 0;
  for (const HillClimbResult& c : climbs) nodes = std::max(nodes, static_cast<std::size_t>(gnp::nodesOf(c.individual, library).size()));
  for (std::size_t n = 1; n < nodes; ++n) {  // node by node, every climb's steps for it in one batch
    candidates.clear();
    owner.clear();
    indices.clear();
    for (std::size_t r = 0; r < climbs.size(); ++r) {
      const gnp::NodeLibrary& own = gnp::nodesOf(climbs[r].individual, library);
      if (n >= static_cast<std::size_t>(own.size())) continue;
      // A node the episodes never ran cannot change them: none of its connections was read.
      const int first = own.connectionOffset(static_cast<int>(n), 0);
      const int last = n + 1 < static_cast<std::size_t>(own.size()) ? own.connectionOffset(static_cast<int>(n) + 1, 0) : own.connectionCount();
      const std::vector<std::uint8_t>& read = climbs[r].used;
      if (std::none_of(read.begin() + first, read.begin() + last, [](std::uint8_t u) { return u != 0; })) continue;
      for (gnp::Individual& k : attributeSteps(climbs[r].individual, library, static_cast<int>(n), bounds)) {
        candidates.push_back(std::move(k));
        owner.push_back(r);
        indices.push_back(firstIndex + r);
      }
    }
    if (candidates.empty()) continue;
    evaluator.evaluateAlike(candidates, fitness, used, runSeed, generation, indices);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      HillClimbResult& climb = climbs[owner[i]];
      ++climb.evaluations;
      if (fitness[i] > climb.fitness) {  // strictly better: an attribute that changes nothing stays
        climb.individual = candidates[i];
        climb.fitness = fitness[i];
        climb.used = used[i];
      }
    }
  }
}

}  // namespace gnplab::evolution
