#pragma once
/// pagmo2's split: the problem (a task and its fitness) and a batch evaluator that evaluates a
/// population in parallel. Each thread owns a workspace (a world and a GNP controller) made
/// once; an evaluation resets them and runs its episodes without allocating. Every random draw
/// of an evaluation derives from (run seed, generation, individual, environment), so 1 and N
/// threads give identical results. An individual whose episode breaks the physics guard
/// (sim/physics_guard.hpp) is skipped with the worst fitness and reported in faults().
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controllers/gnp/gnp_controller.hpp"
#include "evolution/fitness.hpp"
#include "sim/task.hpp"
#include "sim/world_factory.hpp"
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
  /// Hill climbing's candidates, all on the episode seeds of (generation, index), so they are
  /// compared like with like; used[i] = the connections candidate i's episodes read.
  void evaluateAlike(std::vector<gnp::Individual>& candidates, std::vector<double>& fitness,
                     std::vector<std::vector<std::uint8_t>>& used, std::uint64_t runSeed, std::uint64_t generation,
                     std::uint64_t index);
  /// One individual on workspace 0 (the caller's thread).
  double evaluateOne(gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index);
  /// World steps simulated so far (with those restored from a checkpoint).
  long worldSteps() const;
  /// Count `steps` simulated before (a run resumed from a checkpoint).
  void restoreWorldSteps(long steps) { m_restoredSteps = steps; }
  /// Every evaluation skipped so far, batch by batch in index order (the same for any thread count).
  const std::vector<EvaluationFault>& faults() const { return m_faults; }

 private:
  struct Workspace {
    std::unique_ptr<World> world;
    gnp::GnpController controller;
    long steps = 0;
  };
  double run(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index);
  /// run() with the guard: a PhysicsFault skips the job (kSkippedFitness) and is noted in its slot.
  double guardedRun(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation,
                    std::uint64_t index, std::size_t job);
  /// Move the batch's noted faults into m_faults, in job order.
  void collectFaults(std::uint64_t generation, bool hillClimbing);

  Problem m_problem;
  std::vector<std::unique_ptr<Workspace>> m_workspaces;  ///< workspace t is thread t's, built by it
  long m_restoredSteps = 0;
  std::vector<std::string> m_jobFaults;  ///< per job of the current batch: its fault, or empty
  std::vector<EvaluationFault> m_faults;
};

}  // namespace gnplab::evolution
