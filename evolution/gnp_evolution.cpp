#include "evolution/gnp_evolution.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "evolution/gnp_operators.hpp"
#include "evolution/hill_climbing.hpp"

namespace gnplab::evolution {

namespace {

constexpr std::uint64_t kInitialStream = 0x1417;  ///< seed path tags: the random first population
constexpr std::uint64_t kBreedStream = 0xb7ee;    ///< and each generation's breeding
constexpr std::uint64_t kHillClimbStream = 0x4111c11b;  ///< hill climbing's episode seeds

}  // namespace

GnpEvolution::GnpEvolution(EvolutionConfig config, std::shared_ptr<const gnp::NodeLibrary> library, GnpEvaluator& evaluator,
                           std::uint64_t seed)
    : m_config(config), m_library(std::move(library)), m_evaluator(evaluator), m_seed(seed) {
  if (config.populationSize() < 1 || config.elites < 0 || config.mutants < 0 || config.crossovers < 0) {
    throw std::invalid_argument("the population needs at least one individual");
  }
  if (config.tournament < 1) throw std::invalid_argument("a tournament needs at least one entrant");
  Rng rng(deriveSeed(seed, {kInitialStream}));
  for (int i = 0; i < config.populationSize(); ++i) m_population.push_back(gnp::randomIndividual(*m_library, rng));
}

std::vector<std::size_t> GnpEvolution::ranking() const {
  std::vector<std::size_t> order(m_fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m_fitness[a] > m_fitness[b]; });
  return order;
}

GenerationStats GnpEvolution::runGeneration() {
  const auto t0 = std::chrono::steady_clock::now();
  ++m_generation;
  const std::size_t faultsBefore = m_evaluator.faults().size();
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
    const std::vector<std::size_t> order = hillClimbTargets(ranking(), m_fitness, m_config.hillClimbElites, m_config.hillClimbDistinct);
    for (std::size_t r = 0; r < order.size(); ++r) {
      HillClimbResult climbed = hillClimb(m_evaluated[order[r]], *m_library, m_evaluator, deriveSeed(m_seed, {kHillClimbStream}),
                                          static_cast<std::uint64_t>(m_generation), r, m_config.hillClimbSkipUnused);
      m_evaluated[order[r]] = std::move(climbed.individual);
      m_fitness[order[r]] = climbed.fitness;
      stats.hillClimbEvaluations += climbed.evaluations;
      stats.hillClimbSkipped += climbed.skippedEvaluations;
    }
  }
  const std::vector<std::size_t> order = ranking();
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

void GnpEvolution::breed() {
  Rng rng(deriveSeed(m_seed, {kBreedStream, static_cast<std::uint64_t>(m_generation)}));
  const std::vector<std::size_t> order = ranking();
  m_population.clear();
  const auto offspring = [&](gnp::Individual child) {
    if (!m_config.inheritValues) std::fill(child.q.begin(), child.q.end(), 0.0);
    m_population.push_back(std::move(child));
    m_known.push_back(false);
    m_next.push_back(0.0);
  };
  m_known.clear();
  m_next.clear();
  for (int e = 0; e < m_config.elites; ++e) {
    const std::size_t i = order[static_cast<std::size_t>(e) % order.size()];
    m_population.push_back(m_evaluated[i]);
    m_known.push_back(!m_config.reevaluateElites);
    m_next.push_back(m_fitness[i]);
  }
  for (int m = 0; m < m_config.mutants; ++m) {
    gnp::Individual child = m_evaluated[tournament(m_fitness, m_config.tournament, rng)];
    mutate(child, *m_library, m_config.mutationProbability, rng);
    offspring(std::move(child));
  }
  for (int c = 0; c < m_config.crossovers; c += 2) {
    gnp::Individual a = m_evaluated[tournament(m_fitness, m_config.tournament, rng)];
    gnp::Individual b = m_evaluated[tournament(m_fitness, m_config.tournament, rng)];
    crossover(a, b, *m_library, m_config.crossoverProbability, rng);
    offspring(std::move(a));
    if (c + 1 < m_config.crossovers) offspring(std::move(b));
  }
}

}  // namespace gnplab::evolution
