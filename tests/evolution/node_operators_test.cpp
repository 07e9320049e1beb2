// The thesis's future work: the node list evolves. The operators keep every individual valid
// (sizes within bounds, every connection to one of its nodes, a processing node left, a deleted
// node's incoming connections redirected to where it led), attributes stay within their
// bounds, NSGA-II's order ranks fronts then crowding, and such an evolution is the same on 1
// and 2 threads and resumes from its state to the uninterrupted result.
#include "evolution/node_operators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <tuple>

#include "evolution/gnp_evolution.hpp"
#include "evolution/pareto.hpp"
#include "tests/support/gnp_support.hpp"

namespace gnplab::evolution {

namespace {

using gnp::Individual;
using gnp::NodeKind;
using test::pursuitLibrary;

void expectValid(const Individual& ind, const gnp::NodeLibrary& run, int minNodes, int maxNodes) {
  ASSERT_NO_THROW(gnp::checkIndividual(ind, run));  // every connection to one of its nodes, never the start node
  const gnp::NodeLibrary& own = gnp::nodesOf(ind, run);
  EXPECT_GE(own.size(), minNodes);
  EXPECT_LE(own.size(), maxNodes);
  EXPECT_TRUE(std::any_of(own.nodes().begin(), own.nodes().end(), [](const gnp::NodeGene& g) { return g.kind == NodeKind::Processing; }));
}

Problem pursuitProblem() {
  Problem p;
  Environment e;
  e.name = "start";
  e.start.robotPosition = {110, 90};
  e.start.robotHeadingDeg = 90;
  e.start.robotSpeed = 1.0;
  e.start.ballPosition = {60, 150};
  e.steps = 150;
  p.task.environments = {e};
  p.task.termination.any = {{TerminationKind::BallReached, kReachDistanceCm}};
  return p;
}

}  // namespace

TEST(NodeOperators, EveryOperatorLeavesAValidIndividualWithinTheSizeBounds) {
  const auto lib = pursuitLibrary(1);
  StructureConfig config;
  config.attributeProbability = 0.3;
  config.functionProbability = 0.2;
  Rng rng(3);
  std::vector<Individual> pool{gnp::randomSizedIndividual(*lib, 3, rng), gnp::randomSizedIndividual(*lib, 10, rng)};
  long added = 0, deleted = 0;
  for (int k = 0; k < 3000; ++k) {
    Individual& ind = pool[static_cast<std::size_t>(k) % pool.size()];
    switch (rng.below(4)) {
      case 0: added += addNode(ind, *lib, 12, rng); break;
      case 1: deleted += deleteNode(ind, *lib, 3, rng); break;
      case 2: mutateAttributes(ind, *lib, config, rng); break;
      default: crossoverNodes(pool[0], pool[1], *lib, 0.5, rng);
    }
    for (const Individual& i : pool) expectValid(i, *lib, 2, 12);
    if (HasFailure()) return;
  }
  EXPECT_GT(added, 100);
  EXPECT_GT(deleted, 100);
  // At the bounds the operators refuse.
  Individual full = gnp::randomSizedIndividual(*lib, 12, rng);
  EXPECT_FALSE(addNode(full, *lib, 12, rng));
  Individual small = gnp::randomSizedIndividual(*lib, 3, rng);
  EXPECT_FALSE(deleteNode(small, *lib, 3, rng));
}

TEST(NodeOperators, ADeletedNodesIncomingConnectionsLeadWhereItLed) {
  const auto lib = pursuitLibrary(1);
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    const Individual before = gnp::randomSizedIndividual(*lib, 8, rng);
    Individual after = before;
    Rng pick = rng;  // deleteNode's first draw is the node it deletes
    const int d = 1 + static_cast<int>(pick.below(7));
    const gnp::NodeLibrary& old = *before.nodes;
    const bool onlyProcessing = old.nodes()[static_cast<std::size_t>(d)].kind == NodeKind::Processing &&
                                std::count_if(old.nodes().begin(), old.nodes().end(), [](const gnp::NodeGene& g) { return g.kind == NodeKind::Processing; }) == 1;
    ASSERT_EQ(deleteNode(after, *lib, 2, rng), !onlyProcessing);
    if (onlyProcessing) continue;
    ASSERT_EQ(after.nodes->size(), 7);
    const int onward = before.connections[static_cast<std::size_t>(old.connectionOffset(d, 0))];
    const auto renumbered = [&](int c) { return c > d ? c - 1 : c; };
    // Node by node (the deleted one left out), every connection is the old one renumbered, and
    // one that led into the deleted node now leads where it led.
    int n = 0;
    for (int o = 0; o < old.size(); ++o) {
      if (o == d) continue;
      const int first = old.connectionOffset(o, 0), count = old.branches(o, 0);
      for (int b = 0; b < count; ++b) {
        const int was = before.connections[static_cast<std::size_t>(first + b)];
        const int now = after.connections[static_cast<std::size_t>(after.nodes->connectionOffset(n, 0) + b)];
        if (was == d && onward != d) {
          EXPECT_EQ(now, renumbered(onward)) << "seed " << seed;
        } else if (was != d) {
          EXPECT_EQ(now, renumbered(was)) << "seed " << seed;
        }
        EXPECT_GE(now, 1);
        EXPECT_LT(now, 7);
      }
      EXPECT_EQ(after.nodes->nodes()[static_cast<std::size_t>(n)], old.nodes()[static_cast<std::size_t>(o)]);
      ++n;
    }
  }
}

