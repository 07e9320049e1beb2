/// gnplab bench [--out FILE.json] [--baseline OLD_GNPLAB]: the workload figures, and beside
/// them another build's (an older gnplab) measured in the same sitting. The micro figures (fuzzy
/// inference against fuzzylite, GNP traversal, single world steps) are Google Benchmark's:
/// build/gnplab_bench.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "tools/experiment/bench.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab::cli {

namespace {

using Json = nlohmann::ordered_json;

/// Run `program` with `args` (no shell) and wait for it; throws std::runtime_error unless it
/// ran and exited 0.
void runProgram(const std::string& program, const std::vector<std::string>& args) {
  std::vector<std::string> all{program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);  // its output follows ours in order
  pid_t pid = 0;
  if (const int e = posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), ::environ); e != 0) {
    throw std::runtime_error("bench: cannot run the baseline " + program + ": " + std::strerror(e));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("bench: lost the baseline " + program + ": " + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("bench: the baseline " + program + " failed (" +
                             (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : std::string("killed by a signal")) + ")");
  }
}

/// The baseline's figures beside ours: each figure both builds report, and how many times
/// faster this build is.
Json sideBySide(const Json& old, const Json& now) {
  Json rows = Json::array();
  std::printf("side by side: the baseline (measured first) and this build, in this sitting\n");
  std::printf("  %-52s %12s %12s %9s\n", "figure", "baseline", "this build", "speed-up");
  const auto row = [&](const std::string& figure, const char* unit, double a, double b) {
    std::printf("  %-52s %10.3f %s %10.3f %s %8.2fx\n", figure.c_str(), a, unit, b, unit, a / b);
    rows.push_back({{"figure", figure}, {"unit", unit}, {"baseline", a}, {"this_build", b}, {"speed_up", a / b}});
  };
  const auto find = [](const Json& figures, const char* section, const std::function<bool(const Json&)>& match) -> const Json* {
    if (!figures.contains(section)) return nullptr;
    for (const Json& e : figures.at(section)) {
      if (match(e)) return &e;
    }
    return nullptr;
  };
  for (const Json& e : now.at("inner_loop")) {
    const std::string backend = e.value("backend", "");
    const Json* o = find(old, "inner_loop",
                         [&](const Json& x) { return x.value("loop", "") == e.value("loop", "") && x.value("backend", "") == backend; });
    if (o) row("inner loop, " + e.value("loop", "") + (backend.empty() ? "" : ", " + backend), "ns", o->at("ns_per_step"), e.at("ns_per_step"));
  }
  for (const Json& e : now.at("evaluation")) {
    const std::string backend = e.at("backend");
    if (const Json* o = find(old, "evaluation", [&](const Json& x) { return x.value("backend", "") == backend; })) {
      row("evaluation, " + backend + ", 1 thread", "s ", o->at("one_thread_s"), e.at("one_thread_s"));
      row("evaluation, " + backend + ", 2 threads", "s ", o->at("two_threads_s"), e.at("two_threads_s"));
      std::printf("  %-52s %12.2f %12.2f\n", ("evaluation, " + backend + ", speed-up on 2 threads").c_str(), o->at("speed_up").get<double>(),
                  e.at("speed_up").get<double>());
    }
  }
  for (const Json& e : now.at("workload")) {
    const Json* o = find(old, "workload", [&](const Json& x) {
      return x.value("backend", "") == e.at("backend") && x.value("threads", 0) == e.at("threads") && x.value("generations", 0) == e.at("generations");
    });
    if (o) {
      row("workload, " + e.at("backend").get<std::string>() + ", " + std::to_string(e.at("threads").get<int>()) + " thread(s), " +
              std::to_string(e.at("generations").get<int>()) + " generations",
          "s ", o->at("wall_time_s"), e.at("wall_time_s"));
    }
  }
  return rows;
}

