#pragma once
/// pagmo2's split: the problem (a task and its fitness) and a batch evaluator that evaluates a
/// population in parallel. Each thread owns a workspace (a world and a GNP controller) made
/// once; an evaluation resets them and runs its episodes without allocating. Every random draw
/// of an evaluation derives from (run seed, generation, individual, environment), so 1 and N
/// threads give identical results. An individual whose episode breaks the physics guard
/// (sim/physics_guard.hpp) is skipped with the worst fitness and reported in faults().
/// Farmed out (farmOut), the batches go to the ranks of an MPI job as index-addressed jobs
/// (distributed/farm.hpp) and come back to the same slots: the results are those of one process.
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controllers/gnp/gnp_controller.hpp"
#include "distributed/farm.hpp"
#include "evolution/evaluation_cache.hpp"
#include "evolution/fitness.hpp"
#include "sim/task.hpp"
#include "sim/world_factory.hpp"

namespace gnplab::evolution {

/// What an individual is evaluated on.
struct Problem {
  WorldConfig world;
  TaskConfig task;  ///< the training environments, the termination rule and the learner's reward
  FitnessConfig fitness;
};

/// The fitness of a skipped individual: below every real one.
inline constexpr double kSkippedFitness = -std::numeric_limits<double>::infinity();

/// An evaluation the physics guard stopped.
struct EvaluationFault {
  std::uint64_t generation = 0;
  std::size_t index = 0;  ///< the individual (or hill-climbing candidate) in its batch
  bool hillClimbing = false;
  std::string message;    ///< "environment 'wall2': physics fault at step 113: ...; state: ..."
};

/// Makes each workspace's world (tests give a faulty one).
using WorldMaker = std::function<std::unique_ptr<World>(const WorldConfig&)>;

class GnpEvaluator {
 public:
  /// `prototype` gives the node list and the learning settings (its individual is replaced).
  GnpEvaluator(Problem problem, const gnp::GnpConfig& prototype, int threads, const WorldMaker& worldMaker = makeWorld);

  int threads() const { return static_cast<int>(m_workspaces.size()); }
  const Problem& problem() const { return m_problem; }

  /// fitness[i] = the sum over the training environments of individual i's episode fitness.
  /// What GNP-RL learned during the episodes is written back into the individuals. With
  /// `known`, an individual whose known[i] is set keeps fitness[i] as it is (an elite).
  void evaluate(std::vector<gnp::Individual>& population, std::vector<double>& fitness, std::uint64_t runSeed,
                std::uint64_t generation, const std::vector<bool>* known = nullptr);
  /// Hill climbing's candidates, candidate i on the episode seeds of (generation, indices[i]), so
  /// that a climb's candidates are compared like with like and several climbs share one batch;
  /// used[i] = the connections candidate i's episodes read.
  void evaluateAlike(std::vector<gnp::Individual>& candidates, std::vector<double>& fitness,
                     std::vector<std::vector<std::uint8_t>>& used, std::uint64_t runSeed, std::uint64_t generation,
                     const std::vector<std::uint64_t>& indices);
  /// One individual on workspace 0 (the caller's thread).
  double evaluateOne(gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index);
  /// Answer from now on each evaluation that agrees, on every connection it reads, with a
  /// deterministic evaluation made before (evaluation_cache.hpp): exact, the results are those
  /// of simulating. At most `bytes` are kept; 0 turns it off.
  void useCache(std::size_t bytes);
  /// Evaluations answered by the cache so far.
  long cacheHits() const { return m_cacheHits; }
  const EvaluationCache* cache() const { return m_cache.get(); }
  /// World steps of every evaluation so far (with those restored from a checkpoint), those the
  /// cache answered counted as simulated: the same with the cache and without.
  long worldSteps() const;
  /// World steps actually simulated by this evaluator (and its workers).
  long simulatedSteps() const { return m_simulated; }
  /// Count `steps` simulated before (a run resumed from a checkpoint).
  void restoreWorldSteps(long steps) { m_restoredSteps = steps; }
  /// Every evaluation skipped so far, batch by batch in index order (the same for any thread count).
  const std::vector<EvaluationFault>& faults() const { return m_faults; }

  /// Hand the batches of evaluate and evaluateAlike to `farm`'s workers from now on, each
  /// `packetJobs` jobs per packet; `service` and `setup` tell a worker how to build this
  /// evaluator's twin (its problem, node list and threads), whose serve() then runs them.
  void farmOut(distributed::Farm& farm, const std::string& service, const distributed::Bytes& setup, std::size_t packetJobs);
  /// A worker's side: evaluate the packet's `count` jobs (as encoded by a farmed-out twin) on
  /// this evaluator's threads and write their results.
  void serve(std::size_t count, distributed::ByteReader& jobs, distributed::ByteWriter& results);

 private:
  struct Workspace {
    std::unique_ptr<World> world;
    gnp::GnpController controller;
    bool seedIndependent = false;  ///< the last run() drew no random number: the cache may keep it
  };
  /// Individual i's episodes; adds the world steps they took to `steps`.
  double run(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index,
             long& steps);
  /// run() with the guard: a PhysicsFault skips the job (kSkippedFitness) and is noted in its slot.
  double guardedRun(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation,
                    std::uint64_t index, std::size_t job);
  /// A batch: individuals[i] for every i not `known`, on the seeds of (generation, i or
  /// indices[i]), here or on the farm.
  void runBatch(std::vector<gnp::Individual>& individuals, std::vector<double>& fitness, std::vector<std::vector<std::uint8_t>>* used,
                std::uint64_t runSeed, std::uint64_t generation, const std::vector<std::uint64_t>* indices,
                const std::vector<bool>* known);
  /// Add the batch's world steps, move its noted faults into m_faults, in job order.
  void collect(std::uint64_t generation, bool hillClimbing);

  Problem m_problem;
  std::vector<std::unique_ptr<Workspace>> m_workspaces;  ///< workspace t is thread t's, built by it
  long m_steps = 0;
  long m_restoredSteps = 0;
  std::vector<std::string> m_jobFaults;  ///< per job of the current batch: its fault, or empty
  std::vector<long> m_jobSteps;          ///< per job of the current batch: its world steps
  std::vector<std::size_t> m_todo;       ///< the current batch's jobs: the individuals not known
  std::unique_ptr<EvaluationCache> m_cache;
  long m_cacheHits = 0;
  long m_simulated = 0;
  std::vector<std::vector<int>> m_jobReads;   ///< cache on, per job: the connections it read, in order
  std::vector<std::uint8_t> m_jobKeep;        ///< cache on, per job: it was deterministic, store it
  std::vector<EvaluationFault> m_faults;
  std::unique_ptr<distributed::Farm::Session> m_session;  ///< farmed out: the workers' twins
  std::size_t m_packetJobs = 1;
  /// A worker's packet: each job's seeds and individual, its results.
  struct ServedJob {
    std::uint64_t runSeed = 0, generation = 0, index = 0, individual = 0;
    bool hillClimbing = false;
    bool reads = false;  ///< send back what it read (rank 0 caches)
    gnp::Individual genome;
    double fitness = 0.0;
    std::vector<std::uint8_t> used;
    std::vector<int> readOrder;
    bool seedIndependent = false;
  };
  std::vector<ServedJob> m_served;
};

}  // namespace gnplab::evolution
