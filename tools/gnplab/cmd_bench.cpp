/// gnplab bench [--out FILE.json]: the workload figures. The micro figures (fuzzy inference
/// against fuzzylite, single world steps) are Google Benchmark's: build/gnplab_bench.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "controllers/chase_controller.hpp"
#include "evolution/gnp_evaluator.hpp"
#include "sim/episode.hpp"
#include "sim/random.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/gnplab/evolution_run.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab::cli {

namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// The best of `repeats` timings of f (seconds): the least disturbed by the machine.
template <class F>
double bestOf(int repeats, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, secondsSince(t0));
  }
  return best;
}

/// The machine's limit for this kind of loop: a hand-written kinematic step (turn, move,
/// clamp to the pitch) with a trivial controller (turn half the angle to the ball, at most
/// 25°), no observation struct, no metrics, no virtual calls. Returns ns per step.
double referenceLoopNs(long steps) {
  double x = 110, y = 90, th = 1.0, sink = 0.0;
  const double bx = 30, by = 150, v = 1.0, halfPi = 1.5707963267948966;
  const double seconds = bestOf(5, [&] {
    for (long k = 0; k < steps; ++k) {
      const double angle = std::remainder(std::atan2(by - y, bx - x) - th, 2.0 * 3.141592653589793);
      th += std::clamp(0.5 * angle, -0.4363, 0.4363);
      x = std::clamp(x + v * std::cos(th), 3.75, 216.25);
      y = std::clamp(y + v * std::sin(th), 3.75, 176.25);
      if (x <= 3.75 || x >= 216.25) th = halfPi - th;  // keep it moving
      sink += x;
    }
  });
  volatile double keep = sink;  // the loop's result is used: the compiler keeps the loop
  (void)keep;
  return 1e9 * seconds / static_cast<double>(steps);
}

/// gnplab's own episode loop (World, observation, controller, metrics callback) with the chase
/// controller: ns per step on a backend.
double episodeLoopNs(const WorldConfig& config, long steps) {
  const std::unique_ptr<World> world = makeWorld(config);
  ChaseController concrete(ChaseConfig{0.5, 25.0, 1.0, config.field.wheelSeparationCm});
  Controller* chase = &concrete;  // called as every controller is: through the interface
  StartState start;
  start.ballPosition = {30, 150};
  Rng rng(1);
  long simulated = 0;
  const double seconds = bestOf(5, [&] {
    world->reset(start);
    chase->reset(1);
    simulated = runEpisode(*world, *chase, steps, RewardFunction{}, TerminationRule{}, BallPlacementRule{}, rng, [](const StepView&) {}).steps;
  });
  return 1e9 * seconds / static_cast<double>(simulated);
}

struct WorkloadFigure {
  Backend backend;
  int threads;
  int generations;
  double wallTimeS;
  long worldSteps;
  long hillClimbEvaluations;
  long hillClimbSkipped;
};

