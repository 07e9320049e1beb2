#include "evolution/gnp_evolution.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <span>
#include <tuple>
#include <stdexcept>

#include "evolution/gnp_operators.hpp"
#include "evolution/hill_climbing.hpp"
#include "evolution/pareto.hpp"

namespace gnplab::evolution {

namespace {

constexpr std::uint64_t kInitialStream = 0x1417;  ///< seed path tags: the random first population
constexpr std::uint64_t kBreedStream = 0xb7ee;    ///< and each generation's breeding
constexpr std::uint64_t kHillClimbStream = 0x4111c11b;  ///< hill climbing's episode seeds

}  // namespace

GnpEvolution::GnpEvolution(EvolutionConfig config, std::shared_ptr<const gnp::NodeLibrary> library, GnpEvaluator& evaluator,
                           std::uint64_t seed)
    : m_config(config), m_library(std::move(library)), m_evaluator(evaluator), m_seed(seed) {
  if (config.islandSize() < 1 || config.elites < 0 || config.mutants < 0 || config.crossovers < 0 || config.islands.count < 1) {
    throw std::invalid_argument("the population needs at least one individual");
  }
  if (config.islands.migrants < 0 || config.islands.migrants > config.islandSize()) {
    throw std::invalid_argument("an island cannot send more migrants than it holds");
  }
  if (config.tournament < 1) throw std::invalid_argument("a tournament needs at least one entrant");
  Rng rng(deriveSeed(seed, {kInitialStream}));
  const StructureConfig& st = config.structure;
  if (st.evolvesNodes() && (st.minNodes < 2 || st.maxNodes < st.minNodes)) throw std::invalid_argument("the node bounds need 2 <= min_nodes <= max_nodes");
  if (st.evolvesNodes() && m_library->subNodes() != 1) throw std::invalid_argument("the node list evolves for plain GNP only (sub_nodes 1)");
  for (int i = 0; i < config.populationSize(); ++i) {
    m_population.push_back(st.initialNodes > 0 ? gnp::randomSizedIndividual(*m_library, st.initialNodes, rng) : gnp::randomIndividual(*m_library, rng));
  }
}

namespace {

/// Indices first … first + count − 1, fittest first (ties: lower index first).
std::vector<std::size_t> fittestFirst(const std::vector<double>& fitness, std::size_t first, std::size_t count) {
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), first);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
  return order;
}

}  // namespace

std::vector<int> GnpEvolution::sizes() const {
  std::vector<int> out;
  for (const gnp::Individual& ind : m_evaluated) out.push_back(gnp::reachableCount(ind, *m_library));
  return out;
}

std::vector<std::size_t> GnpEvolution::rank(std::size_t first, std::size_t count, std::size_t* distinctPoints) const {
  if (!m_config.structure.sizeObjective) {
    if (distinctPoints) *distinctPoints = count;
    return fittestFirst(m_fitness, first, count);
  }
  const std::vector<int> all = sizes();
  ParetoOrder p = paretoOrder(std::span<const double>(m_fitness).subspan(first, count), std::span<const int>(all).subspan(first, count));
  for (std::size_t& i : p.order) i += first;
  // Copies of a point (one fitness, one size: a kept elite's clones) go after every distinct
  // point, or they fill the elites and the front stops moving.
  std::vector<std::size_t> distinct, copies;
  for (std::size_t i : p.order) {
    const bool copy = std::any_of(distinct.begin(), distinct.end(), [&](std::size_t k) { return m_fitness[k] == m_fitness[i] && all[k] == all[i]; });
    (copy ? copies : distinct).push_back(i);
  }
  if (distinctPoints) *distinctPoints = distinct.size();
  distinct.insert(distinct.end(), copies.begin(), copies.end());
  return distinct;
}

std::vector<std::size_t> GnpEvolution::ranking() const { return rank(0, m_fitness.size(), nullptr); }

std::vector<std::size_t> GnpEvolution::distinctRanking() const {
  std::size_t distinct = 0;
  std::vector<std::size_t> order = rank(0, m_fitness.size(), &distinct);
  order.resize(distinct);
  return order;
}

std::vector<std::size_t> GnpEvolution::islandRanking(int island) const {
  const auto size = static_cast<std::size_t>(m_config.islandSize());
  return rank(static_cast<std::size_t>(island) * size, size, nullptr);
}

std::vector<std::size_t> GnpEvolution::islandFittest(int island) const {
  const auto size = static_cast<std::size_t>(m_config.islandSize());
  return fittestFirst(m_fitness, static_cast<std::size_t>(island) * size, size);
}