int bench(const std::optional<std::filesystem::path>& out, const std::string& scenarioPath, const std::vector<Backend>& backends, int generations,
          const std::string& baseline, const std::string& backendOption) {
  Json old;
  if (!baseline.empty()) {  // first, so that neither build runs on a machine the other warmed
    const std::filesystem::path figures = std::filesystem::temp_directory_path() / ("gnplab-bench-baseline-" + std::to_string(getpid()) + ".json");
    std::printf("baseline: %s\n", baseline.c_str());
    struct Removed {  // whatever happens, the temporary file goes
      std::filesystem::path path;
      ~Removed() {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);
      }
    } removed{figures};
    runProgram(baseline, {"bench", "--scenario", scenarioPath, "--backend", backendOption, "--generations", std::to_string(generations),
                          "--out", figures.string()});
    std::ifstream in(figures);
    try {
      old = Json::parse(in);
    } catch (const Json::exception& e) {
      throw std::runtime_error("bench: the baseline's figures " + figures.string() + " do not parse: " + e.what());
    }
    std::printf("this build\n");
  }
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
  Json evaluation = Json::array();
  std::printf("evaluation of %d random individuals (%zu environments), wall time\n", scenario.evolution->generation.populationSize(),
              scenario.task.environments.size());
  for (const Backend b : backends) {
    const EvaluationTiming timing = timeEvaluation(scenario, b);
    const double times[2] = {timing.oneThreadS, timing.twoThreadsS};
    const long worldSteps = timing.worldSteps;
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
      const WorkloadTiming r = timeWorkload(scenario, b, t, generations);
      std::printf("  %-10s %d thread%s %7.2f s  (%.0fx faster than the thesis), %ld world steps (%ld simulated, %ld evaluations "
                  "answered by the cache), hill climbing: %ld candidates evaluated, %ld skipped\n",
                  std::string(backendName(b)).c_str(), t, t > 1 ? "s" : " ", r.wallTimeS, 1800.0 * generations / 100.0 / r.wallTimeS,
                  r.worldSteps, r.simulatedSteps, r.cacheHits, r.hillClimbEvaluated, r.hillClimbSkipped);
      workload.push_back({{"backend", backendName(b)}, {"threads", t}, {"generations", generations}, {"wall_time_s", r.wallTimeS},
                          {"world_steps", r.worldSteps}, {"world_steps_simulated", r.simulatedSteps}, {"cache_hits", r.cacheHits},
                          {"hill_climb_evaluated", r.hillClimbEvaluated},
                          {"hill_climb_skipped", r.hillClimbSkipped}, {"best_fitness", r.bestFitness}});
    }
  }
  j["inner_loop"] = std::move(loops);
  j["evaluation"] = std::move(evaluation);
  j["workload"] = std::move(workload);
  if (!baseline.empty()) j["baseline"] = {{"program", baseline}, {"figures", old}, {"side_by_side", sideBySide(old, j)}};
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
    std::string baseline;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "speed figures: the inner loop against a hand-written one, parallel evaluation, the thesis workload");
  cmd->add_option("--out", o->out, "also write the figures as JSON (compare two runs)");
  cmd->add_option("--scenario", o->scenario, "the evolution measured (default: the shipped scenarios/ch5_gnp_fuzzy_rl.yaml, found from the executable)");
  cmd->add_option("--backend", o->backend, "backends (default both)")->check(CLI::IsMember({"kinematic", "box2d", "both"}));
  cmd->add_option("--generations", o->generations, "generations of the workload (default 100, as the thesis's 30 minutes)")
      ->check(CLI::Range(1, 100'000));
  cmd->add_option("--baseline", o->baseline, "another gnplab executable (an older build) to measure first, in the same sitting: both "
                                             "figures side by side")
      ->check(CLI::ExistingFile);
  cmd->footer(R"(Prints, and asserts nothing:
  inner loop    ns per world step of a minimal hand-written kinematic loop with a trivial
                controller (the machine's limit) and of gnplab's episode loop with the chase
                controller on each backend
  evaluation    the scenario's fitness of a random population on 1 and 2 threads: the parallel
                speed-up, and ns per world step of the whole evaluation
  workload      GENERATIONS generations of the scenario's evolution on 1 and 2 threads and each
                backend: wall time beside the thesis's 30 minutes per 100, world steps (and those
                simulated: the evaluation cache answers the rest), and the hill-climbing
                candidates evaluated and skipped (both exact, proven unchanged by tests)
  side by side  with --baseline OLD: OLD's bench with the same options first, then this build's,
                and each figure of both with the speed-up (the main job: --scenario
                scenarios/default.yaml --generations 200 --backend kinematic))
Micro figures (fuzzy inference beside fuzzylite, RL updates, GNP transitions): build/gnplab_bench,
with --benchmark_out=FILE.json for JSON.)");
  cmd->callback([o, &status] {
    const std::vector<Backend> backends = o->backend == "both" ? std::vector<Backend>{Backend::Kinematic, Backend::Box2D}
                                                              : std::vector<Backend>{*parseBackend(o->backend)};
    if (o->scenario.empty()) o->scenario = shippedScenario("ch5_gnp_fuzzy_rl.yaml");  // from anywhere, not only the repository
    if (o->out) checkOutputPath(*o->out, {o->scenario});
    status = bench(o->out, o->scenario, backends, o->generations, o->baseline, o->backend);
  });
}

}  // namespace gnplab::cli
