#pragma once
/// Genetic Network Programming (thesis §2.3, §3.4): the node list that every individual of a run shares.
/// Node 0 is the start node; then the judgment and processing nodes. Same ID, same function:
/// evolution changes only the connections (and, with GNP-RL, the learned sub-node values).
/// The thesis's future work (chapter 6) evolves the node list too: an individual may then carry
/// its own (Individual::nodes, made by withNodes), sharing the run's functions.
///
/// With GNP-RL (thesis §2.4, §3.4) every node holds S sub-nodes: the node's own function and the next
/// S − 1 functions of its kind in the library's function list [ours]; a learner picks the
/// sub-node each time the node is visited. S = 1 is plain GNP.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.hpp"
#include "controllers/fuzzy/linguistic_variable.hpp"
#include "sim/field.hpp"
#include "sim/observation_source.hpp"

namespace gnplab::gnp {

enum class NodeKind { Start, Judgment, Processing };

/// A judgment function: one branch per region of an observation quantity. Crisp regions are
/// cut by ascending thresholds (n thresholds → n + 1 branches, below the first first); fuzzy
/// regions are the terms of a linguistic variable, and the branch is drawn with probability
/// proportional to each term's degree (Mabu 2011).
struct JudgmentFunction {
  std::string name;
  ObservationSource input = ObservationSource::BallAngle;
  std::vector<double> thresholds;          ///< crisp regions
  std::optional<LinguisticVariable> fuzzy; ///< fuzzy regions (then thresholds is empty)
  std::vector<std::string> branchNames;    ///< one per branch: "< -10", "NL", ...
  /// The wall judgment of thesis chapter 5 (then neither regions above): which wall the robot is within
  /// this distance of, cm: branch 0 none, branch k Wall k (the nearest of them).
  std::optional<double> nearWallCm;

  int branches() const {
    if (nearWallCm) return 1 + kWallCount;
    return fuzzy ? fuzzy->size() : static_cast<int>(thresholds.size()) + 1;
  }
};

/// What a processing function does to the step's drive. The turn of a step adds up over the
/// processing nodes that run in it; the speed holds until a node sets another.
enum class ActionKind {
  Turn,        ///< change the heading by turnDeg this step
  SetSpeed,    ///< drive at `speed` from now on
  SpeedTable,  ///< drive at the speed table's speed for the ball distance (thesis chapter 5)
  Controller,  ///< whatever the embedded controller commands (any controller of the registry)
  AvoidWall,   ///< thesis chapter 5: turn to the heading away from `wall` that the angle from it calls for
};

struct ProcessingFunction {
  std::string name;
  ActionKind kind = ActionKind::Turn;
  double turnDeg = 0.0;  ///< Turn: degrees per step, positive = left
  double speed = 0.0;    ///< SetSpeed: cm/step
  /// Controller: a factory, so every GNP controller (one per thread) owns its own instance.
  std::function<std::unique_ptr<Controller>()> makeController;
  std::string controllerType;  ///< Controller: its registry name
  int executionSteps = 1;      ///< the §5.1 time model: world steps in charge
  bool steeringOnly = false;   ///< Controller: take its turn only and keep the speed other nodes set
  Wall wall = Wall::Top;       ///< AvoidWall: the wall to turn away from
  double maxTurnDeg = 25.0;    ///< AvoidWall: the largest heading change per step, degrees [ours: the largest RL action]
};

/// thesis chapter 5's avoidance heading for a wall: of the two headings 45° either side of straight away
/// from it (Wall 1: 225° and 315°), the one on the side the robot is heading to — 315° for a
/// robot heading up and to the right (the wall on its left, angle from wall < 0).
constexpr double avoidanceHeadingDeg(Wall wall, double angleFromWallDeg) {
  const double away = Field::wallDirectionDeg(wall) + (angleFromWallDeg < 0 ? 225.0 : 135.0);
  return away >= 360.0 ? away - 360.0 : away;
}

/// One node of a node list.
struct NodeGene {
  NodeKind kind = NodeKind::Start;
  std::vector<int> functions;  ///< per sub-node: an index into judgments or processing
  /// The node's own attributes, of its first sub-node's function (further GNP-RL sub-nodes run
  /// their functions' own). They start as the function's (NodeLibrary::gene) and differ only
  /// where evolution changed them (evolution/node_operators.hpp):
  int executionSteps = 1;      ///< processing: the §5.1 time model's steps in charge
  /// A crisp judgment's thresholds, a wall judgment's {distance cm}, Turn's {degrees},
  /// SetSpeed's {speed}, AvoidWall's {largest turn}; empty for the other functions.
  std::vector<double> values;

