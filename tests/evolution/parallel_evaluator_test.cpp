// The parallel evaluator on both backends: 2 threads give exactly the fitness and the learned
// values of 1 thread. Also the ThreadSanitizer build's workload (tools/check_sanitizers.sh):
// every thread runs its own world and controller; nothing else is shared but read.
#include <gtest/gtest.h>

#include "evolution/gnp_evaluator.hpp"
#include "sim/random.hpp"
#include "tests/support/gnp_support.hpp"

namespace gnplab::evolution {
namespace {


TEST(ParallelEvaluator, TwoThreadsGiveWhatOneGivesOnEitherBackend) {
  const auto lib = test::pursuitLibrary(2);
  for (const Backend backend : {Backend::Kinematic, Backend::Box2D}) {
    Problem problem;
    problem.world.backend = backend;
    for (int k = 0; k < 3; ++k) {
      Environment e;
      e.name = "start" + std::to_string(k);
      e.start.robotPosition = {60.0 + 40 * k, 90};
      e.start.ballPosition = {160.0 - 30 * k, 40.0 + 40 * k};
      e.steps = 150;
      problem.task.environments.push_back(e);
    }
    problem.task.reward.kind = RewardKind::GnpBallPursuit;  // GNP-RL learns: values are written back
    Rng rng(11);
    std::vector<gnp::Individual> population;
    for (int i = 0; i < 24; ++i) population.push_back(gnp::randomIndividual(*lib, rng));
    const auto evaluate = [&](int threads) {
      GnpEvaluator evaluator(problem, gnp::GnpConfig{lib, {}, {}, 6.8}, threads);
      std::vector<gnp::Individual> p = population;
      std::vector<double> fitness;
      evaluator.evaluate(p, fitness, 5, 1);
      evaluator.evaluate(p, fitness, 5, 2);  // a second generation starts from what the first learned
      return std::make_tuple(fitness, p, evaluator.worldSteps());
    };
    const auto [f1, p1, s1] = evaluate(1);
    const auto [f2, p2, s2] = evaluate(2);
    EXPECT_EQ(f1, f2) << backendName(backend);
    EXPECT_EQ(p1, p2) << backendName(backend);
    EXPECT_EQ(s1, s2) << backendName(backend);
    EXPECT_NE(p1, population) << backendName(backend) << ": the episodes learned";
  }
}

}  // namespace
}  // namespace gnplab::evolution
