#pragma once
/// The thesis's future work (chapter 6): evolving the node list itself, not only the connections.
/// Each operator edits one individual's own node list (materialised from the run's on first
/// edit) and leaves a valid individual: every connection points at one of its nodes, never the
/// start node, the sizes stay within their bounds, one processing node at least remains.
///
///  - addNode: one node of a uniformly drawn function (either kind), its connections random, and
///    one connection of the individual drawn at random redirected to it (else it could never run).
///  - deleteNode: one node other than the start node; the connections into it are redirected to
///    where it led (its first branch; to a random other node where that was itself), so no
///    connection dangles and a path through it still goes on; the nodes after it move down.
///  - mutateAttributes: each node's function changes with one probability, to another of its kind
///    (its attributes then the new function's, its branches resized), and each of its attributes
///    with another, within its bounds (AttributeBounds).
/// An edit that leaves the run's node list as it was gives the individual back the run's list.
///  - crossoverNodes: GNP's node-swapping crossover for individuals of different sizes: each node
///    both have swaps, with its attributes and connections, unless that would leave either
///    without a processing node; a connection past the receiver's last node is redrawn.
#include "controllers/gnp/individual.hpp"
#include "sim/random.hpp"

namespace gnplab::evolution {

/// How far evolved attributes may move [ours]. A threshold is relative to its function's value:
/// the designer's threshold is a good guess, evolution tunes it. Every range includes the
/// function's own value.
struct AttributeBounds {
  int maxExecutionSteps = 10;     ///< execution steps: ±1 per mutation, within 1 … this (or the function's own, if more)
  double thresholdSd = 5.0;       ///< a crisp threshold or wall distance: + N(0, sd), in the input's units
  double thresholdRange = 30.0;   ///< … and within ± this of its function's value (wall distance: above 1)
  double turnSd = 5.0;            ///< Turn degrees, AvoidWall's largest turn: + N(0, sd)
  double maxTurnDeg = 90.0;       ///< … |Turn| and AvoidWall's largest turn within this (the latter above 1°)
  double speedSd = 0.25;          ///< SetSpeed: + N(0, sd) cm/step
  double maxSpeed = 3.0;          ///< … within ± this (the field's wheel limit)
};

/// What evolves besides the connections (all off: the thesis's GNP).
struct StructureConfig {
  int initialNodes = 0;             ///< the first population's size, start node included; 0: the scenario's node list
  int minNodes = 2;                 ///< sizes stay within minNodes … maxNodes
  int maxNodes = 40;
  double addProbability = 0.0;      ///< per bred individual (mutants and crossover children): addNode
  double deleteProbability = 0.0;   ///< per bred individual: deleteNode
  double attributeProbability = 0.0;  ///< per attribute of each node of a bred individual
  double functionProbability = 0.0;   ///< per node of a bred individual: another function of its kind
  AttributeBounds bounds;
  /// Size (nodes) as a second objective, minimised (NSGA-II's ranking: pareto.hpp); else fitness alone.
  bool sizeObjective = false;
  /// Pseudo code 14 extended: after the connections, each attribute of each node the climb's
  /// episodes visited tries a step either way, kept where it raises the fitness.
  bool hillClimbAttributes = false;

  /// Whether sizes change or count: front.csv and front.png are written then.
  bool changesSize() const { return initialNodes > 0 || addProbability > 0 || deleteProbability > 0 || sizeObjective; }
  bool evolvesNodes() const {
    return initialNodes > 0 || addProbability > 0 || deleteProbability > 0 || attributeProbability > 0 || functionProbability > 0 ||
           sizeObjective || hillClimbAttributes;
  }
};

/// Whether addNode / deleteNode changed the individual (not at its size bound, or deleting its
/// only processing node).
bool addNode(gnp::Individual& individual, const gnp::NodeLibrary& run, int maxNodes, Rng& rng);
bool deleteNode(gnp::Individual& individual, const gnp::NodeLibrary& run, int minNodes, Rng& rng);
void mutateAttributes(gnp::Individual& individual, const gnp::NodeLibrary& run, const StructureConfig& config, Rng& rng);
void crossoverNodes(gnp::Individual& a, gnp::Individual& b, const gnp::NodeLibrary& run, double pc, Rng& rng);

/// The attribute variations hill climbing tries for node n of `individual` (each a copy with
/// one attribute one step up or down, within bounds): execution steps ±1, a value ± its sd.
std::vector<gnp::Individual> attributeSteps(const gnp::Individual& individual, const gnp::NodeLibrary& run, int node,
                                            const AttributeBounds& bounds);

}  // namespace gnplab::evolution
