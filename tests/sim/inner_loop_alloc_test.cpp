// "The inner loop allocates nothing": an evaluation step — sense, act, step the world,
// reward, learn, record — allocates nothing. Global operator new is replaced in this test
// binary to count the allocations made on this thread while counting is switched on.
// (Box2D takes its memory through its own pooled allocator, not operator new, so this
// measures the kinematic backend: the inner loop of evolution.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "sim/episode.hpp"
#include "sim/metrics.hpp"
#include "sim/trace.hpp"
#include "evolution/gnp_evaluator.hpp"
#include "tools/scenario/scenario.hpp"

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace gnplab {

namespace {

long allocationsDuringEpisode(const std::string& scenarioFile, long steps) {
  Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/" + scenarioFile);
  s.world.backend = Backend::Kinematic;
  s.metrics.windowSteps = 50;
  const auto world = makeWorld(s.world);
  const auto controller = s.controller.make();
  world->reset(s.task.environments.front().start);
  controller->reset(s.seed);
  TraceRecorder trace(steps);
  MetricsAccumulator metrics(s.metrics, steps);
  g_allocations = 0;
  g_counting = true;
  runEpisode(*world, *controller, steps, s.task.reward, s.task.termination, [&](const StepView& v) {
    trace.record(v.state, v.command);
    metrics.add(v.after, v.state);
  });
  g_counting = false;
  return g_allocations;
}

}  // namespace

TEST(InnerLoop, ACountedAllocationIsSeen) {
  static int* volatile escaped = nullptr;  // a use the optimiser cannot remove
  g_allocations = 0;
  g_counting = true;
  escaped = new int(3);
  g_counting = false;
  delete escaped;
  EXPECT_EQ(g_allocations, 1);
}

TEST(InnerLoop, FuzzyPursuitStepsAllocateNothing) {
  EXPECT_EQ(allocationsDuringEpisode("fig3_6_fuzzy_pursuit.yaml", 3000), 0);
}

TEST(InnerLoop, LearningFuzzyRlStepsAllocateNothing) {
  EXPECT_EQ(allocationsDuringEpisode("sec3_3_fuzzy_rl.yaml", 3000), 0);
  EXPECT_EQ(allocationsDuringEpisode("sec3_3_rl_fuzzified_input.yaml", 3000), 0);
  EXPECT_EQ(allocationsDuringEpisode("ch4_fuzzy_rl_walls.yaml", 3000), 0) << "three inputs, 105 states";
}

TEST(InnerLoop, ChaseStepsAllocateNothing) { EXPECT_EQ(allocationsDuringEpisode("chase_baseline.yaml", 3000), 0); }

TEST(InnerLoop, GnpStepsAllocateNothing) {
  EXPECT_EQ(allocationsDuringEpisode("sec3_4_gnp.yaml", 3000), 0);
  EXPECT_EQ(allocationsDuringEpisode("sec3_4_gnp_rl.yaml", 3000), 0) << "with GNP-RL learning";
  EXPECT_EQ(allocationsDuringEpisode("sec3_4_fuzzy_gnp_rl.yaml", 3000), 0) << "with fuzzy judgments";
}

TEST(InnerLoop, AWholeEvaluationOfAnIndividualAllocatesNothing) {
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/sec3_4_gnp_rl_multi_start.yaml");
  evolution::GnpEvaluator evaluator({s.world, s.task, s.evolution->fitness}, *s.controller.gnp, 1);
  Rng rng(3);
  gnp::Individual a = gnp::randomIndividual(*s.controller.gnp->library, rng);
  gnp::Individual b = gnp::randomIndividual(*s.controller.gnp->library, rng);
  (void)evaluator.evaluateOne(a, 1, 1, 0);  // warm-up
  g_allocations = 0;
  g_counting = true;
  const double fitness = evaluator.evaluateOne(b, 1, 1, 1);  // another individual: 8 episodes, the learned values written back
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GT(fitness, 0.0);
}

TEST(InnerLoop, ChapterFiveEvaluationsAndHillClimbingCandidatesAllocateNothing) {
  // Trained Fuzzy-RL nodes, wall judgments and avoidance nodes; hill climbing's candidates
  // reuse their buffers from the first connection on.
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  evolution::GnpEvaluator evaluator({s.world, s.task, s.evolution->fitness}, *s.controller.gnp, 1);
  Rng rng(5);
  gnp::Individual a = gnp::randomIndividual(*s.controller.gnp->library, rng);
  std::vector<gnp::Individual> candidates(3, gnp::randomIndividual(*s.controller.gnp->library, rng));
  std::vector<double> fitness;
  std::vector<std::vector<std::uint8_t>> used;
  const std::vector<std::uint64_t> indices(candidates.size(), 0);
  (void)evaluator.evaluateOne(a, 1, 1, 0);
  evaluator.evaluateAlike(candidates, fitness, used, 1, 1, indices);  // warm-up: sizes the outputs
  g_allocations = 0;
  g_counting = true;
  (void)evaluator.evaluateOne(a, 1, 2, 0);
  evaluator.evaluateAlike(candidates, fitness, used, 1, 2, indices);
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
}

}  // namespace gnplab
