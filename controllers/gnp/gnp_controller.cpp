#include "controllers/gnp/gnp_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/rl/td_learner.hpp"
#include "sim/angles.hpp"
#include "sim/speed_table.hpp"

namespace gnplab::gnp {

namespace {

std::vector<std::unique_ptr<Controller>> makeControllers(const NodeLibrary& library) {
  std::vector<std::unique_ptr<Controller>> out;
  for (const ProcessingFunction& f : library.processing()) {
    out.push_back(f.kind == ActionKind::Controller ? f.makeController() : nullptr);
  }
  return out;
}

}  // namespace

void GnpController::compile(const NodeLibrary& nodes) {
  m_compiled.clear();
  for (int node = 0; node < nodes.size(); ++node) {
    const NodeGene& gene = nodes.nodes()[static_cast<std::size_t>(node)];
    for (int sub = 0; sub < nodes.subNodes(); ++sub) {
      // The node's own attributes for its first sub-node, its function's for the others.
      const bool own = sub == 0;
      CompiledNode n;
      n.kind = gene.kind;
      n.offset = nodes.connectionOffset(node, sub);
      n.function = node == 0 ? 0 : static_cast<int>(nodes.function(node, sub));
      if (n.kind == NodeKind::Judgment) {
        const JudgmentFunction& j = nodes.judgments()[static_cast<std::size_t>(n.function)];
        n.input = j.input;
        if (j.nearWallCm) {
          n.judge = Judge::NearWall;
          n.value = own ? gene.values[0] : *j.nearWallCm;
        } else if (j.fuzzy) {
          n.judge = Judge::Fuzzy;
        } else {
          n.thresholds = own ? gene.values.data() : j.thresholds.data();
          n.thresholdCount = static_cast<int>(j.thresholds.size());
        }
      } else if (n.kind == NodeKind::Processing) {
        const ProcessingFunction& p = nodes.processing()[static_cast<std::size_t>(n.function)];
        n.action = p.kind;
        n.executionSteps = own ? gene.executionSteps : p.executionSteps;
        const double functionValue = p.kind == ActionKind::Turn ? p.turnDeg : p.kind == ActionKind::AvoidWall ? p.maxTurnDeg : p.speed;
        n.value = own && !gene.values.empty() ? gene.values[0] : functionValue;
      }
      n.branches = nodes.branches(node, sub);
      m_compiled.push_back(n);
    }
  }
  m_compiledFor = &nodes;
}

void GnpController::wire() {
  for (CompiledNode& n : m_compiled) {
    for (int b = 0; b < std::min(n.branches, kInlineBranches); ++b) {
      n.next[static_cast<std::size_t>(b)] = m_individual.connections[static_cast<std::size_t>(n.offset + b)];
    }
  }
}

GnpController::GnpController(GnpConfig config)
    : m_library(std::move(config.library)), m_individual(std::move(config.individual)), m_learning(config.learning),
      m_wheelSeparationCm(config.wheelSeparationCm) {
  if (!m_library) throw std::invalid_argument("a GNP controller needs a node list");
  checkIndividual(m_individual, *m_library);
  m_controllers = makeControllers(*m_library);
  compile(nodesOf(m_individual, *m_library));
  m_subNodes = m_library->subNodes();
  wire();
}

GnpController::GnpController(const GnpController& other)
    : Controller(other), m_library(other.m_library), m_compiled(other.m_compiled), m_compiledFor(other.m_compiledFor), m_subNodes(other.m_subNodes),
      m_individual(other.m_individual), m_learning(other.m_learning),
      m_wheelSeparationCm(other.m_wheelSeparationCm), m_testing(other.m_testing) {
  for (const auto& c : other.m_controllers) m_controllers.push_back(c ? c->clone() : nullptr);
}

void GnpController::setIndividual(const Individual& individual) {
  m_individual.connections.assign(individual.connections.begin(), individual.connections.end());
  m_individual.q.assign(individual.q.begin(), individual.q.end());
  if (individual.nodes != m_individual.nodes) {
    m_individual.nodes = individual.nodes;
    const NodeLibrary& nodes = nodesOf(m_individual, *m_library);
    if (&nodes != m_compiledFor) compile(nodes);
  }
  wire();
  if (m_recordUse) {
    m_used.assign(m_individual.connections.size(), 0);
    m_readOrder.clear();
    m_readOrder.reserve(m_individual.connections.size());
  }
}

bool GnpController::usedRandomness() const {
  if (!(m_rng == m_seeded)) return true;
  for (const auto& c : m_controllers) {
    if (c && c->usedRandomness()) return true;
  }
  return false;
}

void GnpController::restoreLearnedState(const LearnedState& state) {
  if (state.values.size() != m_individual.q.size() || !state.counts.empty()) {
    throw std::invalid_argument("the Q values do not fit the individual");
  }
  m_individual.q = state.values;
}

void GnpController::setTesting(bool testing) {
  m_testing = testing;
  for (const auto& c : m_controllers) {
    if (c) c->setTesting(testing);
  }
}

void GnpController::reset(std::uint64_t seed) {
  m_rng.reseed(seed);
  m_seeded = m_rng;
  for (std::size_t i = 0; i < m_controllers.size(); ++i) {
    if (m_controllers[i]) m_controllers[i]->reset(deriveSeed(seed, {i}));
  }
  m_current = connection(compiled(0, 0), 0);  // the start node only points at the first node
  m_inCharge = -1;
  m_actedFunction = -1;
  m_avoidanceActed = false;
  m_remaining = 0;
  m_lastNode = -1;
  m_pendingReward = 0.0;
  m_speedKnown = false;
  m_drive = Drive{};
  m_command = WheelCommand{};
  m_transitions = 0;
}

int GnpController::visit(int node) {
  const int subs = m_subNodes;
  if (subs == 1) return 0;
  double* q = m_individual.q.data() + static_cast<std::size_t>(node * subs);
  int sub = 0;
  if (m_rng.uniform01() < m_learning.epsilon) {
    sub = static_cast<int>(m_rng.below(static_cast<std::uint64_t>(subs)));
  } else {
    for (int s = 1; s < subs; ++s) {
      if (q[s] > q[sub]) sub = s;
    }
  }
  if (m_learning.learn && m_lastNode >= 0) {  // SARSA on (previous node, its sub-node) → (node, sub)
    double& prev = m_individual.q[static_cast<std::size_t>(m_lastNode * subs + m_lastSub)];
    const double delta = m_pendingReward + m_learning.gamma * q[sub] - prev;
    if (!(std::abs(delta) <= kDivergedMagnitude)) {
      throw LearningDiverged("GNP-RL diverged at node " + std::to_string(m_lastNode) + " (alpha " + std::to_string(m_learning.alpha) +
                             ", gamma " + std::to_string(m_learning.gamma) + ")");
    }
    prev += m_learning.alpha * delta;
  }
  m_pendingReward = 0.0;
  m_lastNode = node;
  m_lastSub = sub;
  return sub;
}

int GnpController::judge(const CompiledNode& n, const Observation& o) {
  if (n.judge == Judge::NearWall) return o.wallDistanceCm < n.value ? wallNumber(o.nearestWall) : 0;
  const double x = observationValue(o, n.input);  // fuzzy: step() judges the crisp ones inline
  const JudgmentFunction& j = m_library->judgments()[static_cast<std::size_t>(n.function)];
  // Fuzzy judgment (Mabu 2011): P(branch) ∝ the degree of its term. Degrees that are all 0
  // (outside every term) fall back to the term of largest degree, the first.
  std::array<double, LinguisticVariable::kMaxTerms> degrees{};
  j.fuzzy->fuzzify(x, degrees);
  const int terms = j.fuzzy->size();
  double total = 0.0;
  for (int i = 0; i < terms; ++i) total += degrees[static_cast<std::size_t>(i)];
  if (!(total > 0.0)) return 0;
  double pick = m_rng.uniform01() * total;
  for (int i = 0; i < terms - 1; ++i) {
    pick -= degrees[static_cast<std::size_t>(i)];
    if (pick < 0.0) return i;
  }
  return terms - 1;
}

void GnpController::processOther(const CompiledNode& n, const Observation& o) {
  const auto f = static_cast<std::size_t>(n.function);
  const ProcessingFunction& p = m_library->processing()[f];
  switch (p.kind) {
    case ActionKind::Turn:
    case ActionKind::SetSpeed: break;  // process()'s
    case ActionKind::SpeedTable: m_drive.speed = desiredSpeedForDistance(o.ballDistanceCm); break;
    case ActionKind::Controller: {
      const Drive d = toDrive(m_controllers[f]->act(o), m_wheelSeparationCm);
      m_drive.turnDeg = d.turnDeg;
      if (!p.steeringOnly) m_drive.speed = d.speed;
      break;
    }
    case ActionKind::AvoidWall: {
      const double error = normalizeDeg180(m_targetHeadingDeg - o.robotHeadingDeg);  // positive: turn left
      m_drive.turnDeg = std::clamp(error, -n.value, n.value);
      break;
    }
  }
}

inline void GnpController::process(int node, const CompiledNode& n, const Observation& o) {
  switch (n.action) {  // the plain functions here, the others out of line
    case ActionKind::Turn: m_drive.turnDeg += n.value; break;
    case ActionKind::SetSpeed: m_drive.speed = n.value; break;
    default: processOther(n, o);
  }
  m_inCharge = node;
  m_actedFunction = n.function;
  m_avoidanceActed = n.action == ActionKind::AvoidWall;
}

inline int GnpController::step(const Observation& o) {
  const int node = m_current;
  const int sub = m_subNodes == 1 ? 0 : visit(node);
  ++m_transitions;
  const CompiledNode& n = compiled(node, sub);
  if (n.kind == NodeKind::Judgment) {
    int branch = 0;
    if (n.judge == Judge::Crisp) {  // the usual judgment, inline
      const double x = observationValue(o, n.input);
      while (branch < n.thresholdCount && x >= n.thresholds[branch]) ++branch;
    } else {
      branch = judge(n, o);
    }
    m_current = connection(n, branch);
  } else {
    // The node takes charge: for its execution steps (ExecutionTime), and an avoidance node
    // with the heading it turns to from now on.
    m_remaining = n.executionSteps - 1;
    if (n.action == ActionKind::AvoidWall) {
      const Wall wall = m_library->processing()[static_cast<std::size_t>(n.function)].wall;
      m_targetHeadingDeg = avoidanceHeadingDeg(wall, o.wallAngle(wall));
    }
    process(node, n, o);
    m_chargeSub = sub;
    m_current = connection(n, 0);
  }
  return sub;
}

WheelCommand GnpController::act(const Observation& o) {
  if (!m_speedKnown) {  // a robot keeps its speed until a node sets another
    m_drive.speed = o.robotSpeed;
    m_speedKnown = true;
    // Before any node has commanded, "the previous command" of a step that passes (a judgment
    // cycle hit max_judgments) is to carry on as the robot moves: straight on at its speed.
    m_command = toWheels(Drive{0.0, m_drive.speed}, m_wheelSeparationCm);
  }
  m_drive.turnDeg = 0.0;
  m_actedFunction = -1;
  m_avoidanceActed = false;
  const TimeConfig& time = m_library->time();
  if (time.model == TimeModel::Budget) {
    // Nodes run while the step's budget allows; the rest carries on from the current node.
    for (int used = 0;;) {
      const int cost = compiled(m_current, 0).kind == NodeKind::Judgment ? time.judgmentCost : time.processingCost;
      if (used + cost > time.budget) break;
      used += cost;
      step(o);
    }
  } else if (m_remaining > 0) {  // the processing node in charge runs for its steps
    --m_remaining;
    process(m_inCharge, compiled(m_inCharge, m_chargeSub), o);
  } else {
    for (int judgments = 0;;) {
      const int node = m_current;
      if (compiled(node, 0).kind == NodeKind::Processing) {
        step(o);
        break;
      }
      if (judgments == time.maxJudgments) {  // the step passes with the previous command
        switch (time.judgmentCycle) {
          case JudgmentCycle::RepeatCommand: break;
          case JudgmentCycle::StraightOn: m_command = toWheels(Drive{0.0, m_drive.speed}, m_wheelSeparationCm); break;
          case JudgmentCycle::StandStill: m_command = WheelCommand{}; break;
        }
        return m_command;
      }
      ++judgments;
      step(o);
    }
  }
  m_command = toWheels(m_drive, m_wheelSeparationCm);
  return m_command;
}

void GnpController::learn(const Transition& t) {
  m_pendingReward += t.reward;
  if (t.terminated && m_learning.learn && m_lastNode >= 0 && m_subNodes > 1) {
    double& prev = m_individual.q[static_cast<std::size_t>(m_lastNode * m_subNodes + m_lastSub)];
    prev += m_learning.alpha * (m_pendingReward - prev);  // no bootstrap past the end of the task
    m_pendingReward = 0.0;
    m_lastNode = -1;
  }
  // In the held-out tests, the step a controller node commanded is its experience (a trained
  // Fuzzy-RL node with test_learn learns online, thesis §5.3.2). While the GNP evolves the
  // embedded controllers learn nothing: each workspace's controller runs many individuals.
  if (m_testing && m_actedFunction >= 0) {
    const auto f = static_cast<std::size_t>(m_actedFunction);
    if (m_library->processing()[f].kind == ActionKind::Controller) m_controllers[f]->learn(t);
  }
}

}  // namespace gnplab::gnp
