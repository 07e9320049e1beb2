#include "evolution/gnp_evaluator.hpp"

#include <exception>

#include "evolution/batch.hpp"
#include "sim/random.hpp"
#include "sim/sensors.hpp"

namespace gnplab::evolution {

GnpEvaluator::GnpEvaluator(Problem problem, const gnp::GnpConfig& prototype, int threads, const WorldMaker& worldMaker)
    : m_problem(std::move(problem)) {
  Rng rng(0);
  gnp::GnpConfig config = prototype;
  config.individual = gnp::randomIndividual(*prototype.library, rng);
  // Each thread builds the workspace it steps, so that its world and controller come from that
  // thread's own allocator arena (libgomp keeps thread t of a team on one pool thread, so the later
  // batches step it there too; results never depend on it): built one after the other by one thread, the two workspaces of a
  // 2-thread run shared cache lines that both threads write every step, and the main job took 34 s
  // instead of 27 s (docs/results.md, Python).
  const auto n = static_cast<std::size_t>(resolveThreads(threads));
  const auto build = [&] {
    auto w = std::make_unique<Workspace>(Workspace{worldMaker(m_problem.world), gnp::GnpController(config), 0});
    w->controller.recordConnectionUse(true);  // a flag per transition: free
    return w;
  };
  m_workspaces.resize(n);
  std::vector<std::exception_ptr> errors(n);  // an exception must not leave the parallel region
#pragma omp parallel num_threads(static_cast<int>(n))
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    try {
      m_workspaces[t] = build();
    } catch (...) {
      errors[t] = std::current_exception();
    }
  }
  for (std::size_t t = 0; t < n; ++t) {
    if (errors[t]) std::rethrow_exception(errors[t]);
    if (!m_workspaces[t]) m_workspaces[t] = build();  // OpenMP gave fewer threads than asked
  }
}

double GnpEvaluator::run(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation,
                         std::uint64_t index) {
  w.controller.setIndividual(individual);
  FitnessAccumulator fitness(m_problem.fitness);
  double total = 0.0;
  std::uint64_t e = 0;
  for (const Environment& env : m_problem.task.environments) {
    w.world->reset(env.start);
    const std::uint64_t seed = deriveSeed(runSeed, {generation, index, e++});
    w.controller.reset(seed);
    Rng placement = ballPlacementRng(seed);
    fitness.begin(observe(w.world->state(), w.world->field()), env.steps);
    EpisodeEnd end;
    try {
      end = runEpisode(*w.world, w.controller, env.steps, m_problem.task.reward, m_problem.task.termination,
                       m_problem.task.ballPlacement.forEpisode(false), placement,
                       [&](const StepView& v) { fitness.add(v.after, w.controller.avoidanceActed(), w.controller.stepPassed()); });
    } catch (const PhysicsFault& fault) {
      w.steps += fault.step();
      throw PhysicsFault(fault.step(), "environment '" + env.name + "': " + fault.what());
    }
    w.steps += end.steps;
    total += fitness.fitness();
  }
  const gnp::Individual& learned = w.controller.individual();
  individual.q.assign(learned.q.begin(), learned.q.end());
  return total;
}

double GnpEvaluator::guardedRun(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation,
                                std::uint64_t index, std::size_t job) {
  try {
    return run(w, individual, runSeed, generation, index);
  } catch (const PhysicsFault& fault) {
    m_jobFaults[job] = fault.what();  // each job its own slot: no lock
    return kSkippedFitness;
  }
}

void GnpEvaluator::collectFaults(std::uint64_t generation, bool hillClimbing) {
  for (std::size_t i = 0; i < m_jobFaults.size(); ++i) {
    if (m_jobFaults[i].empty()) continue;
    m_faults.push_back({generation, i, hillClimbing, std::move(m_jobFaults[i])});
    m_jobFaults[i].clear();
  }
}

void GnpEvaluator::evaluate(std::vector<gnp::Individual>& population, std::vector<double>& fitness, std::uint64_t runSeed,
                            std::uint64_t generation, const std::vector<bool>* known) {
  fitness.resize(population.size());
  m_jobFaults.resize(population.size());
  parallelBatch(
      population.size(), threads(),
      [&](std::size_t i, int thread) {
        if (known != nullptr && (*known)[i]) return;
        fitness[i] = guardedRun(*m_workspaces[static_cast<std::size_t>(thread)], population[i], runSeed, generation, i, i);
      },
      [&](std::size_t i) { return "generation " + std::to_string(generation) + ", individual " + std::to_string(i); });
  collectFaults(generation, false);
}

void GnpEvaluator::evaluateAlike(std::vector<gnp::Individual>& candidates, std::vector<double>& fitness,
                                 std::vector<std::vector<std::uint8_t>>& used, std::uint64_t runSeed, std::uint64_t generation,
                                 std::uint64_t index) {
  fitness.resize(candidates.size());
  used.resize(candidates.size());
  m_jobFaults.resize(candidates.size());
  parallelBatch(
      candidates.size(), threads(),
      [&](std::size_t i, int thread) {
        Workspace& w = *m_workspaces[static_cast<std::size_t>(thread)];
        fitness[i] = guardedRun(w, candidates[i], runSeed, generation, index, i);
        used[i].assign(w.controller.connectionsUsed().begin(), w.controller.connectionsUsed().end());
      },
      [&](std::size_t i) { return "generation " + std::to_string(generation) + ", hill-climbing candidate " + std::to_string(i); });
  collectFaults(generation, true);
}

double GnpEvaluator::evaluateOne(gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index) {
  return run(*m_workspaces.front(), individual, runSeed, generation, index);
}

long GnpEvaluator::worldSteps() const {
  long n = m_restoredSteps;
  for (const auto& w : m_workspaces) n += w->steps;
  return n;
}

}  // namespace gnplab::evolution
