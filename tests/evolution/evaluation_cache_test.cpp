// The evaluation cache (neutral offspring): the decision tree itself, and the evaluator and the
// evolution with it and without, which must agree exactly.
#include "evolution/evaluation_cache.hpp"

#include <gtest/gtest.h>

#include "evolution/gnp_evolution.hpp"
#include "evolution/gnp_operators.hpp"
#include "sim/random.hpp"
#include "tests/support/gnp_support.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::evolution {
namespace {

TEST(EvaluationCache, FindsWhatAgreesOnEverythingRead) {
  EvaluationCache cache(5, 1000);
  const std::vector<int> parent{1, 2, 3, 4, 1, 2};
  cache.insert(parent, std::vector<int>{0, 3, 1}, {42.0, 600});  // read connections 0, 3, 1 (in that order)
  std::vector<int> other = parent;
  other[2] = 4;  // never read
  other[5] = 1;
  std::vector<std::uint8_t> read;
  const CachedEvaluation* hit = cache.find(other, &read);
  ASSERT_NE(hit, nullptr);
  EXPECT_EQ(hit->fitness, 42.0);
  EXPECT_EQ(hit->worldSteps, 600);
  EXPECT_EQ(read, (std::vector<std::uint8_t>{1, 1, 0, 1, 0, 0}));
  for (const std::size_t c : {0u, 1u, 3u}) {
    std::vector<int> changed = parent;
    changed[c] = changed[c] == 4 ? 3 : 4;
    EXPECT_EQ(cache.find(changed), nullptr) << "connection " << c << " was read";
  }
}

TEST(EvaluationCache, BranchesWhereEvaluationsDiverge) {
  EvaluationCache cache(4, 1000);
  cache.insert(std::vector<int>{1, 1, 1}, std::vector<int>{0, 1}, {1.0, 10});
  cache.insert(std::vector<int>{2, 1, 3}, std::vector<int>{0, 2}, {2.0, 20});  // connection 0 = 2 leads elsewhere
  EXPECT_EQ(cache.find(std::vector<int>{1, 1, 3})->fitness, 1.0);
  EXPECT_EQ(cache.find(std::vector<int>{2, 3, 3})->fitness, 2.0);
  EXPECT_EQ(cache.find(std::vector<int>{3, 1, 3}), nullptr);
  cache.insert(std::vector<int>{1, 1, 2}, std::vector<int>{0, 1}, {1.0, 10});  // the same path again: kept once
  EXPECT_EQ(cache.vertices(), 5u);
}

TEST(EvaluationCache, RefusesAnEvaluationThatContradictsAStoredOne) {
  EvaluationCache cache(4, 1000);
  cache.insert(std::vector<int>{1, 1, 1}, std::vector<int>{0, 1}, {1.0, 10});
  EXPECT_THROW(cache.insert(std::vector<int>{1, 1, 1}, std::vector<int>{0, 2}, {1.0, 10}), std::logic_error) << "read another next";
  EXPECT_THROW(cache.insert(std::vector<int>{1, 1, 1}, std::vector<int>{0, 1}, {2.0, 10}), std::logic_error) << "another fitness";
  EXPECT_THROW(cache.insert(std::vector<int>{1, 1, 1}, std::vector<int>{0}, {1.0, 10}), std::logic_error) << "read less";
}

TEST(EvaluationCache, StartsAgainWhenFull) {
  EvaluationCache cache(4, 150);  // room for one evaluation of three reads (96 bytes), not two
  cache.insert(std::vector<int>{1, 1, 1}, std::vector<int>{0, 1, 2}, {1.0, 10});
  ASSERT_NE(cache.find(std::vector<int>{1, 1, 1}), nullptr);
  cache.insert(std::vector<int>{2, 2, 2}, std::vector<int>{0, 1, 2}, {2.0, 10});
  EXPECT_EQ(cache.restarts(), 1);
  EXPECT_EQ(cache.find(std::vector<int>{1, 1, 1}), nullptr);
  EXPECT_NE(cache.find(std::vector<int>{2, 2, 2}), nullptr);
  EXPECT_LE(cache.bytes(), 150u);
}

const Scenario& chapterFive() {
  static const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  return s;
}

Problem shortChapterFive(Backend backend) {
  const Scenario& s = chapterFive();
  Problem p{s.world, s.task, s.evolution->fitness};
  p.world.backend = backend;
  for (Environment& e : p.task.environments) e.steps = 60;
  return p;
}

TEST(EvaluationCacheInTheEvaluator, AnswersExactlyWhatSimulatingGives) {
  for (const Backend backend : {Backend::Kinematic, Backend::Box2D}) {
    const Problem problem = shortChapterFive(backend);
    const gnp::NodeLibrary& library = *chapterFive().controller.gnp->library;
    Rng rng(3);
    std::vector<gnp::Individual> parents;
    for (int i = 0; i < 12; ++i) parents.push_back(gnp::randomIndividual(library, rng));
    std::vector<gnp::Individual> offspring = parents;  // the parents, then mutants of them
    for (const gnp::Individual& p : parents) {
      for (int k = 0; k < 4; ++k) {
        offspring.push_back(p);
        mutate(offspring.back(), library, 0.1, rng);
      }
    }
    GnpEvaluator plain(problem, *chapterFive().controller.gnp, 2);
    GnpEvaluator cached(problem, *chapterFive().controller.gnp, 2);
    cached.useCache(1 << 22);
    std::vector<double> expected, fitness, ignored;
    std::vector<gnp::Individual> a = parents, b = parents;
    plain.evaluate(a, ignored, 1, 1);
    cached.evaluate(b, fitness, 1, 1);
    EXPECT_EQ(fitness, ignored);
    a = offspring;
    b = offspring;
    plain.evaluate(a, expected, 1, 2);  // other seeds: a deterministic evaluation does not depend on them
    cached.evaluate(b, fitness, 1, 2);
    EXPECT_EQ(fitness, expected) << backendName(backend);
    EXPECT_GE(cached.cacheHits(), 12) << backendName(backend) << ": at least the parents again";
    EXPECT_EQ(cached.worldSteps(), plain.worldSteps()) << "the cache's answers count their steps";
    EXPECT_LT(cached.simulatedSteps(), plain.simulatedSteps());
  }
}

TEST(EvaluationCacheInTheEvaluator, NeverKeepsAnEvaluationThatDrewRandomNumbers) {
  // GNP-RL's sub-node choice draws at every visit: each evaluation depends on its seeds.
  const auto library = test::pursuitLibrary(2);
  Problem problem;
  Environment e;
  e.start.ballPosition = {160, 40};
  e.steps = 100;
  problem.task.environments = {e};
  GnpEvaluator cached(problem, gnp::GnpConfig{library, {}, {}, 6.8}, 1);
  cached.useCache(1 << 22);
  Rng rng(5);
  std::vector<gnp::Individual> population;
  for (int i = 0; i < 6; ++i) population.push_back(gnp::randomIndividual(*library, rng));
  std::vector<double> fitness;
  for (int g = 1; g <= 3; ++g) cached.evaluate(population, fitness, 1, static_cast<std::uint64_t>(g));
  EXPECT_EQ(cached.cacheHits(), 0);
  ASSERT_NE(cached.cache(), nullptr);
  EXPECT_EQ(cached.cache()->vertices(), 1u) << "nothing stored";
}

TEST(EvaluationCacheInTheEvolution, EvolvesExactlyAsWithoutIt) {
  EvolutionConfig config = chapterFive().evolution->generation;
  config.generations = 6;
  config.elites = 2;
  config.mutants = 14;
  config.crossovers = 8;
  config.hillClimbEvery = 3;
  config.hillClimbElites = 2;
  const auto library = chapterFive().controller.gnp->library;
  const auto evolve = [&](bool cache, int threads) {
    GnpEvaluator evaluator(shortChapterFive(Backend::Kinematic), *chapterFive().controller.gnp, threads);
    if (cache) evaluator.useCache(1 << 22);
    GnpEvolution evolution(config, library, evaluator, 9);
    std::vector<GenerationStats> stats;
    while (!evolution.done()) stats.push_back(evolution.runGeneration());
    return std::make_tuple(stats, evolution.population(), evolution.fitness(), evaluator.worldSteps());
  };
  const auto [s0, p0, f0, w0] = evolve(false, 2);
  const auto [s1, p1, f1, w1] = evolve(true, 1);
  const auto [s2, p2, f2, w2] = evolve(true, 2);
  EXPECT_EQ(p0, p1);
  EXPECT_EQ(f0, f1);
  EXPECT_EQ(w0, w1);
  EXPECT_EQ(p1, p2);
  EXPECT_EQ(f1, f2);
  long hits = 0;
  for (std::size_t g = 0; g < s0.size(); ++g) {
    EXPECT_EQ(s0[g].best, s1[g].best);
    EXPECT_EQ(s0[g].mean, s1[g].mean);
    EXPECT_EQ(s0[g].hillClimbEvaluations, s1[g].hillClimbEvaluations);
    EXPECT_EQ(s0[g].hillClimbSkipped, s1[g].hillClimbSkipped);
    EXPECT_EQ(s0[g].cacheHits, 0);
    EXPECT_EQ(s1[g].cacheHits, s2[g].cacheHits) << "the hits do not depend on the thread count";
    hits += s1[g].cacheHits;
  }
  EXPECT_GT(hits, 50) << "neutral offspring and hill-climbing candidates alike";
}

}  // namespace
}  // namespace gnplab::evolution
