// The evolution engine: genetic operators, tournament, the fitness function and its reward,
// and that a run is the same for 1 and 2 threads.
#include "evolution/gnp_evolution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "evolution/gnp_operators.hpp"
#include "tests/support/faulty_world.hpp"
#include "tests/support/gnp_support.hpp"

namespace gnplab::evolution {

namespace {

using test::pursuitLibrary;

Problem pursuitProblem() {
  Problem p;
  Environment e;
  e.name = "start";
  e.start.robotPosition = {110, 90};
  e.start.robotHeadingDeg = 90;
  e.start.robotSpeed = 1.0;
  e.start.ballPosition = {60, 150};
  e.steps = 200;
  p.task.environments = {e};
  p.task.reward.kind = RewardKind::GnpBallPursuit;
  p.task.termination.any = {{TerminationKind::BallReached, kReachDistanceCm}, {TerminationKind::TooFarFromBall, kTooFarFromBallCm}};
  return p;
}

/// A short run: two elites, tournaments of 4.
EvolutionConfig smallRun(int generations, int mutants, int crossovers) {
  EvolutionConfig config;
  config.generations = generations;
  config.elites = 2;
  config.mutants = mutants;
  config.crossovers = crossovers;
  config.tournament = 4;
  return config;
}

}  // namespace

TEST(GnpOperators, MutationAndCrossoverChangeWhatTheProbabilitiesSay) {
  const auto lib = pursuitLibrary(2);
  Rng rng(5);
  const gnp::Individual a = gnp::randomIndividual(*lib, rng);
  gnp::Individual b = gnp::randomIndividual(*lib, rng);
  b.q.assign(b.q.size(), 1.0);
  gnp::Individual m = a;
  mutate(m, *lib, 0.0, rng);
  EXPECT_EQ(m, a);
  mutate(m, *lib, 1.0, rng);
  int changed = 0;
  for (std::size_t i = 0; i < m.connections.size(); ++i) {
    EXPECT_GE(m.connections[i], 1) << "never to the start node";
    changed += m.connections[i] != a.connections[i] ? 1 : 0;
  }
  // Each redraw keeps its old target with probability 1/24: about 96% change.
  EXPECT_GT(changed, static_cast<int>(m.connections.size() * 8 / 10));
  gnp::Individual x = a, y = b;
  crossover(x, y, *lib, 1.0, rng);  // every node but the start swaps
  EXPECT_EQ(x.connections[0], a.connections[0]);
  EXPECT_EQ(std::vector<int>(x.connections.begin() + 2, x.connections.end()), std::vector<int>(b.connections.begin() + 2, b.connections.end()));
  EXPECT_EQ(x.q[2], 1.0) << "the sub-node values travel with the node";
  gnp::Individual u = a, v = b;
  crossover(u, v, *lib, 0.0, rng);
  EXPECT_EQ(u, a);
  EXPECT_EQ(v, b);
}

TEST(GnpOperators, TheTournamentPicksTheFittestEntrant) {
  const std::vector<double> fitness{1, 5, 3, 9, 2};
  Rng rng(1);
  int best = 0;
  for (int i = 0; i < 1000; ++i) best += tournament(fitness, 5, rng) == 3 ? 1 : 0;
  EXPECT_NEAR(best / 1000.0, 1.0 - std::pow(0.8, 5), 0.04) << "P(index 3 among 5 draws)";
  for (int i = 0; i < 100; ++i) EXPECT_LT(tournament(fitness, 1, rng), fitness.size());
}

TEST(Fitness, EachTermOfTheBallPursuitSpeedFitness) {
  FitnessConfig c;
  FitnessAccumulator f(c);
  Observation start;
  start.ballDistanceCm = 100;
  f.begin(start, 200);
  Observation o;
  o.ballDistanceCm = 60;   // desired speed 2.0
  o.robotSpeed = 2.0;
  f.add(o);                // at the right speed
  o.robotSpeed = 1.0;
  f.add(o);                // not
  EXPECT_DOUBLE_EQ(f.fitness(), 1.0 + 40.0) << "one step at speed, 40 cm closer";
  o.ballDistanceCm = 5;    // reached at step 3: 197 steps left; desired speed 0.5
  o.robotSpeed = 0.5;
  f.add(o);
  EXPECT_DOUBLE_EQ(f.fitness(), 2.0 + 95.0 + 197.0);
  c.stepsLeftWeight = 0.0;
  c.closerCmWeight = 2.0;
  FitnessAccumulator g(c);
  g.begin(start, 200);
  g.add(o);
  EXPECT_DOUBLE_EQ(g.fitness(), 1.0 + 190.0);
}

TEST(Reward, PseudoCode8RewardsAShrinkingAngleAndReachingTheBall) {
  Observation before, after;
  before.ballDistanceCm = after.ballDistanceCm = 50;
  before.ballAngleDeg = -40;
  after.ballAngleDeg = -10;
  EXPECT_DOUBLE_EQ(gnpBallPursuitReward(before, after), 30.0 * (1 - 10.0 / 40.0));
  after.ballAngleDeg = 20;  // across the heading, |angle| still shrank
  EXPECT_DOUBLE_EQ(gnpBallPursuitReward(before, after), 30.0 * (1 - 20.0 / 40.0));
  after.ballAngleDeg = -50;
  EXPECT_DOUBLE_EQ(gnpBallPursuitReward(before, after), 0.0);
  after.ballDistanceCm = 5;
  EXPECT_DOUBLE_EQ(gnpBallPursuitReward(before, after), kReachBonus);
}

TEST(GnpEvolution, ARunIsTheSameOnOneAndTwoThreadsAndImproves) {
  const auto lib = pursuitLibrary(2);
  const EvolutionConfig config = smallRun(8, 14, 8);
  const auto run = [&](int threads) {
    gnp::GnpConfig prototype{lib, {}, {}, 6.8};
    GnpEvaluator evaluator(pursuitProblem(), prototype, threads);
    GnpEvolution evolution(config, lib, evaluator, 42);
    std::vector<GenerationStats> history;
    while (!evolution.done()) history.push_back(evolution.runGeneration());
    return std::make_pair(history, evolution.population());
  };
  const auto [one, popOne] = run(1);
  const auto [two, popTwo] = run(2);
  ASSERT_EQ(one.size(), 8u);
  for (std::size_t g = 0; g < one.size(); ++g) {
    EXPECT_EQ(one[g].best, two[g].best) << g;
    EXPECT_EQ(one[g].mean, two[g].mean) << g;
    EXPECT_EQ(one[g].worst, two[g].worst) << g;
  }
  EXPECT_EQ(popOne, popTwo) << "connections and learned values alike";
  EXPECT_GT(one.back().mean, one.front().mean) << "selection raises the mean";
}

// Islands: bred apart, the same on 1 and 2 threads, and a migration copies an island's fittest
// into the next island of the ring (the best of the whole population is then in two islands).
TEST(GnpEvolution, IslandsExchangeTheirFittestAlongTheRing) {
  const auto lib = pursuitLibrary(2);
  EvolutionConfig config = smallRun(4, 6, 4);
  config.islands = {.count = 4, .migrationEvery = 2, .migrants = 2};
  const auto size = static_cast<std::size_t>(config.islandSize());
  const auto run = [&](int threads, int generations) {
    gnp::GnpConfig prototype{lib, {}, {}, 6.8};
    GnpEvaluator evaluator(pursuitProblem(), prototype, threads);
    GnpEvolution evolution(config, lib, evaluator, 42);
    for (int g = 0; g < generations; ++g) evolution.runGeneration();
    return std::make_pair(evolution.population(), evolution.fitness());
  };
  const auto [population, fitness] = run(1, 2);  // generation 2 ends with a migration
  ASSERT_EQ(population.size(), 4 * size);
  EXPECT_EQ(population, run(2, 2).first);
  const auto best = static_cast<std::size_t>(std::max_element(fitness.begin(), fitness.end()) - fitness.begin());
  std::set<std::size_t> islandsHoldingIt;
  for (std::size_t i = 0; i < population.size(); ++i) {
    if (population[i] == population[best] && fitness[i] == fitness[best]) islandsHoldingIt.insert(i / size);
  }
  ASSERT_GE(islandsHoldingIt.size(), 2u) << "the fittest, in its island and copied into the next";
  const std::size_t first = *islandsHoldingIt.begin(), last = *islandsHoldingIt.rbegin();
  EXPECT_TRUE(islandsHoldingIt.contains((first + 1) % 4) || islandsHoldingIt.contains((last + 1) % 4)) << "neighbours on the ring";
  // No migration after generation 1: every island's own offspring.
  EvolutionConfig apart = config;
  apart.islands.migrationEvery = 0;
  EXPECT_FALSE(apart.migrates(2));
  EXPECT_TRUE(config.migrates(2));
  EXPECT_FALSE(config.migrates(3));
}

// An individual whose episode breaks the physics guard is skipped with the worst fitness, said
// with its generation, index, environment and step, and the run goes on; which ones are
// skipped does not depend on the thread count.
TEST(GnpEvolution, IndividualsThatBreakThePhysicsAreSkippedWithTheWorstFitness) {
  const auto lib = pursuitLibrary(2);
  const EvolutionConfig config = smallRun(3, 24, 14);
  const auto tunnelling = [](const WorldConfig& c) -> std::unique_ptr<World> {
    return std::make_unique<test::TunnellingWorld>(makeWorld(c), 130.0);  // the ball is at y = 150
  };
  const auto run = [&](int threads) {
    gnp::GnpConfig prototype{lib, {}, {}, 6.8};
    GnpEvaluator evaluator(pursuitProblem(), prototype, threads, tunnelling);
    GnpEvolution evolution(config, lib, evaluator, 42);
    std::vector<GenerationStats> history;
    std::vector<std::vector<double>> fitness;
    while (!evolution.done()) {
      history.push_back(evolution.runGeneration());
      fitness.push_back(evolution.fitness());
    }
    return std::make_tuple(history, fitness, evaluator.faults());
  };
  const auto [stats, fitness, faults] = run(2);
  const auto [stats1, fitness1, faults1] = run(1);
  long skipped = 0;
  for (std::size_t g = 0; g < stats.size(); ++g) {
    const long here = std::count(fitness[g].begin(), fitness[g].end(), kSkippedFitness);
    EXPECT_GT(here, 0) << "generation " << g + 1 << ": some individuals reach the ball's side";
    EXPECT_LT(here, config.populationSize()) << "generation " << g + 1;
    EXPECT_EQ(stats[g].skipped, here);
    EXPECT_TRUE(std::isfinite(stats[g].worst) && std::isfinite(stats[g].mean)) << "the figures are of the others";
    EXPECT_GT(stats[g].worst, kSkippedFitness);
    skipped += here;
    EXPECT_EQ(fitness[g], fitness1[g]) << "generation " << g + 1;
  }
  ASSERT_EQ(static_cast<long>(faults.size()), skipped);
  for (std::size_t i = 0; i < faults.size(); ++i) {
    EXPECT_EQ(faults[i].generation, faults1[i].generation);
    EXPECT_EQ(faults[i].index, faults1[i].index);
    EXPECT_EQ(faults[i].message, faults1[i].message);
    EXPECT_EQ(fitness[faults[i].generation - 1][faults[i].index], kSkippedFitness);
    EXPECT_EQ(faults[i].message.rfind("environment 'start': physics fault at step ", 0), 0u) << faults[i].message;
    EXPECT_NE(faults[i].message.find(", 182.5) is outside the 220 x 180 cm pitch; state: robot at ("), std::string::npos)
        << faults[i].message;
  }
}

}  // namespace gnplab::evolution
