// gnplab's speed figures (Google Benchmark): fuzzy inference against the fuzzylite oracle,
// and world steps of both backends with Algorithm 1 in the loop.
//   build/gnplab_bench                       all benchmarks
//   build/gnplab_bench --benchmark_filter=Fuzzy
#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <memory>

#include "controllers/fuzzy/fll_export.hpp"
#include "sim/episode.hpp"
#include "evolution/gnp_evaluator.hpp"
#include "sim/random.hpp"
#include "tools/experiment/step_env.hpp"
#include "tools/scenario/scenario.hpp"

namespace {

using namespace gnplab;

const Scenario& fig36() {
  static const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/fig3_6_fuzzy_pursuit.yaml");
  return s;
}

/// The steering system of Algorithm 1 (Table 3.1: 28 rules).
const FuzzySystem& fig36Steering() {
  static const std::unique_ptr<Controller> c = fig36().controller.make();
  return *c->fuzzySystems().front();
}

/// Inputs spread over the whole angle and distance ranges.
std::vector<std::array<double, 2>> inputs() {
  std::vector<std::array<double, 2>> x(4096);
  Rng rng(1);
  for (auto& v : x) v = {rng.uniform(-180, 180), rng.uniform(0, 300)};
  return x;
}

void BM_FuzzySteering28Rules(benchmark::State& state) {
  const FuzzySystem& s = fig36Steering();
  const auto x = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.evaluate(std::span<const double>(x[i & 4095].data(), 2)));
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel("evaluations/s = items_per_second");
}
BENCHMARK(BM_FuzzySteering28Rules);

void BM_FuzzyliteSteering28Rules(benchmark::State& state) {
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(toFll(fig36Steering())));
  fl::InputVariable* angle = engine->getInputVariable(0);
  fl::InputVariable* distance = engine->getInputVariable(1);
  fl::OutputVariable* out = engine->getOutputVariable(0);
  const auto x = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    angle->setValue(x[i & 4095][0]);
    distance->setValue(x[i & 4095][1]);
    engine->process();
    benchmark::DoNotOptimize(out->getValue());
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_FuzzyliteSteering28Rules);

