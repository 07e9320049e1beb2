#include "tools/scenario/scenario.hpp"

#include "render/picture_config.hpp"
#if GNPLAB_WITH_RENDER
#include "render/offscreen_context.hpp"
#include "render/font.hpp"
#include "render/trace_image.hpp"
#endif

#include <algorithm>
#include <filesystem>
#include <limits>

#include "tools/scenario/config_node.hpp"
#include "tools/scenario/fuzzy_config.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab {

namespace {

constexpr double kHuge = 1e9;

Field readField(const ConfigNode& n) {
  Field f;
  f.widthCm = n.number("width_cm", f.widthCm, 20.0, 10000.0);
  f.heightCm = n.number("height_cm", f.heightCm, 20.0, 10000.0);
  f.robotSizeCm = n.number("robot_size_cm", f.robotSizeCm, 1.0, 50.0);
  f.ballDiameterCm = n.number("ball_diameter_cm", f.ballDiameterCm, 0.5, 50.0);
  f.wheelSeparationCm = n.number("wheel_separation_cm", f.wheelSeparationCm, 0.5, f.robotSizeCm);
  f.maxWheelSpeed = n.number("max_wheel_speed", f.maxWheelSpeed, 0.01, 100.0);
  f.collisionRearmCm = n.number("collision_rearm_cm", f.collisionRearmCm, 0.0, 100.0);
  if (f.robotSizeCm * 2 > std::min(f.widthCm, f.heightCm)) n.fail("robot_size_cm", "the robot does not fit the pitch");
  if (f.ballDiameterCm * 2 > std::min(f.widthCm, f.heightCm)) n.fail("ball_diameter_cm", "the ball does not fit the pitch");
  n.finish();
  return f;
}

KinematicConfig readKinematic(const ConfigNode& n) {
  KinematicConfig k;
  k.motion = n.choice("motion", k.motion, kKinematicMotionNames);
  k.ballDamping = n.number("ball_damping", k.ballDamping, 0.0, 1.0);
  k.kickFactor = n.number("kick_factor", k.kickFactor, 0.0, 10.0);
  k.ballRestitution = n.number("ball_restitution", k.ballRestitution, 0.0, 1.0);
  k.ballStopSpeed = n.number("ball_stop_speed", k.ballStopSpeed, 0.0, 10.0);
  k.speedAccelerationLimit = n.number("speed_acceleration_limit", k.speedAccelerationLimit, 0.0, 10.0);
  k.turnAccelerationLimitDeg = n.number("turn_acceleration_limit_deg", k.turnAccelerationLimitDeg, 0.0, 360.0);
  n.finish();
  return k;
}

Box2DConfig readBox2D(const ConfigNode& n) {
  Box2DConfig b;
  b.cmPerUnit = n.number("cm_per_unit", b.cmPerUnit, 2.0, 20.0);  // Box2D wants moving bodies of 0.1–10 units
  b.stepSeconds = n.number("step_seconds", b.stepSeconds, 1e-4, 1.0);
  b.subSteps = static_cast<int>(n.integer("sub_steps", b.subSteps, 1, 100));
  b.velocityIterations = static_cast<int>(n.integer("velocity_iterations", b.velocityIterations, 1, 100));
  b.positionIterations = static_cast<int>(n.integer("position_iterations", b.positionIterations, 1, 100));
  b.robotMassKg = n.number("robot_mass_kg", b.robotMassKg, 1e-3, 100.0);
  b.ballMassKg = n.number("ball_mass_kg", b.ballMassKg, 1e-4, 100.0);
  b.wheelMaxForceN = n.number("wheel_max_force_n", b.wheelMaxForceN, 1e-3, 1000.0);
  b.tyreFriction = n.number("tyre_friction", b.tyreFriction, 0.0, 10.0);
  b.ballLinearDamping = n.number("ball_linear_damping", b.ballLinearDamping, 0.0, 100.0);
  b.ballRestitution = n.number("ball_restitution", b.ballRestitution, 0.0, 1.0);
  b.robotRestitution = n.number("robot_restitution", b.robotRestitution, 0.0, 1.0);
  b.contactFriction = n.number("contact_friction", b.contactFriction, 0.0, 10.0);
  n.finish();
  return b;
}

WorldConfig readWorld(const ConfigNode& n, const ConfigNode& fieldNode) {
  WorldConfig w;
  w.backend = n.choice("backend", w.backend, kBackendNames);
  w.kinematic = readKinematic(n.map("kinematic"));
  w.box2d = readBox2D(n.map("box2d"));
  n.finish();
  w.field = readField(fieldNode);
  return w;
}

/// The robot and ball of a start state (the keys `robot` and `ball` of n).
StartState readStartState(const ConfigNode& n, const Field& f) {
  StartState s;
  const ConfigNode robot = n.map("robot");
  const double rm = f.robotHalfCm();
  s.robotPosition.x() = robot.number("x", s.robotPosition.x(), rm, f.widthCm - rm);
  s.robotPosition.y() = robot.number("y", s.robotPosition.y(), rm, f.heightCm - rm);
  s.robotHeadingDeg = robot.number("heading_deg", s.robotHeadingDeg, -360.0, 360.0);
  s.robotSpeed = robot.number("speed", s.robotSpeed, -f.maxWheelSpeed, f.maxWheelSpeed);
  robot.finish();
  const ConfigNode ball = n.map("ball");
  const double br = f.ballRadiusCm();
  s.ballPosition.x() = ball.number("x", s.ballPosition.x(), br, f.widthCm - br);
  s.ballPosition.y() = ball.number("y", s.ballPosition.y(), br, f.heightCm - br);
  s.ballVelocity.x() = ball.number("vx", s.ballVelocity.x(), -30.0, 30.0);
  s.ballVelocity.y() = ball.number("vy", s.ballVelocity.y(), -30.0, 30.0);
  ball.finish();
  return s;
}

/// A name that can be part of a file name.
void checkEnvironmentName(const ConfigNode& n, const std::string& name) {
  const bool ok = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!ok) n.fail("name", "expected 1 to 64 letters, digits, '_' or '-' (it names output files)");
}

