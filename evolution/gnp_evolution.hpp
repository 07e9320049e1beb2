#pragma once
/// The GNP generation (thesis §2.3, §3.4): the elites are kept, the rest of the next population are
/// mutants of tournament winners and crossover children of pairs of them; with islands
/// (IslandConfig), each island so, and migrants between them. Breeding draws from
/// (run seed, generation) only, in a fixed order, so a run is reproducible whatever the
/// thread count of its evaluator.
#include <array>
#include <memory>
#include <vector>

#include "evolution/gnp_evaluator.hpp"
#include "evolution/node_operators.hpp"
#include "sim/enum_names.hpp"

namespace gnplab::evolution {

/// Which generations hill-climb, with hill_climbing.every = k (thesis chapter 5).
enum class HillClimbSchedule {
  ThesisCode,  ///< Appendix B's code: generation 1 and every k-th (1, 5, 10, … with k = 5)
  ThesisText,  ///< §5.4's text: every k-th generation (10, 20, … with k = 10: the jump of Fig. 5.12 at 10)
  FromFirst,   ///< [ours]: 1, 1 + k, 1 + 2k, … (1, 6, 11, … with k = 5)
};
inline constexpr std::array<EnumName<HillClimbSchedule>, 3> kHillClimbScheduleNames{{{HillClimbSchedule::ThesisCode, "thesis_code"},
                                                                                     {HillClimbSchedule::ThesisText, "thesis_text"},
                                                                                     {HillClimbSchedule::FromFirst, "from_first"}}};

/// [ours] An island model: `count` populations of elites + mutants + crossovers each, bred apart,
/// every `migrationEvery` generations the `migrants` fittest of each island copied into the next
/// island of a ring in place of its least fit (synchronous: all chosen before any is placed). The
/// islands are logical: their number, not the ranks of an MPI job, decides the result.
enum class IslandTopology { Ring };
inline constexpr std::array<EnumName<IslandTopology>, 1> kIslandTopologyNames{{{IslandTopology::Ring, "ring"}}};

struct IslandConfig {
  int count = 1;           ///< 1: one population, as the thesis
  int migrationEvery = 10; ///< generations between migrations; 0: never
  int migrants = 1;        ///< individuals each island sends
  IslandTopology topology = IslandTopology::Ring;  ///< island k sends to island k + 1 (mod count)
};

struct EvolutionConfig {
  int generations = 100;
  int elites = 5;        ///< §3.4: 100 = 5 + 63 + 32 (per island)
  int mutants = 63;
  int crossovers = 32;
  int tournament = 6;
  double mutationProbability = 0.1;   ///< P_m, per connection
  double crossoverProbability = 0.1;  ///< P_c, per node
  /// Lamarckian GNP-RL [ours, Mabu 2007's choice]: offspring start from their parents' learned
  /// sub-node values; false resets them to 0 in every mutant and child (elites keep theirs).
  bool inheritValues = true;
  /// Elites are evaluated again each generation (GNP-RL's values change as they learn); false
  /// keeps their fitness (thesis chapter 5: a greedy trained node makes them deterministic).
  bool reevaluateElites = true;
  /// Hill climbing (thesis chapter 5, Pseudo code 14) on the fittest `hillClimbElites`, every
  /// `hillClimbEvery` generations as hillClimbSchedule places them; 0 = never.
  int hillClimbEvery = 0;
  HillClimbSchedule hillClimbSchedule = HillClimbSchedule::ThesisCode;
  int hillClimbElites = 3;
  /// [ours] climb the fittest of `hillClimbElites` different fitness values instead of the
  /// fittest `hillClimbElites` (which are often one elite and its clones): hillClimbTargets.
  bool hillClimbDistinct = false;
  bool hillClimbSkipUnused = true;  ///< skip candidates for connections never read (exact; see hill_climbing.hpp)
  IslandConfig islands;             ///< hill climbing climbs the fittest `hillClimbElites` of each island
  /// [ours] The thesis's future work (chapter 6): node count, attributes and functions evolve too.
  StructureConfig structure;

