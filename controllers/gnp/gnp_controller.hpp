#pragma once
/// Runs one GNP individual as a controller (thesis §2.3, §3.4): the current node carries over from step
/// to step; judgment nodes branch on the observation, processing nodes set the step's drive.
/// With S > 1 sub-nodes, GNP-RL (Mabu 2007, thesis §2.4, §3.4): at every visit SARSA picks the sub-node
/// (state = node, action = sub-node, ε-greedy) and learns from the task reward gathered since
/// the previous visit. A fuzzy judgment draws its branch with probability ∝ membership degree.
#include <memory>
#include <vector>

#include "controllers/controller.hpp"
#include "controllers/gnp/individual.hpp"
#include "controllers/gnp/node_library.hpp"
#include "sim/random.hpp"

namespace gnplab::gnp {

struct GnpLearningConfig {
  double alpha = 0.1;    ///< [ours] Mabu 2007's order of magnitude
  double gamma = 0.9;    ///< [ours]
  double epsilon = 0.1;  ///< ε-greedy over the sub-nodes, in training and testing (thesis §2.4, §3.4)
  bool learn = true;     ///< update Q from rewards (with S > 1)
};

struct GnpConfig {
  std::shared_ptr<const NodeLibrary> library;
  Individual individual;
  GnpLearningConfig learning;
  double wheelSeparationCm = 6.8;
};

class GnpController final : public Controller {
 public:
  /// Throws std::invalid_argument when the individual does not fit the library.
  explicit GnpController(GnpConfig config);
  GnpController(const GnpController& other);
  GnpController& operator=(const GnpController&) = delete;

  void reset(std::uint64_t seed) override;
  WheelCommand act(const Observation& observation) override;
  void learn(const Transition& transition) override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<GnpController>(*this); }
  std::string_view name() const override { return "gnp"; }
  /// GNP-RL learns its individual's Q values (thesis §2.4, §3.4); the embedded controllers learn
  /// only in held-out tests, where one asks to (a Fuzzy-RL node's test_learn), and that is not kept.
  LearnedState learnedState() const override { return {m_individual.q, {}}; }
  void restoreLearnedState(const LearnedState& state) override;
  int partCount() const override { return nodes().size(); }
  int partInCharge() const override { return m_inCharge; }
  std::string partName(int part) const override { return nodes().nodeLabel(part); }

  /// Run another individual of the same library (its values and node list too), reusing the
  /// buffers: an evaluator switches individuals of one node list without allocating.
  void setIndividual(const Individual& individual);
  const Individual& individual() const { return m_individual; }
  /// The run's library: the functions, the time model.
  const NodeLibrary& library() const { return *m_library; }
  /// The node list the individual runs (its own, or the run's).
  const NodeLibrary& nodes() const { return *m_compiledFor; }
  /// The node that set the last command (the node log); −1 before the first step.
  int nodeInCharge() const { return m_inCharge; }
  /// Whether no processing node acted in the last step: in the execution-time model a judgment
  /// cycle hit max_judgments (the robot moved as time.judgment_cycle says), in the budget model
  /// the step's budget went on judgments (the robot went straight on).
  bool stepPassed() const override { return m_actedFunction < 0; }
  /// Whether a wall-avoidance node acted in the last step (a fitness may reward it, §5.3.3).
  bool avoidanceActed() const { return m_avoidanceActed; }
  /// Node transitions made so far in this episode (the benchmark counts them).
  long transitions() const { return m_transitions; }
  /// Held-out testing: the embedded controllers switch to their test policies.
  void setTesting(bool testing) override;
  /// Record which connections of the individual the episodes read from now on (until
  /// setIndividual): a connection never read cannot change the run, so hill climbing need not
  /// try other ends for it. Off by default.
  void recordConnectionUse(bool on) {
    m_recordUse = on;
    m_used.assign(m_individual.connections.size(), 0);
    m_readOrder.clear();
    m_readOrder.reserve(m_individual.connections.size());
  }
  /// Per connection: read since recording began.
  const std::vector<std::uint8_t>& connectionsUsed() const { return m_used; }
  /// The connections read since recording began, each once, in the order first read.
  const std::vector<int>& readOrder() const { return m_readOrder; }
  /// Whether anything since reset() drew a random number: a fuzzy judgment, GNP-RL's sub-node
  /// choice, an embedded controller. Without, the episode was a function of its start and of
  /// the connections read (the evaluation cache relies on it).
  bool usedRandomness() const override;