/// One environment: {name, robot, ball, steps}.
Environment readEnvironment(const ConfigNode& n, const Field& f, const std::string& fallbackName, long defaultSteps,
                            const ScenarioOverrides& overrides) {
  Environment e;
  e.name = n.text("name", fallbackName);
  checkEnvironmentName(n, e.name);
  e.start = readStartState(n, f);
  if (overrides.steps) n.set("steps", std::to_string(*overrides.steps));
  e.steps = n.integer("steps", defaultSteps, 1, kMaxSteps);
  n.finish();
  return e;
}

std::vector<Environment> readEnvironmentList(const ConfigNode& task, std::string_view key, const Field& f,
                                             std::string_view prefix, long defaultSteps, const ScenarioOverrides& overrides) {
  std::vector<Environment> out;
  const std::vector<ConfigNode> items = task.sequence(key);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].isMap()) items[i].failHere("expected a mapping {name, robot, ball, steps}");
    out.push_back(readEnvironment(items[i], f, std::string(prefix) + std::to_string(i + 1), defaultSteps, overrides));
  }
  if (task.has(key) && out.empty()) task.fail(key, "expected at least one environment");
  return out;
}

TerminationRule readTermination(const ConfigNode& task) {
  TerminationRule rule;
  for (const ConfigNode& item : task.sequence("termination")) {
    if (!item.isMap()) item.failHere("expected a mapping {rule, distance_cm}");
    TerminationCondition c;
    item.require("rule");
    c.kind = item.choice("rule", c.kind, kTerminationNames);
    c.distanceCm = item.number("distance_cm", defaultTerminationDistanceCm(c.kind), 0.0, 1e6);
    item.finish();
    rule.any.push_back(c);
  }
  return rule;
}

