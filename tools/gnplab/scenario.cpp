#include "tools/gnplab/scenario.hpp"

#include <filesystem>
#include <limits>

#include "tools/gnplab/config_node.hpp"
#include "tools/gnplab/fuzzy_config.hpp"
#include "tools/gnplab/q_table_file.hpp"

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
  if (f.robotSizeCm * 2 > std::min(f.widthCm, f.heightCm)) n.fail("robot_size_cm", "the robot does not fit the pitch");
  n.finish();
  return f;
}

KinematicParams readKinematic(const ConfigNode& n) {
  KinematicParams k;
  k.motion = n.choice("motion", "euler", {"euler", "arc"}) == "arc" ? KinematicMotion::Arc : KinematicMotion::Euler;
  k.ballDamping = n.number("ball_damping", k.ballDamping, 0.0, 1.0);
  k.kickFactor = n.number("kick_factor", k.kickFactor, 0.0, 10.0);
  k.ballRestitution = n.number("ball_restitution", k.ballRestitution, 0.0, 1.0);
  k.ballStopSpeed = n.number("ball_stop_speed", k.ballStopSpeed, 0.0, 10.0);
  n.finish();
  return k;
}

Box2DParams readBox2D(const ConfigNode& n) {
  Box2DParams b;
  b.cmPerUnit = n.number("cm_per_unit", b.cmPerUnit, 0.1, 1000.0);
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
  w.backend = *parseBackend(n.choice("backend", "kinematic", {"kinematic", "box2d"}));
  w.kinematic = readKinematic(n.map("kinematic"));
  w.box2d = readBox2D(n.map("box2d"));
  n.finish();
  w.field = readField(fieldNode);
  return w;
}

StartState readStart(const ConfigNode& n, const Field& f) {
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
  s.ballVelocity.x() = ball.number("vx", s.ballVelocity.x(), -50.0, 50.0);
  s.ballVelocity.y() = ball.number("vy", s.ballVelocity.y(), -50.0, 50.0);
  ball.finish();
  n.finish();
  return s;
}

WiredFuzzySystem readWiredFuzzySystem(const ConfigNode& parent, std::string_view key) {
  parent.require(key);
  const ConfigNode n = parent.map(key);
  FuzzySystem system = readFuzzySystem(n, std::string(key));
  try {
    return WiredFuzzySystem(std::move(system));
  } catch (const std::invalid_argument& e) {
    n.fail("inputs", e.what());
  }
}

void readFuzzyRl(const ConfigNode& n, const Field& f, const std::string& source, ControllerSpec& c) {
  FuzzyRlParams& p = c.fuzzyRl;
  p.wheelSeparationCm = f.wheelSeparationCm;
  p.mode = n.choice("mode", "fuzzy_rl", {"fuzzy_rl", "fuzzified_input"}) == "fuzzified_input" ? FuzzyRlMode::FuzzifiedInput
                                                                                                : FuzzyRlMode::FuzzyRl;
  n.require("state");
  const ConfigNode stateNode = n.map("state");
  p.state = readLinguisticVariable(stateNode);
  try {
    p.source = requireObservationSource(p.state->name(), "the state variable");
  } catch (const std::invalid_argument& e) {
    stateNode.fail("name", e.what());
  }
  if (n.has("actions_deg")) {
    p.actionsDeg.clear();
    for (const ConfigNode& a : n.sequence("actions_deg")) p.actionsDeg.push_back(a.asNumber(-180, 180));
    if (p.actionsDeg.empty()) n.fail("actions_deg", "expected at least one action");
  }
  p.speed = n.number("speed", p.speed, -f.maxWheelSpeed, f.maxWheelSpeed);
  p.td.algorithm = *parseTdAlgorithm(n.choice("algorithm", "sarsa_lambda", {"sarsa", "sarsa_lambda", "q_learning", "watkins_q_lambda"}));
  p.td.alpha = n.number("alpha", p.td.alpha, 0.0, 1.0);
  p.td.gamma = n.number("gamma", p.td.gamma, 0.0, 1.0);
  p.td.lambda = n.number("lambda", p.td.lambda, 0.0, 1.0);
  p.td.traces = n.choice("traces", "accumulating", {"accumulating", "replacing"}) == "replacing" ? TraceKind::Replacing
                                                                                               : TraceKind::Accumulating;
  const std::string policy = n.choice("policy", "epsilon_greedy", {"greedy", "epsilon_greedy", "softmax"});
  p.policy.kind = policy == "greedy" ? PolicyKind::Greedy : policy == "softmax" ? PolicyKind::Softmax : PolicyKind::EpsilonGreedy;
  p.policy.epsilon = n.number("epsilon", p.policy.epsilon, 0.0, 1.0);
  p.policy.temperature = n.number("temperature", p.policy.temperature, 1e-6, 1e6);
  p.learn = n.flag("learn", p.learn);
  if (n.has("q_table")) {
    const std::filesystem::path file = n.text("q_table", "");
    c.qTablePath = (file.is_absolute() ? file : std::filesystem::path(source).parent_path() / file).string();
    try {
      p.initialTable = readQTable(c.qTablePath, p);
    } catch (const ConfigError& e) {
      n.fail("q_table", std::string("cannot use the trained table: ") + e.what());
    }
  }
}