TEST(NodeOperators, AttributesStayWithinTheirBoundsAndThresholdsAscending) {
  const auto lib = pursuitLibrary(1);
  StructureConfig config;
  config.attributeProbability = 1.0;
  config.bounds.maxExecutionSteps = 4;
  config.bounds.thresholdRange = 15;
  config.bounds.turnSd = 20;
  config.bounds.maxTurnDeg = 30;
  config.bounds.maxSpeed = 2.5;
  Rng rng(9);
  Individual ind = gnp::randomIndividual(*lib, rng);
  bool moved = false;
  for (int k = 0; k < 500; ++k) {
    mutateAttributes(ind, *lib, config, rng);
    for (const gnp::NodeGene& g : gnp::nodesOf(ind, *lib).nodes()) {
      EXPECT_GE(g.executionSteps, 1);
      EXPECT_LE(g.executionSteps, 4);
      if (g.kind == NodeKind::Judgment) {
        const auto& own = lib->judgments()[static_cast<std::size_t>(g.functions[0])].thresholds;
        for (std::size_t i = 0; i < g.values.size(); ++i) {
          EXPECT_LE(std::abs(g.values[i] - own[i]), 15.0);
          if (i > 0) {
            EXPECT_GT(g.values[i], g.values[i - 1]);
          }
          moved = moved || g.values[i] != own[i];
        }
      } else if (g.kind == NodeKind::Processing) {
        const auto kind = lib->processing()[static_cast<std::size_t>(g.functions[0])].kind;
        EXPECT_LE(std::abs(g.values[0]), kind == gnp::ActionKind::Turn ? 30.0 : 2.5);
      }
    }
  }
  EXPECT_TRUE(moved);
  // Hill climbing's steps: one attribute one step either way, the rest unchanged.
  const std::vector<Individual> steps = attributeSteps(ind, *lib, 1, config.bounds);
  EXPECT_FALSE(steps.empty());
  for (const Individual& s : steps) {
    EXPECT_EQ(s.connections, ind.connections);
    int changed = 0;
    const auto& before = gnp::nodesOf(ind, *lib).nodes();
    const auto& after = gnp::nodesOf(s, *lib).nodes();
    for (std::size_t n = 0; n < after.size(); ++n) changed += !(after[n] == before[n]);
    EXPECT_EQ(changed, 1);
  }
}

// An edit that changes nothing leaves the run's node list, and one that undoes itself gives it
// back: the evaluation cache, which knows only that list, answers for such individuals.
TEST(NodeOperators, AnIndividualKeepsOrGetsBackTheRunsListWhereNothingChanged) {
  const auto lib = pursuitLibrary(1);
  Rng rng(8);
  {  // one function of each kind: a function change finds no other
    using namespace gnp;
    JudgmentFunction angle{"angle", ObservationSource::BallAngle, {0}, std::nullopt, {"l", "r"}, std::nullopt};
    std::vector<ProcessingFunction> p{{"left", ActionKind::Turn, 10, 0, {}, {}, 1}};
    const auto single = std::make_shared<const NodeLibrary>(std::vector<JudgmentFunction>{angle}, std::vector<int>{2}, p, std::vector<int>{2}, 1,
                                                            TimeConfig{});
    StructureConfig functions;
    functions.functionProbability = 1.0;
    Individual ind = randomIndividual(*single, rng);
    mutateAttributes(ind, *single, functions, rng);
    EXPECT_EQ(ind.nodes, nullptr) << "no function changed: the run's list";
  }
  Individual a = gnp::randomIndividual(*lib, rng), b = gnp::randomIndividual(*lib, rng);
  a.nodes = lib->withNodes(lib->nodes());  // own lists equal to the run's
  b.nodes = lib->withNodes(lib->nodes());
  crossoverNodes(a, b, *lib, 1.0, rng);  // every node swapped, lists still the run's
  EXPECT_EQ(a.nodes, nullptr);
  EXPECT_EQ(b.nodes, nullptr);
}