/// The task of a version-2 file (the environments come from `start` when it has none).
TaskConfig readTask(const ConfigNode& root, int version, const Field& f, long defaultSteps, const ScenarioOverrides& overrides) {
  TaskConfig t;
  const ConfigNode task = root.map("task");
  t.reward.kind = task.choice("reward", RewardKind::None, kRewardNames);
  t.testReward = task.flag("test_reward", t.testReward);
  if (version < 2) {
    for (const char* key : {"environments", "random_environments", "termination", "ball_placement", "test_environments",
                            "random_test_environments"}) {
      if (task.has(key)) task.fail(key, "needs scenario format version 2 (write 'version: 2')");
    }
  }
  t.termination = readTermination(task);
  if (task.has("ball_placement")) {
    const ConfigNode b = task.map("ball_placement");
    b.require("rule");
    t.ballPlacement.kind = b.choice("rule", t.ballPlacement.kind, kBallPlacementNames);
    t.ballPlacement.reachDistanceCm = b.number("distance_cm", t.ballPlacement.reachDistanceCm, 0.0, 1e6);
    t.ballPlacement.minSeparationCm = b.number("min_separation_cm", t.ballPlacement.minSeparationCm, 0.0, 1e6);
    t.ballPlacement.appliesTo = b.choice("applies_to", t.ballPlacement.appliesTo, kEpisodeSelectionNames);
    t.ballPlacement.bandCm = b.number("band_cm", t.ballPlacement.bandCm, f.ballRadiusCm(), std::min(f.widthCm, f.heightCm) / 2);
    b.finish();
  }
  t.environments = readEnvironmentList(task, "environments", f, "env", defaultSteps, overrides);
  const auto readRandom = [&](std::string_view key, std::string_view prefix, std::vector<Environment>& into) {
    if (!task.has(key)) return;
    const ConfigNode r = task.map(key);
    const int count = static_cast<int>(r.integer("count", 10, 1, 10'000));
    const auto seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, static_cast<long long>(kMaxSeed)));
    if (overrides.steps) r.set("steps", std::to_string(*overrides.steps));
    const long steps = r.integer("steps", defaultSteps, 1, kMaxSteps);
    const double speed = r.number("robot_speed", 0.0, -f.maxWheelSpeed, f.maxWheelSpeed);
    r.finish();
    for (Environment& e : randomEnvironments(f, count, seed, steps, prefix)) {
      e.start.robotSpeed = speed;
      into.push_back(std::move(e));
    }
  };
  readRandom("random_environments", "start", t.environments);
  if (t.environments.empty()) {
    Environment e;
    e.name = "start";
    const ConfigNode start = root.map("start");
    e.start = readStartState(start, f);
    start.finish();
    e.steps = defaultSteps;
    t.environments.push_back(e);
  } else if (root.has("start")) {
    root.fail("start", "give either start or task.environments, not both");
  }
  t.testEnvironments = readEnvironmentList(task, "test_environments", f, "test", defaultSteps, overrides);
  readRandom("random_test_environments", "random", t.testEnvironments);
  task.finish();
  const auto unique = [&](const std::vector<Environment>& list, std::string_view key) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (list[i].name == list[j].name) task.fail(key, "two environments are named '" + list[i].name + "'");
      }
    }
  };
  unique(t.environments, "environments");
  unique(t.testEnvironments, "test_environments");
  return t;
}

/// The most windows an episode may have: windows are kept in memory for the plots.
constexpr long kMaxWindows = 100'000;

MetricsConfig readMetrics(const ConfigNode& n, const TaskConfig& task, bool stepsOverridden, std::vector<std::string>& warnings) {
  MetricsConfig m;
  m.wallCloseCm = n.number("wall_close_cm", m.wallCloseCm, 0.0, kHuge);
  m.inChargeNearWallCm = n.number("in_charge_near_wall_cm", m.wallCloseCm, 0.0, kHuge);
  m.speedTolerance = n.number("speed_tolerance", m.speedTolerance, 0.0, kHuge);
  long shortest = kMaxSteps, longest = 1;
  for (const Environment& e : task.environments) {
    shortest = std::min(shortest, e.steps);
    longest = std::max(longest, e.steps);
  }
  m.windowSteps = n.integer("window_steps", m.windowSteps, 0, kMaxSteps);
  if (m.windowSteps > longest) {
    warnings.push_back(n.location("window_steps") + ": warning: metrics.window_steps: " + std::to_string(m.windowSteps) +
                       " is longer than every training environment (the longest has " + std::to_string(longest) +
                       " steps): there are no windows to report or plot");
  }
  if (m.windowSteps > 0 && longest / m.windowSteps > kMaxWindows) {
    n.fail("window_steps", "gives " + std::to_string(longest / m.windowSteps) + " windows over " + std::to_string(longest) +
                               " steps; at most " + std::to_string(kMaxWindows) + " (choose a longer window)");
  }
  m.lateFromStep = n.integer("late_from_step", m.lateFromStep, 0, kMaxSteps);
  if (m.lateFromStep > shortest) {
    n.fail("late_from_step", "is after the last step of a training environment (the shortest has " + std::to_string(shortest) +
                                 " steps" + (stepsOverridden ? ", set by --steps" : "") + "): its late span would be empty");
  }
  m.reachDistanceCm = n.number("reach_distance_cm", m.reachDistanceCm, 0.0, 1e6);
  n.finish();
  return m;
}