ControllerSpec readController(const ConfigNode& n, const Field& f, const std::string& source) {
  ControllerSpec c;
  const std::string type = n.choice("type", "chase", {"constant", "chase", "fuzzy", "fuzzy_rl"});
  c.fuzzy.wheelSeparationCm = f.wheelSeparationCm;
  if (type == "fuzzy_rl") {
    c.type = ControllerType::FuzzyRl;
    readFuzzyRl(n, f, source, c);
  } else if (type == "fuzzy") {
    c.type = ControllerType::Fuzzy;
    c.fuzzy.steering = readWiredFuzzySystem(n, "steering");
    if (n.has("speed")) c.fuzzy.speed = readWiredFuzzySystem(n, "speed");
    c.fuzzy.constantSpeed = n.number("constant_speed", c.fuzzy.constantSpeed, -f.maxWheelSpeed, f.maxWheelSpeed);
  } else if (type == "constant") {
    c.type = ControllerType::Constant;
    c.constant.leftWheel = n.number("left_wheel", c.constant.leftWheel, -kHuge, kHuge);
    c.constant.rightWheel = n.number("right_wheel", c.constant.rightWheel, -kHuge, kHuge);
  } else {
    c.type = ControllerType::Chase;
    c.chase.gain = n.number("gain", c.chase.gain, 0.0, 100.0);
    c.chase.maxTurnDeg = n.number("max_turn_deg", c.chase.maxTurnDeg, 0.0, 180.0);
    c.chase.speed = n.number("speed", c.chase.speed, -f.maxWheelSpeed, f.maxWheelSpeed);
    c.chase.wheelSeparationCm = f.wheelSeparationCm;
  }
  n.finish();
  return c;
}

MetricsOptions readMetrics(const ConfigNode& n) {
  MetricsOptions m;
  m.wallCloseCm = n.number("wall_close_cm", m.wallCloseCm, 0.0, kHuge);
  m.speedTolerance = n.number("speed_tolerance", m.speedTolerance, 0.0, kHuge);
  m.windowSteps = n.integer("window_steps", m.windowSteps, 0, std::numeric_limits<long>::max());
  m.lateFromStep = n.integer("late_from_step", m.lateFromStep, 0, std::numeric_limits<long>::max());
  n.finish();
  return m;
}

OutputSpec readOutput(const ConfigNode& n) {
  OutputSpec o;
  o.summaryJson = n.flag("summary_json", o.summaryJson);
  o.traceCsv = n.flag("trace_csv", o.traceCsv);
  o.tracePng = n.flag("trace_png", o.tracePng);
  o.windowPlot = n.flag("window_plot", o.windowPlot);
  n.finish();
  return o;
}

