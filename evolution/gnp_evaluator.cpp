#include "evolution/gnp_evaluator.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>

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
    auto w = std::make_unique<Workspace>(Workspace{worldMaker(m_problem.world), gnp::GnpController(config)});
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
                         std::uint64_t index, long& steps) {
  w.controller.setIndividual(individual);
  FitnessAccumulator fitness(m_problem.fitness);
  double total = 0.0;
  std::uint64_t e = 0;
  w.seedIndependent = true;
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
      steps += fault.step();
      throw PhysicsFault(fault.step(), "environment '" + env.name + "': " + fault.what());
    }
    steps += end.steps;
    total += fitness.fitness();
    if (w.controller.usedRandomness() || !(placement == ballPlacementRng(seed))) w.seedIndependent = false;
  }
  const gnp::Individual& learned = w.controller.individual();
  individual.q.assign(learned.q.begin(), learned.q.end());
  return total;
}

double GnpEvaluator::guardedRun(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation,
                                std::uint64_t index, std::size_t job) {
  try {
    return run(w, individual, runSeed, generation, index, m_jobSteps[job]);
  } catch (const PhysicsFault& fault) {
    m_jobFaults[job] = fault.what();  // each job its own slot: no lock
    return kSkippedFitness;
  }
}

void GnpEvaluator::useCache(std::size_t bytes) {
  m_cache = bytes > 0 ? std::make_unique<EvaluationCache>(m_workspaces.front()->controller.library().size(), bytes) : nullptr;
}

void GnpEvaluator::collect(std::uint64_t generation, bool hillClimbing) {
  for (std::size_t i = 0; i < m_jobFaults.size(); ++i) {
    m_steps += m_jobSteps[i];
    if (m_jobFaults[i].empty()) continue;
    m_faults.push_back({generation, i, hillClimbing, std::move(m_jobFaults[i])});
    m_jobFaults[i].clear();
  }
}

namespace {

/// An individual's own node list in a job.
void putNodes(distributed::ByteWriter& w, const gnp::NodeLibrary& nodes) {
  w.put<std::uint64_t>(nodes.nodes().size());
  for (const gnp::NodeGene& g : nodes.nodes()) {
    w.put<std::uint8_t>(static_cast<std::uint8_t>(g.kind));
    w.putVector(g.functions);
    w.put<int>(g.executionSteps);
    w.putVector(g.values);
  }
}

std::shared_ptr<const gnp::NodeLibrary> getNodes(distributed::ByteReader& r, const gnp::NodeLibrary& run) {
  const auto count = r.get<std::uint64_t>();
  if (count > (std::uint64_t{1} << 20)) throw std::runtime_error("a job's node list of " + std::to_string(count) + " nodes");
  std::vector<gnp::NodeGene> genes(count);
  for (gnp::NodeGene& g : genes) {
    g.kind = static_cast<gnp::NodeKind>(r.get<std::uint8_t>());
    r.getVector(g.functions);
    g.executionSteps = r.get<int>();
    r.getVector(g.values);
  }
  return run.withNodes(std::move(genes));
}

std::string jobName(std::uint64_t generation, std::size_t individual, bool hillClimbing) {
  return "generation " + std::to_string(generation) + (hillClimbing ? ", hill-climbing candidate " : ", individual ") +
         std::to_string(individual);
}

}  // namespace