OutputConfig readOutput(const ConfigNode& n) {
  OutputConfig o;
  o.summaryJson = n.flag("summary_json", o.summaryJson);
  o.traceCsv = n.flag("trace_csv", o.traceCsv);
  o.tracePng = n.flag("trace_png", o.tracePng);
  o.windowPlot = n.flag("window_plot", o.windowPlot);
  o.testTraceImages = n.flag("test_trace_images", o.testTraceImages);
  o.replay = n.flag("replay", o.replay);
  o.fitnessTop3 = n.choice("fitness_plot", o.fitnessTop3, kFitnessPlotNames);
  n.finish();
  return o;
}

RenderConfig readRender(const ConfigNode& n) {
  RenderConfig r;
  TraceImageConfig& t = r.trace;
  t.pxPerCm = n.number("px_per_cm", t.pxPerCm, 0.5, 100.0);
  t.widthPx = static_cast<int>(n.integer("width_px", 0, 0, kMaxImageSide));
  if (t.widthPx > 0 && t.widthPx < 200) n.fail("width_px", "expected 0 (use px_per_cm) or at least 200 pixels");
  t.dotRadiusPx = n.number("dot_radius_px", t.dotRadiusPx, 0.25, 50.0);
  t.dotEvery = static_cast<int>(n.integer("dot_every", t.dotEvery, 1, 1'000'000));
  t.grid = n.flag("grid", t.grid);
  t.startMarkers = n.flag("start_markers", t.startMarkers);
  t.finalPose = n.flag("final_pose", t.finalPose);
  r.plot.widthPx = static_cast<int>(n.integer("plot_width_px", r.plot.widthPx, 200, kMaxImageSide));
  r.plot.heightPx = static_cast<int>(n.integer("plot_height_px", r.plot.heightPx, 150, kMaxImageSide));
  r.format = n.choice("format", r.format, kPictureFormatNames);
  n.finish();
  return r;
}