  bool operator==(const NodeGene&) const = default;
};

/// The two time models of thesis §2.3, §3.4.
enum class TimeModel {
  Budget,         ///< original GNP: node costs against a budget per step (§3.4.2)
  ExecutionTime,  ///< §5.1: judgments take no time, a processing node is in charge for its steps
};
inline constexpr std::array<EnumName<TimeModel>, 2> kTimeModelNames{
    {{TimeModel::Budget, "budget"}, {TimeModel::ExecutionTime, "execution_time"}}};

/// What a step does when a judgment-only cycle hits max_judgments (ExecutionTime) [ours].
/// Whatever it does, Pseudo code 13 scores the step as any other, unless the scenario asks for
/// Appendix B's unscored standing steps (evolution.fitness.score_judgment_cycles with StandStill).
enum class JudgmentCycle {
  RepeatCommand,  ///< the step passes with the previous command (thesis §2.3, §3.4)
  StraightOn,     ///< the same speed without its turn: a cycle cannot spin the robot in place for ever
  StandStill,     ///< both wheels at 0: the robot waits while judgments run (Appendix B's code)
};
inline constexpr std::array<EnumName<JudgmentCycle>, 3> kJudgmentCycleNames{{{JudgmentCycle::RepeatCommand, "repeat_command"},
                                                                              {JudgmentCycle::StraightOn, "straight_on"},
                                                                              {JudgmentCycle::StandStill, "stand_still"}}};

struct TimeConfig {
  TimeModel model = TimeModel::Budget;
  int judgmentCost = 1;     ///< Budget: §3.4.2
  int processingCost = 3;   ///< Budget
  int budget = 8;           ///< Budget: per step; what is left carries on from the current node
  int maxJudgments = 8;     ///< ExecutionTime [ours]: judgment transitions per step before it passes
  JudgmentCycle judgmentCycle = JudgmentCycle::RepeatCommand;  ///< ExecutionTime: how a step that passes moves
};

/// The shared node list of a run.
class NodeLibrary {
 public:
  /// `judgmentCounts[i]` nodes of judgment function i, `processingCounts[j]` of processing
  /// function j, each with `subNodes` sub-nodes. Throws std::invalid_argument on an empty
  /// list, a count below 0, no processing node, or more sub-nodes than functions of a kind.
  NodeLibrary(std::vector<JudgmentFunction> judgments, std::vector<int> judgmentCounts,
              std::vector<ProcessingFunction> processing, std::vector<int> processingCounts, int subNodes, TimeConfig time);

  /// The same functions and time model with another node list (sub-nodes as this one's);
  /// throws std::invalid_argument when it is not a valid one (a start node first, functions of
  /// the node's kind, attributes of the function's shape, at least one processing node).
  std::shared_ptr<const NodeLibrary> withNodes(std::vector<NodeGene> nodes) const;
  /// A node of function f of the kind with that function's own attributes (sub-nodes as the
  /// library's: f and the next functions of its kind).
  NodeGene gene(NodeKind kind, int function) const;
  /// Whether `other` runs the same functions (it was made by withNodes of this one or its twin).
  bool sharesFunctions(const NodeLibrary& other) const { return m_functions == other.m_functions; }

  const std::vector<NodeGene>& nodes() const { return m_nodes; }
  int size() const { return static_cast<int>(m_nodes.size()); }
  int subNodes() const { return m_subNodes; }
  const TimeConfig& time() const { return m_time; }
  const std::vector<JudgmentFunction>& judgments() const { return m_functions->judgments; }
  const std::vector<ProcessingFunction>& processing() const { return m_functions->processing; }

  /// The function of sub-node s of node n: an index into judgments() or processing().
  std::size_t function(int node, int sub) const {
    return static_cast<std::size_t>(m_nodes[static_cast<std::size_t>(node)].functions[static_cast<std::size_t>(sub)]);
  }
  /// Branches of sub-node s of node n (a processing node and the start node have one).
  int branches(int node, int sub) const;
  /// Where the connections of (node, sub) begin in an individual's connection list.
  int connectionOffset(int node, int sub) const { return m_offsets[static_cast<std::size_t>(node * m_subNodes + sub)]; }
  /// The length of an individual's connection list.
  int connectionCount() const { return m_offsets.back(); }
  /// The name of a node's function (its first sub-node's): "J3 ball_angle", "P7 turn_left".
  std::string nodeLabel(int node) const;
  /// The function name of sub-node s of node n.
  const std::string& functionName(int node, int sub) const;

 private:
  struct Functions {
    std::vector<JudgmentFunction> judgments;
    std::vector<ProcessingFunction> processing;
  };
  NodeLibrary(std::shared_ptr<const Functions> functions, std::vector<NodeGene> nodes, int subNodes, TimeConfig time);
  void check() const;  ///< withNodes's checks
  void layOut();       ///< the connection offsets

  std::shared_ptr<const Functions> m_functions;
  std::vector<NodeGene> m_nodes;
  std::vector<int> m_offsets;  ///< per (node, sub), then the total
  int m_subNodes;
  TimeConfig m_time;
};

}  // namespace gnplab::gnp