TEST(NodeOperators, AFunctionChangeResizesTheBranches) {
  using namespace gnp;
  JudgmentFunction two{"two", ObservationSource::BallAngle, {0}, std::nullopt, {"l", "r"}, std::nullopt};
  JudgmentFunction five{"five", ObservationSource::BallAngle, {-45, -10, 10, 45}, std::nullopt, {"a", "b", "c", "d", "e"}, std::nullopt};
  std::vector<ProcessingFunction> p{{"left", ActionKind::Turn, 10, 0, {}, {}, 1}, {"right", ActionKind::Turn, -10, 0, {}, {}, 1}};
  const auto lib = std::make_shared<const NodeLibrary>(std::vector<JudgmentFunction>{two, five}, std::vector<int>{2, 0}, p,
                                                       std::vector<int>{1, 1}, 1, TimeConfig{});
  StructureConfig config;
  config.functionProbability = 1.0;
  Rng rng(4);
  Individual ind = randomIndividual(*lib, rng);
  mutateAttributes(ind, *lib, config, rng);  // every node changes its function
  EXPECT_EQ(ind.nodes->function(1, 0), 1u);
  EXPECT_EQ(ind.nodes->branches(1, 0), 5);
  EXPECT_EQ(ind.nodes->nodes()[1].values, five.thresholds);
  EXPECT_EQ(ind.connections.size(), 1u + 5 + 5 + 1 + 1);
  EXPECT_NO_THROW(checkIndividual(ind, *lib));
}

TEST(Pareto, FrontsFirstThenCrowdingThenIndex) {
  // (fitness, size): 0 (10, 5) and 1 (8, 3) and 3 (5, 2) are non-dominated; 2 (7, 4) is
  // dominated by 1 only; 4 (7, 4) equals 2; 5 (-inf, 2) is dominated by 3.
  const std::vector<double> fitness{10, 8, 7, 5, 7, -std::numeric_limits<double>::infinity()};
  const std::vector<int> sizes{5, 3, 4, 2, 4, 2};
  const ParetoOrder p = paretoOrder(fitness, sizes);
  EXPECT_EQ(p.front, (std::vector<int>{0, 0, 1, 0, 1, 1}));
  // Front 0: the extremes 0 and 3 (infinite crowding) before 1; front 1: its extremes first.
  ASSERT_EQ(p.order.size(), 6u);
  EXPECT_EQ(std::vector<std::size_t>(p.order.begin(), p.order.begin() + 3), (std::vector<std::size_t>{0, 3, 1}));
  EXPECT_EQ(std::set<std::size_t>(p.order.begin() + 3, p.order.end()), (std::set<std::size_t>{2, 4, 5}));
  EXPECT_TRUE(dominates(8, 3, 7, 4));
  EXPECT_FALSE(dominates(7, 4, 7, 4));
}

TEST(NodeEvolution, TheSameOnOneAndTwoThreadsAndResumedFromItsState) {
  const auto lib = pursuitLibrary(1);
  EvolutionConfig config;
  config.generations = 8;
  config.elites = 6;
  config.mutants = 8;
  config.crossovers = 8;
  config.tournament = 3;
  config.hillClimbEvery = 4;
  config.hillClimbElites = 1;
  config.structure.initialNodes = 4;
  config.structure.maxNodes = 15;
  config.structure.addProbability = 0.4;
  config.structure.deleteProbability = 0.2;
  config.structure.attributeProbability = 0.1;
  config.structure.functionProbability = 0.05;
  config.structure.sizeObjective = true;
  config.structure.hillClimbAttributes = true;
  const gnp::GnpConfig prototype{lib, {}, {}, 6.8};
  const auto run = [&](int threads, int stopAfter) {
    GnpEvaluator evaluator(pursuitProblem(), prototype, threads);
    evaluator.useCache(1 << 20);  // an individual with its own nodes is never the cache's
    GnpEvolution evolution(config, lib, evaluator, 17);
    std::vector<GenerationStats> history;
    while (!evolution.done()) {
      history.push_back(evolution.runGeneration());
      if (evolution.generation() == stopAfter) {  // a new evolution goes on from the state
        GnpEvaluator again(pursuitProblem(), prototype, 1);
        GnpEvolution resumed(config, lib, again, 17);
        resumed.restore(evolution.state());
        while (!resumed.done()) history.push_back(resumed.runGeneration());
        return std::make_tuple(history, resumed.population(), resumed.sizes());
      }
    }
    return std::make_tuple(history, evolution.population(), evolution.sizes());
  };
  const auto [one, popOne, sizesOne] = run(1, -1);
  const auto [two, popTwo, sizesTwo] = run(2, -1);
  const auto [resumed, popResumed, sizesResumed] = run(2, 3);
  ASSERT_EQ(one.size(), 8u);
  ASSERT_EQ(resumed.size(), 8u);
  for (std::size_t g = 0; g < one.size(); ++g) {
    EXPECT_EQ(one[g].best, two[g].best) << g;
    EXPECT_EQ(one[g].mean, two[g].mean) << g;
    EXPECT_EQ(one[g].best, resumed[g].best) << g;
    EXPECT_EQ(one[g].mean, resumed[g].mean) << g;
  }
  EXPECT_EQ(popOne, popTwo);
  EXPECT_EQ(popOne, popResumed);
  EXPECT_EQ(sizesOne, sizesResumed);
  EXPECT_TRUE(std::any_of(popOne.begin(), popOne.end(), [&](const Individual& i) { return gnp::nodesOf(i, *lib).size() > 4; }))
      << "nodes were added";
  for (const Individual& ind : popOne) expectValid(ind, *lib, 2, 15);
  EXPECT_GE(one.back().best, one.front().best);
}

}  // namespace gnplab::evolution