void GnpEvolution::migrate() {
  const int count = m_config.islands.count;
  const auto migrants = static_cast<std::size_t>(m_config.islands.migrants);
  std::vector<std::vector<std::size_t>> ranked;
  for (int k = 0; k < count; ++k) ranked.push_back(islandRanking(k));
  // Chosen from the islands as they were, then placed: the ring's order does not matter.
  std::vector<std::pair<gnp::Individual, double>> leaving;
  for (int k = 0; k < count; ++k) {
    for (std::size_t j = 0; j < migrants; ++j) leaving.emplace_back(m_evaluated[ranked[static_cast<std::size_t>(k)][j]], m_fitness[ranked[static_cast<std::size_t>(k)][j]]);
  }
  for (int k = 0; k < count; ++k) {
    const std::vector<std::size_t>& destination = ranked[static_cast<std::size_t>((k + 1) % count)];
    for (std::size_t j = 0; j < migrants; ++j) {
      const std::size_t place = destination[destination.size() - 1 - j];  // its last (least fit, or last in NSGA-II's order)
      std::tie(m_evaluated[place], m_fitness[place]) = leaving[static_cast<std::size_t>(k) * migrants + j];
    }
  }
}

GenerationStats GnpEvolution::runGeneration() {
  const auto t0 = std::chrono::steady_clock::now();
  ++m_generation;
  const std::size_t faultsBefore = m_evaluator.faults().size();
  const long hitsBefore = m_evaluator.cacheHits();
  m_known.resize(m_population.size(), false);
  m_next.resize(m_population.size(), 0.0);
  m_evaluator.evaluate(m_population, m_next, m_seed, static_cast<std::uint64_t>(m_generation), &m_known);
  std::swap(m_fitness, m_next);
  std::swap(m_evaluated, m_population);
  GenerationStats stats;
  stats.generation = m_generation;
  stats.bestBeforeHillClimbing = *std::max_element(m_fitness.begin(), m_fitness.end());
  if (m_config.hillClimbs(m_generation)) {
    stats.hillClimbed = true;
    // Each island's targets; their episode seeds are numbered across the islands.
    std::vector<std::size_t> order;
    for (int k = 0; k < m_config.islands.count; ++k) {
      const std::vector<std::size_t> ranked = islandFittest(k);
      const std::vector<std::size_t> targets = hillClimbTargets(ranked, m_fitness, m_config.hillClimbElites, m_config.hillClimbDistinct);
      order.insert(order.end(), targets.begin(), targets.end());
    }
    std::vector<gnp::Individual> starts;
    for (std::size_t i : order) starts.push_back(m_evaluated[i]);
    std::vector<HillClimbResult> climbed = hillClimbTogether(starts, *m_library, m_evaluator, deriveSeed(m_seed, {kHillClimbStream}),
                                                             static_cast<std::uint64_t>(m_generation), 0, m_config.hillClimbSkipUnused);
    if (m_config.structure.hillClimbAttributes) {
      climbAttributes(climbed, *m_library, m_evaluator, m_config.structure.bounds, deriveSeed(m_seed, {kHillClimbStream}),
                      static_cast<std::uint64_t>(m_generation), 0);
    }
    for (std::size_t r = 0; r < order.size(); ++r) {  // climb r on the seeds of (generation, r), as climbed one by one
      m_evaluated[order[r]] = std::move(climbed[r].individual);
      m_fitness[order[r]] = climbed[r].fitness;
      stats.hillClimbEvaluations += climbed[r].evaluations;
      stats.hillClimbSkipped += climbed[r].skippedEvaluations;
    }
  }
  const std::vector<std::size_t> order = fittestFirst(m_fitness, 0, m_fitness.size());
  for (std::size_t k = 0; k < stats.top.size(); ++k) {
    stats.top[k] = k < order.size() ? m_fitness[order[k]] : std::numeric_limits<double>::quiet_NaN();
  }
  // best, mean, worst over those the guard did not skip.
  double sum = 0.0;
  long counted = 0;
  stats.best = -std::numeric_limits<double>::infinity();
  stats.worst = std::numeric_limits<double>::infinity();
  for (double f : m_fitness) {
    if (f == kSkippedFitness) continue;
    stats.best = std::max(stats.best, f);
    stats.worst = std::min(stats.worst, f);
    sum += f;
    ++counted;
  }
  if (counted == 0) stats.best = stats.worst = kSkippedFitness;
  stats.mean = counted > 0 ? sum / static_cast<double>(counted) : kSkippedFitness;
  stats.skipped = static_cast<long>(m_evaluator.faults().size() - faultsBefore);
  stats.cacheHits = m_evaluator.cacheHits() - hitsBefore;
  if (!done() && m_config.migrates(m_generation)) {
    migrate();  // after the statistics: they are of the generation as evaluated and climbed
  }
  if (!done()) breed();
  stats.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

EvolutionState GnpEvolution::state() const {
  if (m_generation < 1 || done()) throw std::logic_error("an evolution has a state to resume from only between generations");
  return {m_generation, m_population, m_known, m_next};
}

void GnpEvolution::restore(EvolutionState state) {
  const auto n = static_cast<std::size_t>(m_config.populationSize());
  if (state.generation < 1 || state.generation >= m_config.generations) {
    throw std::invalid_argument("the checkpoint is after generation " + std::to_string(state.generation) + " of a run of " +
                                std::to_string(m_config.generations));
  }
  if (state.population.size() != n || state.known.size() != n || state.knownFitness.size() != n) {
    throw std::invalid_argument("the checkpoint holds " + std::to_string(state.population.size()) + " individuals; the population has " +
                                std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    try {
      gnp::checkIndividual(state.population[i], *m_library);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("individual " + std::to_string(i) + " of the checkpoint: " + e.what());
    }
  }
  m_generation = state.generation;
  m_population = std::move(state.population);
  m_known = std::move(state.known);
  m_next = std::move(state.knownFitness);
  m_evaluated.clear();
  m_fitness.clear();
}

void GnpEvolution::vary(gnp::Individual& child, Rng& rng) const {
  const StructureConfig& st = m_config.structure;
  if (!st.evolvesNodes()) return;  // the thesis's GNP draws nothing more
  if (rng.uniform01() < st.addProbability) addNode(child, *m_library, st.maxNodes, rng);
  if (rng.uniform01() < st.deleteProbability) deleteNode(child, *m_library, st.minNodes, rng);
  mutateAttributes(child, *m_library, st, rng);
}

void GnpEvolution::breed() {
  m_population.clear();
  m_known.clear();
  m_next.clear();
  const auto offspring = [&](gnp::Individual child) {
    if (!m_config.inheritValues) std::fill(child.q.begin(), child.q.end(), 0.0);
    m_population.push_back(std::move(child));
    m_known.push_back(false);
    m_next.push_back(0.0);
  };
  const auto size = static_cast<std::size_t>(m_config.islandSize());
  for (int k = 0; k < m_config.islands.count; ++k) {
    // One island: the thesis's stream of (seed, generation); islands: a stream each.
    Rng rng(m_config.islands.count == 1
                ? deriveSeed(m_seed, {kBreedStream, static_cast<std::uint64_t>(m_generation)})
                : deriveSeed(m_seed, {kBreedStream, static_cast<std::uint64_t>(m_generation), static_cast<std::uint64_t>(k)}));
    const std::size_t base = static_cast<std::size_t>(k) * size;
    const std::vector<std::size_t> order = islandRanking(k);
    // With size as a second objective a tournament compares places in NSGA-II's order (its
    // crowded comparison), else fitness.
    std::vector<double> merit;
    if (m_config.structure.sizeObjective) {
      merit.resize(size);
      for (std::size_t place = 0; place < size; ++place) merit[order[place] - base] = -static_cast<double>(place);
    }
    const std::span<const double> fitness = merit.empty() ? std::span<const double>(m_fitness.data() + base, size) : std::span<const double>(merit);
    const auto parent = [&] { return m_evaluated[base + tournament(fitness, m_config.tournament, rng)]; };
    for (int e = 0; e < m_config.elites; ++e) {
      const std::size_t i = order[static_cast<std::size_t>(e) % order.size()];
      m_population.push_back(m_evaluated[i]);
      m_known.push_back(!m_config.reevaluateElites);
      m_next.push_back(m_fitness[i]);
    }
    for (int m = 0; m < m_config.mutants; ++m) {
      gnp::Individual child = parent();
      mutate(child, *m_library, m_config.mutationProbability, rng);
      vary(child, rng);
      offspring(std::move(child));
    }
    for (int c = 0; c < m_config.crossovers; c += 2) {
      gnp::Individual a = parent();
      gnp::Individual b = parent();
      crossover(a, b, *m_library, m_config.crossoverProbability, rng);
      vary(a, rng);
      vary(b, rng);
      offspring(std::move(a));
      if (c + 1 < m_config.crossovers) offspring(std::move(b));
    }
  }
}

}  // namespace gnplab::evolution