RenderSpec readRender(const ConfigNode& n) {
  RenderSpec r;
  TraceImageOptions& t = r.trace;
  t.pxPerCm = n.number("px_per_cm", t.pxPerCm, 0.5, 100.0);
  t.widthPx = static_cast<int>(n.integer("width_px", 0, 0, OffscreenContext::kMaxSide));
  if (t.widthPx > 0 && t.widthPx < 200) n.fail("width_px", "expected 0 (use px_per_cm) or at least 200 pixels");
  t.dotRadiusPx = n.number("dot_radius_px", t.dotRadiusPx, 0.25, 50.0);
  t.dotEvery = static_cast<int>(n.integer("dot_every", t.dotEvery, 1, 1'000'000));
  t.grid = n.flag("grid", t.grid);
  t.startMarkers = n.flag("start_markers", t.startMarkers);
  t.finalPose = n.flag("final_pose", t.finalPose);
  r.plot.widthPx = static_cast<int>(n.integer("plot_width_px", r.plot.widthPx, 200, OffscreenContext::kMaxSide));
  r.plot.heightPx = static_cast<int>(n.integer("plot_height_px", r.plot.heightPx, 150, OffscreenContext::kMaxSide));
  n.finish();
  return r;
}

Scenario readScenario(const ConfigNode& root, const std::string& source) {
  Scenario s;
  s.sourcePath = source;
  root.require("version");
  const long long version = root.integer("version", kScenarioFormatVersion, 0, 1000);
  if (version != kScenarioFormatVersion) {
    root.fail("version", "this gnplab reads scenario format version " + std::to_string(kScenarioFormatVersion) +
                             ", the file has version " + std::to_string(version));
  }
  s.name = root.text("name", std::filesystem::path(source).stem().string());
  s.description = root.text("description", "");
  s.world = readWorld(root.map("world"), root.map("field"));
  s.start = readStart(root.map("start"), s.world.field);
  s.controller = readController(root.map("controller"), s.world.field, source);
  const ConfigNode task = root.map("task");
  s.reward.kind = *parseReward(task.choice("reward", "none", {"none", "ball_pursuit"}));
  task.finish();
  const ConfigNode run = root.map("run");
  s.steps = run.integer("steps", s.steps, 1, 100'000'000);
  s.seed = static_cast<std::uint64_t>(run.integer("seed", static_cast<long long>(s.seed), 0, std::numeric_limits<long long>::max()));
  run.finish();
  s.metrics = readMetrics(root.map("metrics"));
  s.output = readOutput(root.map("output"));
  s.render = readRender(root.map("render"));
  root.finish();
  return s;
}

}  // namespace

Scenario loadScenario(const std::string& path) { return readScenario(ConfigNode::loadFile(path), path); }

Scenario parseScenario(const std::string& text, const std::string& displayName) {
  return readScenario(ConfigNode::loadString(text, displayName), displayName);
}

std::string_view controllerTypeName(ControllerType type) {
  switch (type) {
    case ControllerType::Constant: return "constant";
    case ControllerType::Chase: return "chase";
    case ControllerType::Fuzzy: return "fuzzy";
    case ControllerType::FuzzyRl: return "fuzzy_rl";
  }
  return "?";
}

std::unique_ptr<Controller> makeController(const Scenario& scenario) {
  switch (scenario.controller.type) {
    case ControllerType::Constant: return std::make_unique<ConstantController>(scenario.controller.constant);
    case ControllerType::Chase: return std::make_unique<ChaseController>(scenario.controller.chase);
    case ControllerType::Fuzzy: return std::make_unique<FuzzyController>(scenario.controller.fuzzy);
    case ControllerType::FuzzyRl: return std::make_unique<FuzzyRlController>(scenario.controller.fuzzyRl);
  }
  return nullptr;
}

}  // namespace gnplab