EvolutionSettings readEvolution(const ConfigNode& n, const Scenario& s) {
  EvolutionSettings e;
  evolution::EvolutionConfig& g = e.generation;
  g.generations = static_cast<int>(n.integer("generations", g.generations, 1, 1'000'000));
  g.elites = static_cast<int>(n.integer("elites", g.elites, 0, 100'000));
  g.mutants = static_cast<int>(n.integer("mutants", g.mutants, 0, 100'000));
  g.crossovers = static_cast<int>(n.integer("crossovers", g.crossovers, 0, 100'000));
  if (g.islandSize() < 2) n.failHere("the population (elites + mutants + crossovers) needs at least 2 individuals");
  if (g.elites >= g.islandSize()) n.fail("elites", "leaves no room for offspring: give some mutants or crossovers");
  g.tournament = static_cast<int>(n.integer("tournament", g.tournament, 1, g.islandSize()));
  g.mutationProbability = n.number("mutation_probability", g.mutationProbability, 0.0, 1.0);
  g.crossoverProbability = n.number("crossover_probability", g.crossoverProbability, 0.0, 1.0);
  g.inheritValues = n.flag("inherit_values", g.inheritValues);
  g.reevaluateElites = n.flag("reevaluate_elites", g.reevaluateElites);
  if (n.has("hill_climbing")) {
    const ConfigNode h = n.map("hill_climbing");
    g.hillClimbEvery = static_cast<int>(h.integer("every", 5, 0, 1'000'000));
    g.hillClimbSchedule = h.choice("schedule", g.hillClimbSchedule, evolution::kHillClimbScheduleNames);
    g.hillClimbElites = static_cast<int>(h.integer("elites", g.hillClimbElites, 1, g.islandSize()));
    g.hillClimbSkipUnused = h.flag("skip_unused", g.hillClimbSkipUnused);
    g.hillClimbDistinct = h.flag("distinct", g.hillClimbDistinct);
    h.finish();
  }
  if (n.has("islands")) {
    const ConfigNode i = n.map("islands");
    evolution::IslandConfig& islands = g.islands;
    islands.count = static_cast<int>(i.integer("count", islands.count, 1, 1'000));
    islands.migrationEvery = static_cast<int>(i.integer("migration_every", islands.migrationEvery, 0, 1'000'000));
    islands.migrants = static_cast<int>(i.integer("migrants", islands.migrants, 0, g.islandSize() - 1));
    islands.topology = i.choice("topology", islands.topology, evolution::kIslandTopologyNames);
    i.finish();
  }
  if (n.has("evolve_nodes")) {
    // The thesis's future work (chapter 6): the node list evolves too (evolution/node_operators.hpp).
    const ConfigNode v = n.map("evolve_nodes");
    evolution::StructureConfig& st = g.structure;
    st.minNodes = static_cast<int>(v.integer("min_nodes", st.minNodes, 2, 10'000));
    st.maxNodes = static_cast<int>(v.integer("max_nodes", st.maxNodes, st.minNodes, 10'000));
    st.initialNodes = static_cast<int>(v.integer("initial_nodes", st.initialNodes, 0, st.maxNodes));
    if (st.initialNodes > 0 && st.initialNodes < st.minNodes) v.fail("initial_nodes", "is below min_nodes (0: the scenario's node list)");
    st.addProbability = v.number("add_probability", st.addProbability, 0.0, 1.0);
    st.deleteProbability = v.number("delete_probability", st.deleteProbability, 0.0, 1.0);
    st.attributeProbability = v.number("attribute_probability", st.attributeProbability, 0.0, 1.0);
    st.functionProbability = v.number("function_probability", st.functionProbability, 0.0, 1.0);
    st.sizeObjective = v.flag("size_objective", st.sizeObjective);
    st.hillClimbAttributes = v.flag("hill_climb_attributes", st.hillClimbAttributes);
    if (st.hillClimbAttributes && g.hillClimbEvery <= 0) v.fail("hill_climb_attributes", "needs hill_climbing (every > 0)");
    evolution::AttributeBounds& b = st.bounds;
    b.maxSpeed = s.world.field.maxWheelSpeed;
    const ConfigNode bn = v.map("bounds");
    b.maxExecutionSteps = static_cast<int>(bn.integer("max_execution_steps", b.maxExecutionSteps, 1, 1000));
    b.thresholdSd = bn.number("threshold_sd", b.thresholdSd, 0.0, 1e6);
    b.thresholdRange = bn.number("threshold_range", b.thresholdRange, 0.0, 1e6);
    b.turnSd = bn.number("turn_sd", b.turnSd, 0.0, 180.0);
    b.maxTurnDeg = bn.number("turn_limit_deg", b.maxTurnDeg, 1.0, 180.0);
    b.speedSd = bn.number("speed_sd", b.speedSd, 0.0, 100.0);
    b.maxSpeed = bn.number("speed_limit", b.maxSpeed, 0.0, s.world.field.maxWheelSpeed);
    bn.finish();
    if (!st.evolvesNodes()) v.failHere("evolves nothing: give initial_nodes, a probability, size_objective or hill_climb_attributes");
    if (s.controller.gnp && s.controller.gnp->library->subNodes() != 1) v.failHere("the node list evolves for plain GNP only (controller.sub_nodes: 1)");
    if (const int size = s.controller.gnp ? s.controller.gnp->library->size() : 0;
        st.initialNodes == 0 && s.controller.gnp && (size < st.minNodes || size > st.maxNodes)) {
      v.failHere("the scenario's node list has " + std::to_string(size) + " nodes, outside min_nodes " + std::to_string(st.minNodes) +
                 " to max_nodes " + std::to_string(st.maxNodes) + " (or give initial_nodes)");
    }
    v.finish();
  }
  e.threads = static_cast<int>(n.integer("threads", e.threads, 0, 256));
  e.evaluationCache = n.flag("evaluation_cache", e.evaluationCache);
  const ConfigNode f = n.map("fitness");
  e.fitness.kind = f.choice("name", e.fitness.kind, evolution::kFitnessNames);
  if (e.fitness.kind != evolution::FitnessKind::BallPursuitSpeed) {
    for (const char* key : {"speed_step_weight", "closer_cm_weight", "steps_left_weight"}) {
      if (f.has(key)) f.fail(key, "only ball_pursuit_speed takes weights: walls_pursuit_speed is Pseudo code 13's numbers");
    }
  }
  if (e.fitness.kind != evolution::FitnessKind::WallsPursuitSpeed) {
    for (const char* key : {"penalties", "avoidance_reward", "score_judgment_cycles", "smoothness"}) {
      if (f.has(key)) f.fail(key, "only walls_pursuit_speed takes it (the §5.3.3 variants of Pseudo code 13)");
    }
  } else {
    e.fitness.penalties = f.flag("penalties", e.fitness.penalties);
    e.fitness.scoreJudgmentCycles = f.flag("score_judgment_cycles", e.fitness.scoreJudgmentCycles);
    // A robot that moves in a judgment cycle must be scored there, or evolution parks it at a wall.
    if (const gnp::TimeConfig* time = s.controller.gnp ? &s.controller.gnp->library->time() : nullptr;
        !e.fitness.scoreJudgmentCycles && time &&
        (time->model != gnp::TimeModel::ExecutionTime || time->judgmentCycle != gnp::JudgmentCycle::StandStill)) {
      f.fail("score_judgment_cycles", "false needs controller.time: {model: execution_time, judgment_cycle: stand_still} (Appendix B's "
                                      "code: the robot stands still in a step spent in judgments); a robot that moves in such a step "
                                      "must be scored there");
    }
    e.fitness.avoidanceReward = f.number("avoidance_reward", e.fitness.avoidanceReward, -kHuge, kHuge);
    if (f.has("smoothness")) {  // [ours] smooth wall avoidance, the thesis's future work
      const ConfigNode sm = f.map("smoothness");
      e.fitness.smoothHeadingWeight = sm.number("heading_weight", e.fitness.smoothHeadingWeight, 0.0, kHuge);
      e.fitness.smoothTurnChangeWeight = sm.number("turn_change_weight", e.fitness.smoothTurnChangeWeight, 0.0, kHuge);
      e.fitness.smoothNearWallCm = sm.number("near_wall_cm", e.fitness.smoothNearWallCm, 0.0, 1e6);
      sm.finish();
    }
  }
  if (e.fitness.kind == evolution::FitnessKind::BallPursuitSpeed) {
    e.fitness.speedStepWeight = f.number("speed_step_weight", e.fitness.speedStepWeight, -kHuge, kHuge);
    e.fitness.closerCmWeight = f.number("closer_cm_weight", e.fitness.closerCmWeight, -kHuge, kHuge);
    e.fitness.stepsLeftWeight = f.number("steps_left_weight", e.fitness.stepsLeftWeight, -kHuge, kHuge);
  }
  e.fitness.speedTolerance = s.metrics.speedTolerance;
  e.fitness.reachDistanceCm = s.metrics.reachDistanceCm;
  f.finish();
  const ConfigNode c = n.map("choose");
  e.top = static_cast<int>(c.integer("top", e.top, 1, g.populationSize()));
  e.choose = c.choice("by", e.choose, kChoiceMeasureNames);
  c.finish();
  n.finish();
  return e;
}

Scenario readScenario(const ConfigNode& root, const std::string& source, const ScenarioOverrides& overrides,
                      const ControllerRegistry& registry) {
  Scenario s;
  s.sourcePath = source;
  root.require("version");
  const long long version = root.integer("version", kScenarioFormatVersion, 0, 1000);
  if (version < 1 || version > kScenarioFormatVersion) {
    root.fail("version", "this gnplab reads scenario format versions 1 to " + std::to_string(kScenarioFormatVersion) +
                             ", the file has version " + std::to_string(version));
  }
  s.formatVersion = static_cast<int>(version);
  // Overrides go into the document, so that they are checked like the keys they replace and
  // appear in the resolved scenario.
  const ConfigNode run = root.map("run");
  if (overrides.seed) run.set("seed", std::to_string(*overrides.seed));
  if (overrides.steps) run.set("steps", std::to_string(*overrides.steps));
  if (overrides.backend) root.map("world").set("backend", std::string(backendName(*overrides.backend)));
  if (overrides.format) root.map("render").set("format", std::string(enumName(kPictureFormatNames, *overrides.format)));

  s.name = root.label("name", messageText(std::filesystem::path(source).stem().string(), 200));
  s.description = root.text("description", "");
  s.world = readWorld(root.map("world"), root.map("field"));
  const long steps = run.integer("steps", 1000, 1, kMaxSteps);
  s.seed = static_cast<std::uint64_t>(run.integer("seed", static_cast<long long>(s.seed), 0, static_cast<long long>(kMaxSeed)));
  run.finish();
  s.task = readTask(root, s.formatVersion, s.world.field, steps, overrides);
  s.controller = registry.read(root.map("controller"), ControllerContext{registry, s.world.field, source, &s.inputs});
  s.metrics = readMetrics(root.map("metrics"), s.task, overrides.steps.has_value(), s.warnings);
  s.output = readOutput(root.map("output"));
  s.render = readRender(root.map("render"));
  if (root.has("evolution")) {
    if (!s.controller.gnp) root.map("controller").fail("type", "evolution evolves a GNP: the controller must be of type gnp");
    if (s.task.testEnvironments.empty()) {
      root.map("task").fail("test_environments", "an evolution run chooses its individual on held-out test environments: give "
                                                 "test_environments or random_test_environments");
    }
    s.evolution = readEvolution(root.map("evolution"), s);
    if (const int edges = s.controller.gnp->library->connectionCount(); edges > kMaxDrawnEdges) {
      s.warnings.push_back(root.map("controller").location("judgments") + ": warning: controller: the node list has " + std::to_string(edges) +
                           " connections, more than the " + std::to_string(kMaxDrawnEdges) +
                           " a graph picture is drawn with (Graphviz's layout time grows fast with them), so individual.png is not "
                           "drawn; individual.dot is written");
    }
    // How many threads evaluate is how the run runs, not what it computes: the resolved scenario
    // keeps the file's value, summary.json's `execution` says what was used.
    if (overrides.threads) s.evolution->threads = *overrides.threads;
  }
#if GNPLAB_WITH_RENDER  // a gnplab built without pictures draws none: nothing to warn of
  if (s.output.tracePng && figureFontFound()) {  // without the font, the run says so when it draws
    // The image as the run draws it, its caption included (it can take a line of its own).
    TraceImageConfig image = s.render.trace;
    const std::size_t layers = shownLayers(s.task.environments.size()).size();
    image.caption = traceCaption(s, totalSteps(s.task), layers, s.task.environments.size());
    const TraceImageLayout layout(s.world.field, image, static_cast<int>(layers));
    if (const std::string cost = imageCost(layout.width(), layout.height()); !cost.empty() && std::max(layout.width(), layout.height()) <= OffscreenContext::kMaxSide) {
      s.warnings.push_back(root.map("render").location("px_per_cm") + ": warning: render: trace.png " + cost);
    }
    if (std::max(layout.width(), layout.height()) > OffscreenContext::kMaxSide) {
      s.warnings.push_back(root.map("render").location("px_per_cm") + ": warning: render.px_per_cm: the trace image would be " +
                           std::to_string(layout.width()) + " x " + std::to_string(layout.height()) +
                           " px, beyond the off-screen renderer's limit of " + std::to_string(OffscreenContext::kMaxSide) +
                           " px, so trace.png cannot be drawn (lower render.px_per_cm, or set render.width_px)");
    }
  }
#endif
  root.finish();
  s.resolvedYaml = "# gnplab " + std::string(kGnplabVersion) + ": " + source +
                   " with every default filled in; gnplab run this file to repeat the run\n" + root.emit();
  return s;
}

}  // namespace

Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides, const ControllerRegistry& registry) {
  return readScenario(ConfigNode::loadFile(path), path, overrides, registry);
}

Scenario parseScenario(const std::string& text, const std::string& displayName, const ScenarioOverrides& overrides,
                       const ControllerRegistry& registry) {
  return readScenario(ConfigNode::loadString(text, displayName), displayName, overrides, registry);
}

Scenario withOverrides(const Scenario& scenario, const ScenarioOverrides& overrides, const ControllerRegistry& registry) {
  Scenario s = parseScenario(scenario.resolvedYaml, scenario.sourcePath, overrides, registry);
  if (!overrides.threads && s.evolution && scenario.evolution) s.evolution->threads = scenario.evolution->threads;
  return s;
}

std::string traceCaption(const Scenario& scenario, long steps, std::size_t drawn, std::size_t episodes, bool test) {
  std::string caption = scenario.name + " | " + std::string(backendName(scenario.world.backend)) + " | " + scenario.controller.type +
                        " | seed " + std::to_string(scenario.seed) + " | " + std::to_string(steps) + " steps";
  if (test) caption += " | held-out tests";
  if (drawn < episodes) caption += " | " + std::to_string(drawn) + " of " + std::to_string(episodes) + " episodes drawn";
  return caption;
}

long totalSteps(const TaskConfig& task) {
  long n = 0;
  for (const Environment& e : task.environments) n += e.steps;
  return n;
}

}  // namespace gnplab