 private:
  /// What a (node, sub-node) does, read from the library once: a transition then touches one
  /// small record instead of the library's nested vectors (the traversal benchmark: 11.0 ns per
  /// transition before, tests/bench).
  enum class Judge : std::uint8_t { Crisp, Fuzzy, NearWall };
  static constexpr int kInlineBranches = 8;
  struct CompiledNode {
    NodeKind kind = NodeKind::Start;
    Judge judge = Judge::Crisp;
    ObservationSource input = ObservationSource::BallAngle;
    int thresholdCount = 0;
    int offset = 0;             ///< of its connections
    int function = 0;           ///< into the library's judgments or processing
    ActionKind action = ActionKind::Turn;  ///< Processing
    int executionSteps = 1;                ///< Processing
    double value = 0.0;         ///< Turn's degrees, SetSpeed's speed, AvoidWall's largest turn; NearWall: its distance, cm
    const double* thresholds = nullptr;  ///< Crisp: ascending, thresholdCount of them
    int branches = 1;
    /// The individual's connections of its first kInlineBranches branches, copied in by
    /// setIndividual: a transition then reads one record (a connection list apart from it put
    /// a second dependent load on every transition's path).
    std::array<int, kInlineBranches> next{};
  };
  /// Read `nodes` into m_compiled (reusing its buffer).
  void compile(const NodeLibrary& nodes);
  const CompiledNode& compiled(int node, int sub) const {
    return m_compiled[static_cast<std::size_t>(m_subNodes == 1 ? node : node * m_subNodes + sub)];  // no multiply on plain GNP's path
  }
  int connection(const CompiledNode& n, int branch) {
    const auto c = static_cast<std::size_t>(n.offset + branch);
    if (m_recordUse && m_used[c] == 0) {
      m_used[c] = 1;
      m_readOrder.push_back(static_cast<int>(c));  // reserved: no allocation
    }
    return branch < kInlineBranches ? n.next[static_cast<std::size_t>(branch)] : m_individual.connections[c];
  }
  /// Copy the individual's connections into m_compiled.
  void wire();
  int visit(int node);  ///< the sub-node to run (GNP-RL), learning from the reward since the last visit
  int judge(const CompiledNode& n, const Observation& o);
  void process(int node, const CompiledNode& n, const Observation& o);
  void processOther(const CompiledNode& n, const Observation& o);  ///< what is not a Turn or SetSpeed
  /// Execute the current node and move on to the next; returns the sub-node that ran.
  int step(const Observation& o);

  std::shared_ptr<const NodeLibrary> m_library;
  std::vector<CompiledNode> m_compiled;  ///< per (node, sub-node): node · S + sub
  const NodeLibrary* m_compiledFor = nullptr;  ///< the node list m_compiled is of (kept alive by m_library or m_individual.nodes)
  int m_subNodes = 1;
  Individual m_individual;
  GnpLearningConfig m_learning;
  double m_wheelSeparationCm;
  std::vector<std::unique_ptr<Controller>> m_controllers;  ///< per processing function (Controller kind only)
  Rng m_rng;
  Rng m_seeded;             ///< m_rng as reset() seeded it: unchanged, nothing drew from it
  int m_current = 0;        ///< the node to execute next
  int m_inCharge = -1;
  int m_chargeSub = 0;      ///< ExecutionTime: the sub-node of the processing node in charge
  int m_remaining = 0;      ///< ExecutionTime: further steps the node in charge keeps running
  int m_lastNode = -1;      ///< GNP-RL: the previous visit (node, sub)
  int m_lastSub = 0;
  double m_pendingReward = 0.0;
  bool m_speedKnown = false;
  Drive m_drive;
  WheelCommand m_command;
  long m_transitions = 0;
  double m_targetHeadingDeg = 0.0;  ///< AvoidWall: the heading chosen when the node took charge
  int m_actedFunction = -1;         ///< the processing function that acted last in this step; −1: none (the step passed)
  /// It is an avoid-wall function: kept, as the fitness asks every step (looking it up in the
  /// library instead cost 2–3 % of the main job).
  bool m_avoidanceActed = false;
  bool m_testing = false;           ///< held-out tests: the embedded controllers may learn online
  bool m_recordUse = false;
  std::vector<std::uint8_t> m_used;
  std::vector<int> m_readOrder;
};

}  // namespace gnplab::gnp