int bench(const std::optional<std::filesystem::path>& out, const std::string& scenarioPath, const std::vector<Backend>& backends, int generations) {
  Json j;
  j["format"] = "gnplab-bench";
  j["gnplab_version"] = kGnplabVersion;
  j["scenario"] = scenarioPath;
  const Scenario scenario = loadScenario(scenarioPath);
  if (!scenario.evolution) throw UsageError("bench: " + scenarioPath + " does not evolve");

  // 1. The inner loop against the machine's limit.
  const long steps = 2'000'000;
  const double reference = referenceLoopNs(steps);
  std::printf("inner loop (ns per world step, best of 5 x %ld steps)\n", steps);
  std::printf("  %-58s %8.1f\n", "reference: hand-written kinematic step, trivial controller", reference);
  Json loops = Json::array();
  loops.push_back({{"loop", "reference"}, {"ns_per_step", reference}});
  for (const Backend b : backends) {
    WorldConfig w = scenario.world;
    w.backend = b;
    const double ns = episodeLoopNs(w, b == Backend::Box2D ? steps / 50 : steps);
    std::printf("  %-58s %8.1f  (%.1fx the reference, %.2f M steps/s)\n", ("gnplab episode loop, chase controller, " + std::string(backendName(b))).c_str(),
                ns, ns / reference, 1e3 / ns);
    loops.push_back({{"loop", "chase"}, {"backend", backendName(b)}, {"ns_per_step", ns}, {"times_reference", ns / reference}});
  }

  // 2. Evaluation: the chapter 5 fitness of a random population, on 1 and 2 threads.
  const gnp::GnpConfig& prototype = *scenario.controller.gnp;
  Json evaluation = Json::array();
  std::printf("evaluation of %d random individuals (%zu environments), wall time\n", scenario.evolution->generation.populationSize(),
              scenario.task.environments.size());
  for (const Backend b : backends) {
    evolution::Problem problem{scenario.world, scenario.task, scenario.evolution->fitness};
    problem.world.backend = b;
    Rng rng(7);
    std::vector<gnp::Individual> population;
    for (int i = 0; i < scenario.evolution->generation.populationSize(); ++i) population.push_back(gnp::randomIndividual(*prototype.library, rng));
    double times[2] = {0, 0};
    long worldSteps = 0;
    for (int t = 1; t <= 2; ++t) {
      evolution::GnpEvaluator evaluator(problem, prototype, t);
      std::vector<double> fitness;
      std::vector<gnp::Individual> copy = population;
      times[t - 1] = bestOf(3, [&] { evaluator.evaluate(copy, fitness, 1, 1); });
      worldSteps = evaluator.worldSteps() / 3;
    }
    const double perStepNs = 1e9 * times[0] / static_cast<double>(worldSteps);
    const double parallelRate = static_cast<double>(worldSteps) / times[1];
    std::printf("  %-10s 1 thread %.3f s, 2 threads %.3f s: speed-up %.2fx; %ld world steps, %.1f ns per step (%.1fx the reference), "
                "%.2f M world steps/s on 2 threads\n",
                std::string(backendName(b)).c_str(), times[0], times[1], times[0] / times[1], worldSteps, perStepNs, perStepNs / reference,
                1e-6 * parallelRate);
    evaluation.push_back({{"backend", backendName(b)}, {"one_thread_s", times[0]}, {"two_threads_s", times[1]}, {"speed_up", times[0] / times[1]},
                          {"world_steps", worldSteps}, {"ns_per_step", perStepNs}, {"times_reference", perStepNs / reference},
                          {"world_steps_per_second_two_threads", parallelRate}});
  }

  // 3. The thesis workload: generations of the chapter 5 experiment, as `gnplab run` evolves.
  std::printf("the thesis workload: %d generations of %s (thesis: 30 min for 100)\n", generations, scenario.name.c_str());
  Json workload = Json::array();
  for (const Backend b : backends) {
    for (int t = 1; t <= 2; ++t) {
      Scenario s = scenario;
      s.world.backend = b;
      s.evolution->generation.generations = generations;
      s.evolution->threads = t;
      const EvolutionResult r = runEvolution(s, RunRecording{.keepTraces = false, .traceFolder = {}}, {});
      long hc = 0, skipped = 0;
      for (const auto& g : r.generations) {
        hc += g.hillClimbEvaluations;
        skipped += g.hillClimbSkipped;
      }
      std::printf("  %-10s %d thread%s %7.2f s  (%.0fx faster than the thesis), %ld world steps, hill climbing: %ld candidates simulated, %ld skipped\n",
                  std::string(backendName(b)).c_str(), t, t > 1 ? "s" : " ", r.evolutionWallTimeS, 1800.0 * generations / 100.0 / r.evolutionWallTimeS,
                  r.worldSteps, hc, skipped);
      workload.push_back({{"backend", backendName(b)}, {"threads", t}, {"generations", generations}, {"wall_time_s", r.evolutionWallTimeS},
                          {"world_steps", r.worldSteps}, {"hill_climb_simulated", hc}, {"hill_climb_skipped", skipped},
                          {"best_fitness", r.generations.back().best}});
    }
  }
  j["inner_loop"] = std::move(loops);
  j["evaluation"] = std::move(evaluation);
  j["workload"] = std::move(workload);
  if (out) {
    writeFileAtomically(*out, j.dump(2) + "\n");
    std::cout << out->string() << '\n';
  }
  return kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& status) {
  struct Options {
    std::optional<std::filesystem::path> out;
    std::string scenario;  ///< "": the shipped ch5_gnp_fuzzy_rl.yaml
    std::string backend = "both";
    int generations = 100;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "speed figures: the inner loop against a hand-written one, parallel evaluation, the thesis workload");
  cmd->add_option("--out", o->out, "also write the figures as JSON (compare two runs)");
  cmd->add_option("--scenario", o->scenario, "the evolution measured (default: the shipped scenarios/ch5_gnp_fuzzy_rl.yaml, found from the executable)");
  cmd->add_option("--backend", o->backend, "backends (default both)")->check(CLI::IsMember({"kinematic", "box2d", "both"}));
  cmd->add_option("--generations", o->generations, "generations of the workload (default 100, as the thesis's 30 minutes)")
      ->check(CLI::Range(1, 100'000));
  cmd->footer(R"(Prints, and asserts nothing:
  inner loop    ns per world step of a minimal hand-written kinematic loop with a trivial
                controller (the machine's limit) and of gnplab's episode loop with the chase
                controller on each backend
  evaluation    the scenario's fitness of a random population on 1 and 2 threads: the parallel
                speed-up, and ns per world step of the whole evaluation
  workload      GENERATIONS generations of the scenario's evolution on 1 and 2 threads and each
                backend: wall time beside the thesis's 30 minutes per 100, world steps, and the
                hill-climbing candidates simulated and skipped (proven unchanged by a test)
Micro figures (fuzzy inference beside fuzzylite, RL updates, GNP transitions): build/gnplab_bench,
with --benchmark_out=FILE.json for JSON.)");
  cmd->callback([o, &status] {
    const std::vector<Backend> backends = o->backend == "both" ? std::vector<Backend>{Backend::Kinematic, Backend::Box2D}
                                                              : std::vector<Backend>{*parseBackend(o->backend)};
    if (o->scenario.empty()) o->scenario = shippedScenario("ch5_gnp_fuzzy_rl.yaml");  // from anywhere, not only the repository
    if (o->out) checkOutputPath(*o->out, {o->scenario});
    status = bench(o->out, o->scenario, backends, o->generations);
  });
}

}  // namespace gnplab::cli