  int islandSize() const { return elites + mutants + crossovers; }
  /// Every individual of every island: island k holds [k·islandSize(), (k+1)·islandSize()).
  int populationSize() const { return islandSize() * islands.count; }
  /// Whether generation g (1-based) ends with a migration.
  bool migrates(int g) const { return islands.count > 1 && islands.migrationEvery > 0 && islands.migrants > 0 && g % islands.migrationEvery == 0; }
  /// Whether generation g (1-based) hill-climbs.
  bool hillClimbs(int g) const {
    if (hillClimbEvery <= 0) return false;
    switch (hillClimbSchedule) {
      case HillClimbSchedule::ThesisCode: return g == 1 || g % hillClimbEvery == 0;
      case HillClimbSchedule::ThesisText: return g % hillClimbEvery == 0;
      case HillClimbSchedule::FromFirst: return (g - 1) % hillClimbEvery == 0;
    }
    return false;
  }
};

/// One generation's fitness figures.
struct GenerationStats {
  int generation = 0;  ///< 1-based
  double best = 0.0, mean = 0.0, worst = 0.0;
  std::array<double, 3> top{};  ///< the three fittest (Figures 5.12, 5.13); NaN beyond the population
  bool hillClimbed = false;
  double bestBeforeHillClimbing = 0.0;  ///< the best as evaluated, before this generation's hill climbing
  long hillClimbEvaluations = 0;  ///< candidates simulated
  long hillClimbSkipped = 0;      ///< candidates not simulated (their connection was never read)
  /// Evaluations (individuals and hill-climbing candidates) the evaluator's cache answered
  /// without simulating: agreeing with an earlier one on everything it read (evaluation_cache.hpp).
  long cacheHits = 0;
  /// Evaluations the physics guard stopped this generation (individuals and hill-climbing
  /// candidates; GnpEvaluator::faults() says which and why). best, mean and worst are over
  /// the others: a skipped individual has kSkippedFitness and never wins a tournament.
  long skipped = 0;
  double wallTimeS = 0.0;  ///< of this generation
};

/// Everything a run needs to go on after generation `generation` as if it had never stopped:
/// breeding and evaluation draw from (seed, generation) only, so this and the scenario are all.
struct EvolutionState {
  int generation = 0;                       ///< generations done
  std::vector<gnp::Individual> population;  ///< bred from it, to be evaluated next
  std::vector<bool> known;                  ///< per individual: a kept elite whose fitness is known
  std::vector<double> knownFitness;         ///< those fitness values (others 0)
};

class GnpEvolution {
 public:
  /// Throws std::invalid_argument on an empty population or a tournament of size < 1.
  GnpEvolution(EvolutionConfig config, std::shared_ptr<const gnp::NodeLibrary> library, GnpEvaluator& evaluator,
               std::uint64_t seed);

  /// Evaluate the current population and, unless it was the last, breed the next.
  GenerationStats runGeneration();
  bool done() const { return m_generation >= m_config.generations; }
  int generation() const { return m_generation; }

  /// The population evaluated last and its fitness.
  const std::vector<gnp::Individual>& population() const { return m_evaluated; }
  const std::vector<double>& fitness() const { return m_fitness; }
  /// Indices of the evaluated population, best first: from the fittest down (ties: lower index
  /// first), or with size as a second objective in NSGA-II's order (pareto.hpp), copies of a
  /// point (the same fitness and size) after all distinct points: without that, clones of a
  /// kept elite filled the elites and the front from 3 nodes stalled (best fitness at
  /// generation 200, seeds 1–5: 3471, −4328, −4003, 2636, −2765 before; 6717, 5054, 5371, 4093, 4293 after).
  std::vector<std::size_t> ranking() const;
  /// ranking() without the copies: with size as an objective, each point (fitness, size) once.
  std::vector<std::size_t> distinctRanking() const;
  /// Per individual of the evaluated population: its size, the nodes reachable from its start
  /// node (it included). A node no path reaches can never run: it costs nothing, and may carry
  /// material that a later mutation connects (GNP's unused nodes).
  std::vector<int> sizes() const;

  /// The state to resume from; only between generations of an unfinished run (!done(), at
  /// least one generation run).
  EvolutionState state() const;
  /// Continue from `state` (of a run with the same configuration, library and seed); throws
  /// std::invalid_argument when it does not fit them. The evaluated population and fitness
  /// stay empty until the next generation runs.
  void restore(EvolutionState state);

 private:
  /// Island k's indices into the evaluated population, best first (as ranking()).
  std::vector<std::size_t> islandRanking(int island) const;
  /// Island k's indices, fittest first (ties: lower index first), whatever the objectives.
  std::vector<std::size_t> islandFittest(int island) const;
  /// first … first + count − 1 ranked as ranking() does; `distinctPoints`, if given, is set to
  /// how many come before the copies.
  std::vector<std::size_t> rank(std::size_t first, std::size_t count, std::size_t* distinctPoints) const;
  /// The node operators on one bred individual.
  void vary(gnp::Individual& child, Rng& rng) const;
  /// The ring's migration after generation m_generation.
  void migrate();
  void breed();

  EvolutionConfig m_config;
  std::shared_ptr<const gnp::NodeLibrary> m_library;
  GnpEvaluator& m_evaluator;
  std::uint64_t m_seed;
  int m_generation = 0;
  std::vector<gnp::Individual> m_population;  ///< to be evaluated next
  std::vector<bool> m_known;                   ///< per m_population: its fitness is known (a kept elite)
  std::vector<double> m_next;                  ///< those known fitness values
  std::vector<gnp::Individual> m_evaluated;
  std::vector<double> m_fitness;
};

}  // namespace gnplab::evolution