void episodeSteps(benchmark::State& state, Backend backend) {
  Scenario s = fig36();
  s.world.backend = backend;
  const auto world = makeWorld(s.world);
  const std::unique_ptr<Controller> controller = s.controller.make();
  constexpr long kSteps = 1000;
  for (auto _ : state) {
    world->reset(s.task.environments.front().start);
    double sum = 0.0;
    runEpisode(*world, *controller, kSteps, [&](const StepView& v) { sum += v.after.ballDistanceCm; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kSteps);
  state.SetLabel("steps/s = items_per_second (sense, fuzzy act, step)");
}
void BM_KinematicSteps(benchmark::State& state) { episodeSteps(state, Backend::Kinematic); }
void BM_Box2DSteps(benchmark::State& state) { episodeSteps(state, Backend::Box2D); }
BENCHMARK(BM_KinematicSteps);
BENCHMARK(BM_Box2DSteps);

/// The world step alone: the robot circles and dribbles the ball, so contacts and wall
/// bounces are part of the measured cost.
void BM_KinematicWorldStep(benchmark::State& state) {
  Scenario s = fig36();
  KinematicWorld world(s.world.field, s.world.kinematic);
  StartState start;
  start.robotPosition = {30.0, 90.0};
  start.robotHeadingDeg = 180.0;
  start.ballPosition = {20.0, 90.0};
  constexpr long kSteps = 1000;
  for (auto _ : state) {
    world.reset(start);
    for (long t = 0; t < kSteps; ++t) world.step(WheelCommand{1.0, 1.2});
    benchmark::DoNotOptimize(world.state().ball.position.x());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kSteps);
  state.SetLabel("world steps/s = items_per_second");
}
BENCHMARK(BM_KinematicWorldStep);

/// Fuzzy-RL (2b, the 105-state chapter 4 table): one step of acting and learning (Sarsa(λ)
/// with sparse traces), in the episode loop on the kinematic backend.
void BM_FuzzyRlLearningSteps(benchmark::State& state) {
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml");
  const auto world = makeWorld(s.world);
  const std::unique_ptr<Controller> learner = s.controller.make();
  constexpr long kSteps = 1000;
  for (auto _ : state) {
    world->reset(s.task.environments.front().start);
    runEpisode(*world, *learner, kSteps, s.task.reward, [](const StepView&) {});
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kSteps);
  state.SetLabel("RL updates/s = items_per_second (sense, fuzzify, act, learn, step)");
}
BENCHMARK(BM_FuzzyRlLearningSteps);

/// The chapter 5 GNP: node transitions per second, and whole evaluations (its four training
/// environments of 200 steps, fitness summed) per second, of a random individual.
const Scenario& ch5() {
  static const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  return s;
}

void BM_GnpTransitions(benchmark::State& state) {
  const Scenario& s = ch5();
  gnp::GnpConfig config = *s.controller.gnp;
  Rng rng(3);
  config.individual = gnp::randomIndividual(*config.library, rng);
  gnp::GnpController controller(config);
  const auto world = makeWorld(s.world);
  constexpr long kSteps = 200;
  long transitions = 0;
  for (auto _ : state) {
    world->reset(s.task.environments.front().start);
    controller.reset(1);
    runEpisode(*world, controller, kSteps, [](const StepView&) {});
    transitions += controller.transitions();
  }
  state.SetItemsProcessed(transitions);
  state.SetLabel("node transitions/s = items_per_second");
}
BENCHMARK(BM_GnpTransitions);

void BM_GnpEvaluations(benchmark::State& state) {
  const Scenario& s = ch5();
  evolution::Problem problem{s.world, s.task, s.evolution->fitness};
  evolution::GnpEvaluator evaluator(problem, *s.controller.gnp, 1);
  Rng rng(3);
  gnp::Individual individual = gnp::randomIndividual(*s.controller.gnp->library, rng);
  std::uint64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(evaluator.evaluateOne(individual, 1, 1, k++));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel("evaluations/s = items_per_second (4 environments x 200 steps)");
}
BENCHMARK(BM_GnpEvaluations);

// The Python module's env step without Python: what python/benchmarks/bench_env.py subtracts to
// get the cost of the binding. The chapter 5 scenario's task (200-step episodes, wheel actions),
// one wheel pair throughout, a reset whenever an episode ends, the observation flattened as the
// module hands it out.
const Scenario& ch5(Backend backend) {
  static const Scenario kinematic = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  static const Scenario box2d = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml", {.backend = Backend::Box2D});
  return backend == Backend::Kinematic ? kinematic : box2d;
}

void stepEnvSteps(benchmark::State& state, Backend backend) {
  StepEnv env(ch5(backend), {});
  env.seed(1);
  env.reset();
  std::array<float, kObservationSize> obs{};
  for (auto _ : state) {
    const StepOutcome o = env.step({1.0, 1.2});
    flattenObservation(env.observation(), obs);
    if (o.terminated || o.truncated) env.reset();
    benchmark::DoNotOptimize(obs);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_StepEnvKinematic(benchmark::State& state) { stepEnvSteps(state, Backend::Kinematic); }
void BM_StepEnvBox2D(benchmark::State& state) { stepEnvSteps(state, Backend::Box2D); }
BENCHMARK(BM_StepEnvKinematic);
BENCHMARK(BM_StepEnvBox2D);

/// A batch of 64: time per env-step.
void BM_StepEnvBatch64Kinematic(benchmark::State& state) {
  constexpr std::size_t n = 64;
  StepEnvBatch batch(ch5(Backend::Kinematic), {}, n);
  std::vector<float> obs(n * kObservationSize);
  std::vector<double> rewards(n), actions(2 * n);
  std::unique_ptr<bool[]> terminated(new bool[n]), truncated(new bool[n]);
  for (std::size_t i = 0; i < n; ++i) actions[2 * i] = 1.0, actions[2 * i + 1] = 1.2;
  batch.reset({}, obs);
  for (auto _ : state) {
    batch.step(actions, obs, rewards, std::span(terminated.get(), n), std::span(truncated.get(), n));
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(n));
}
BENCHMARK(BM_StepEnvBatch64Kinematic);

}  // namespace

BENCHMARK_MAIN();
