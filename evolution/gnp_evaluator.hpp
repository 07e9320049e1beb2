#pragma once
/// pagmo2's split: the problem (a task and its fitness) and a batch evaluator that evaluates a
/// population in parallel. Each thread owns a workspace (a world and a GNP controller) made
/// once; an evaluation resets them and runs its episodes without allocating. Every random draw
/// of an evaluation derives from (run seed, generation, individual, environment), so 1 and N
/// threads give identical results.
#include <memory>
#include <vector>

#include "controllers/gnp/gnp_controller.hpp"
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

class GnpEvaluator {
 public:
  /// `prototype` gives the node list and the learning settings (its individual is replaced).
  GnpEvaluator(Problem problem, const gnp::GnpConfig& prototype, int threads);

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
  /// World steps simulated so far.
  long worldSteps() const;

 private:
  struct Workspace {
    std::unique_ptr<World> world;
    gnp::GnpController controller;
    long steps = 0;
  };
  double run(Workspace& w, gnp::Individual& individual, std::uint64_t runSeed, std::uint64_t generation, std::uint64_t index);

  Problem m_problem;
  std::vector<Workspace> m_workspaces;
};

}  // namespace gnplab::evolution
