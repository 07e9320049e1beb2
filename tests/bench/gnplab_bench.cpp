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

/// Random observations over the ranges a robot sees: what a traversal judges, with no world.
std::vector<Observation> randomObservations() {
  std::vector<Observation> out(4096);
  Rng rng(5);
  for (Observation& o : out) {
    o.ballAngleDeg = rng.uniform(-180, 180);
    o.ballDistanceCm = rng.uniform(0, 250);
    o.nearestWall = static_cast<Wall>(rng.below(4));
    for (int w = 0; w < kWallCount; ++w) {
      o.wallAnglesDeg[static_cast<std::size_t>(w)] = rng.uniform(-180, 180);
      o.wallDistancesCm[static_cast<std::size_t>(w)] = rng.uniform(0, 90);
    }
    o.wallDistanceCm = o.wallDistance(o.nearestWall);
    o.wallAngleDeg = o.wallAngle(o.nearestWall);
    o.robotSpeed = rng.uniform(0, 2);
  }
  return out;
}

/// GNP traversal alone, like for like with other GNP libraries: random networks of a start node,
/// `judgments` crisp judgment nodes (over four inputs, 3 to 5 branches) and `processing`
/// one-step processing nodes (turns and speeds), the judgment limit 8 per step, fed random
/// observations. ns per node transition, over 256 random individuals.
std::shared_ptr<const gnp::NodeLibrary> traversalLibrary(int judgments, int processing) {
  using namespace gnp;
  const std::vector<JudgmentFunction> j{{"ball_angle", ObservationSource::BallAngle, {-45, -10, 10, 45}, std::nullopt, {"1", "2", "3", "4", "5"}, std::nullopt},
                                        {"ball_distance", ObservationSource::BallDistance, {20, 50}, std::nullopt, {"1", "2", "3"}, std::nullopt},
                                        {"wall_distance", ObservationSource::WallDistance, {10, 30}, std::nullopt, {"1", "2", "3"}, std::nullopt},
                                        {"wall_angle", ObservationSource::WallAngle, {-90, 0, 90}, std::nullopt, {"1", "2", "3", "4"}, std::nullopt}};
  std::vector<ProcessingFunction> p;
  for (const double turn : {-25.0, -10.0, -5.0, 5.0, 10.0, 25.0}) p.push_back({"turn", gnp::ActionKind::Turn, turn, 0, {}, {}, 1});
  for (const double speed : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) p.push_back({"speed", gnp::ActionKind::SetSpeed, 0, speed, {}, {}, 1});
  std::vector<int> jCounts(j.size(), 0), pCounts(p.size(), 0);
  for (int k = 0; k < judgments; ++k) ++jCounts[static_cast<std::size_t>(k) % j.size()];
  for (int k = 0; k < processing; ++k) ++pCounts[static_cast<std::size_t>(k) % p.size()];
  return std::make_shared<const NodeLibrary>(j, jCounts, p, pCounts, 1,
                                             TimeConfig{TimeModel::ExecutionTime, 1, 3, 8, 8, JudgmentCycle::RepeatCommand});
}

void traverse(benchmark::State& state, const std::shared_ptr<const gnp::NodeLibrary>& library) {
  const std::vector<Observation> observations = randomObservations();
  Rng rng(3);
  std::vector<gnp::Individual> individuals;
  for (int i = 0; i < 256; ++i) individuals.push_back(gnp::randomIndividual(*library, rng));
  gnp::GnpController controller(gnp::GnpConfig{library, individuals.front(), {}, 6.8});
  constexpr std::size_t kSteps = 512;
  long transitions = 0, steps = 0;
  std::size_t next = 0;
  for (auto _ : state) {
    for (const gnp::Individual& individual : individuals) {
      controller.setIndividual(individual);
      controller.reset(1);
      for (std::size_t k = 0; k < kSteps; ++k) {
        benchmark::DoNotOptimize(controller.act(observations[next]));
        next = (next + 1) & (observations.size() - 1);
      }
      transitions += controller.transitions();
      steps += static_cast<long>(kSteps);
    }
  }
  state.SetItemsProcessed(transitions);
  state.counters["ns_per_transition"] = benchmark::Counter(1e-9 * static_cast<double>(transitions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["transitions_per_step"] = static_cast<double>(transitions) / static_cast<double>(steps);
}

void BM_GnpTraversal(benchmark::State& state) {
  traverse(state, traversalLibrary(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
}
BENCHMARK(BM_GnpTraversal)->ArgNames({"judgments", "processing"})->Args({4, 12})->Args({12, 4});

/// The same with the chapter 5 node list (avoid-wall, Fuzzy-RL and speed-table nodes): the
/// traversal and what its nodes compute.
void BM_GnpTraversalChapter5(benchmark::State& state) { traverse(state, ch5().controller.gnp->library); }
BENCHMARK(BM_GnpTraversalChapter5);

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