void GnpEvaluator::runBatch(std::vector<gnp::Individual>& individuals, std::vector<double>& fitness,
                            std::vector<std::vector<std::uint8_t>>* used, std::uint64_t runSeed, std::uint64_t generation,
                            const std::vector<std::uint64_t>* indices, const std::vector<bool>* known) {
  const std::size_t n = individuals.size();
  const bool hillClimbing = used != nullptr;
  fitness.resize(n);
  if (used) used->resize(n);
  m_jobFaults.resize(n);
  m_jobSteps.assign(n, 0);
  m_todo.clear();
  if (m_cache) {
    m_jobReads.resize(std::max(m_jobReads.size(), n));
    m_jobKeep.assign(n, 0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (known != nullptr && (*known)[i]) continue;  // a kept elite keeps its fitness
    if (m_cache && !individuals[i].nodes) {  // the cache knows the run's node list only
      if (const CachedEvaluation* hit = m_cache->find(individuals[i].connections, used ? &(*used)[i] : nullptr)) {
        fitness[i] = hit->fitness;  // a deterministic evaluation learns nothing: its values stay
        m_jobSteps[i] = hit->worldSteps;
        ++m_cacheHits;
        continue;
      }
    }
    m_todo.push_back(i);
  }
  if (indices != nullptr && indices->size() != n) throw std::invalid_argument("one seed index per candidate");
  const auto indexOf = [&](std::size_t i) { return indices ? (*indices)[i] : static_cast<std::uint64_t>(i); };
  const auto compute = [&](std::size_t i, int thread) {
    Workspace& w = *m_workspaces[static_cast<std::size_t>(thread)];
    fitness[i] = guardedRun(w, individuals[i], runSeed, generation, indexOf(i), i);
    if (used) (*used)[i].assign(w.controller.connectionsUsed().begin(), w.controller.connectionsUsed().end());
    if (m_cache) {
      m_jobReads[i].assign(w.controller.readOrder().begin(), w.controller.readOrder().end());
      m_jobKeep[i] = w.seedIndependent && m_jobFaults[i].empty() && !individuals[i].nodes;
    }
  };
  const auto describe = [&](std::size_t job) { return jobName(generation, m_todo[job], hillClimbing); };
  const auto computeJobs = [&](std::size_t first, std::size_t count) {
    parallelBatch(
        count, threads(), [&](std::size_t k, int thread) { compute(m_todo[first + k], thread); },
        [&](std::size_t k) { return describe(first + k); });
  };
  if (!m_session) {
    computeJobs(0, m_todo.size());
  } else if (!m_todo.empty()) {  // the cache may have answered every job: nothing to hand out
    distributed::Farm::Batch batch;
    batch.n = m_todo.size();
    batch.packetJobs = m_packetJobs;
    batch.localJobs = static_cast<std::size_t>(threads());
    batch.encode = [&](std::size_t job, distributed::ByteWriter& w) {
      const std::size_t i = m_todo[job];
      w.put(runSeed);
      w.put(generation);
      w.put(indexOf(i));
      w.put<std::uint64_t>(i);
      const gnp::Individual& ind = individuals[i];
      w.put<std::uint8_t>(static_cast<std::uint8_t>((hillClimbing ? 1 : 0) | (m_cache ? 2 : 0) | (ind.nodes ? 4 : 0)));
      w.putVector(ind.connections);
      w.putVector(ind.q);
      if (ind.nodes) putNodes(w, *ind.nodes);
    };
    batch.local = computeJobs;
    batch.decode = [&](std::size_t job, distributed::ByteReader& r) {
      const std::size_t i = m_todo[job];
      fitness[i] = r.get<double>();
      m_jobSteps[i] = r.get<long>();
      r.getVector(individuals[i].q);  // what GNP-RL learned, as a local evaluation writes it back
      if (used) r.getVector((*used)[i]);
      m_jobFaults[i] = r.getString();
      if (m_cache) {
        r.getVector(m_jobReads[i]);
        m_jobKeep[i] = r.get<std::uint8_t>() != 0 && m_jobFaults[i].empty() && !individuals[i].nodes;
      }
    };
    batch.describe = describe;
    m_session->run(batch);
  }
  for (const std::size_t i : m_todo) {
    m_simulated += m_jobSteps[i];
    if (m_cache && m_jobKeep[i]) m_cache->insert(individuals[i].connections, m_jobReads[i], {fitness[i], m_jobSteps[i]});
  }
  collect(generation, hillClimbing);
}

void GnpEvaluator::evaluate(std::vector<gnp::Individual>& population, std::vector<double>& fitness, std::uint64_t runSeed,
                            std::uint64_t generation, const std::vector<bool>* known) {
  runBatch(population, fitness, nullptr, runSeed, generation, nullptr, known);
}

void GnpEvaluator::evaluateAlike(std::vector<gnp::Individual>& candidates, std::vector<double>& fitness,
                                 std::vector<std::vector<std::uint8_t>>& used, std::uint64_t runSeed, std::uint64_t generation,
                                 const std::vector<std::uint64_t>& indices) {
  runBatch(candidates, fitness, &used, runSeed, generation, &indices, nullptr);
}

void GnpEvaluator::farmOut(distributed::Farm& farm, const std::string& service, const distributed::Bytes& setup,
                           std::size_t packetJobs) {
  m_session = farm.workers() > 0 ? std::make_unique<distributed::Farm::Session>(farm, service, setup) : nullptr;
  m_packetJobs = std::max<std::size_t>(1, packetJobs);
}

void GnpEvaluator::serve(std::size_t count, distributed::ByteReader& jobs, distributed::ByteWriter& results) {
  m_served.resize(count);
  for (ServedJob& j : m_served) {
    j.runSeed = jobs.get<std::uint64_t>();
    j.generation = jobs.get<std::uint64_t>();
    j.index = jobs.get<std::uint64_t>();
    j.individual = jobs.get<std::uint64_t>();
    const auto flags = jobs.get<std::uint8_t>();
    j.hillClimbing = (flags & 1) != 0;
    j.reads = (flags & 2) != 0;
    jobs.getVector(j.genome.connections);
    jobs.getVector(j.genome.q);
    const gnp::NodeLibrary& library = m_workspaces.front()->controller.library();
    j.genome.nodes = (flags & 4) != 0 ? getNodes(jobs, library) : nullptr;
    gnp::checkIndividual(j.genome, library);
  }
  m_jobFaults.assign(count, {});
  m_jobSteps.assign(count, 0);
  parallelBatch(
      count, threads(),
      [&](std::size_t k, int thread) {
        ServedJob& j = m_served[k];
        Workspace& w = *m_workspaces[static_cast<std::size_t>(thread)];
        j.fitness = guardedRun(w, j.genome, j.runSeed, j.generation, j.index, k);
        if (j.hillClimbing) j.used.assign(w.controller.connectionsUsed().begin(), w.controller.connectionsUsed().end());
        if (j.reads) {
          j.readOrder.assign(w.controller.readOrder().begin(), w.controller.readOrder().end());
          j.seedIndependent = w.seedIndependent;
        }
      },
      [&](std::size_t k) { return jobName(m_served[k].generation, m_served[k].individual, m_served[k].hillClimbing); });
  for (std::size_t k = 0; k < count; ++k) {
    const ServedJob& j = m_served[k];
    results.put(j.fitness);
    results.put(m_jobSteps[k]);
    results.putVector(j.genome.q);
    if (j.hillClimbing) results.putVector(j.used);
    results.putString(m_jobFaults[k]);
    if (j.reads) {
      results.putVector(j.readOrder);
      results.put<std::uint8_t>(j.seedIndependent);
    }
  }
}

double GnpEvaluator::evaluateOne(gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index) {
  long steps = 0;
  const double fitness = run(*m_workspaces.front(), individual, runSeed, generation, index, steps);
  m_steps += steps;
  m_simulated += steps;
  return fitness;
}

long GnpEvaluator::worldSteps() const {
  return m_restoredSteps + m_steps;
}

}  // namespace gnplab::evolution
