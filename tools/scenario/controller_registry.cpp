#include "tools/scenario/controller_registry.hpp"

#include <filesystem>
#include <stdexcept>

#include "controllers/chase_controller.hpp"
#include "controllers/constant_controller.hpp"
#include "controllers/fuzzy_controller.hpp"
#include "controllers/fuzzy_rl_controller.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/fuzzy_config.hpp"
#include "tools/scenario/gnp_config.hpp"
#include "tools/scenario/q_table_file.hpp"

namespace gnplab {

namespace {

constexpr double kHuge = 1e9;

/// A recipe that copies `config` into every new controller.
template <class C, class Config>
ControllerConfig recipe(std::string_view type, Config config) {
  auto shared = std::make_shared<const Config>(std::move(config));
  return {std::string(type), [shared] { return std::make_unique<C>(*shared); }, nullptr};
}

ControllerConfig readConstant(const ConfigNode& n, const ControllerContext&) {
  ConstantConfig c;
  c.leftWheel = n.number("left_wheel", c.leftWheel, -kHuge, kHuge);
  c.rightWheel = n.number("right_wheel", c.rightWheel, -kHuge, kHuge);
  return recipe<ConstantController>("constant", c);
}

ControllerConfig readChase(const ConfigNode& n, const ControllerContext& ctx) {
  const Field& f = ctx.field;
  ChaseConfig c;
  c.gain = n.number("gain", c.gain, 0.0, 100.0);
  c.maxTurnDeg = n.number("max_turn_deg", c.maxTurnDeg, 0.0, 180.0);
  c.speed = n.number("speed", c.speed, -f.maxWheelSpeed, f.maxWheelSpeed);
  c.wheelSeparationCm = f.wheelSeparationCm;
  return recipe<ChaseController>("chase", c);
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

ControllerConfig readFuzzy(const ConfigNode& n, const ControllerContext& ctx) {
  const Field& f = ctx.field;
  FuzzyControllerConfig c;
  c.wheelSeparationCm = f.wheelSeparationCm;
  c.steering = readWiredFuzzySystem(n, "steering");
  if (n.has("speed")) c.speed = readWiredFuzzySystem(n, "speed");
  c.constantSpeed = n.number("constant_speed", c.constantSpeed, -f.maxWheelSpeed, f.maxWheelSpeed);
  return recipe<FuzzyController>("fuzzy", std::move(c));
}

ControllerConfig readFuzzyRl(const ConfigNode& n, const ControllerContext& ctx) {
  const Field& f = ctx.field;
  FuzzyRlConfig p;
  p.wheelSeparationCm = f.wheelSeparationCm;
  p.mode = n.choice("mode", p.mode, kFuzzyRlModeNames);
  // `state:` one linguistic variable (chapter 3), or `states:` several (chapter 4: the states
  // are the combinations of their terms, the first input most significant).
  const auto readInput = [](const ConfigNode& v) {
    LinguisticVariable variable = readLinguisticVariable(v);
    const ObservationSource source = observationSourceAt(v, "name", variable.name(), "the state variable");
    return FuzzyStateInput{std::move(variable), source};
  };
  if (n.has("state") == n.has("states")) n.failHere("give either state (one input variable) or states (a list of them)");
  if (n.has("state")) {
    p.state.push_back(readInput(n.map("state")));
  } else {
    for (const ConfigNode& v : n.sequence("states")) {
      if (!v.isMap()) v.failHere("expected a linguistic variable {name, range, terms}");
      p.state.push_back(readInput(v));
    }
    if (p.state.empty() || p.state.size() > FuzzyStateSpace::kMaxInputs) n.fail("states", "expected 1 to 4 input variables");
  }
  p.stateAnd = n.choice("state_and", p.stateAnd, kFuzzyAndNames);
  p.wallHysteresisCm = n.number("wall_hysteresis_cm", p.wallHysteresisCm, 0.0, 100.0);
  if (n.has("actions_deg")) {
    p.actionsDeg.clear();
    for (const ConfigNode& a : n.sequence("actions_deg")) p.actionsDeg.push_back(a.asNumber(-180, 180));
    if (p.actionsDeg.empty()) n.fail("actions_deg", "expected at least one action");
  } else {
    n.set("actions_deg", p.actionsDeg);
  }
  p.speed = n.number("speed", p.speed, -f.maxWheelSpeed, f.maxWheelSpeed);
  p.td.algorithm = n.choice("algorithm", p.td.algorithm, kTdAlgorithmNames);
  p.td.alpha = n.number("alpha", p.td.alpha, 0.0, 1.0);
  p.td.gamma = n.number("gamma", p.td.gamma, 0.0, 1.0);
  p.td.lambda = n.number("lambda", p.td.lambda, 0.0, 1.0);
  p.td.traces = n.choice("traces", p.td.traces, kTraceKindNames);
  p.policy.kind = n.choice("policy", p.policy.kind, kPolicyNames);
  p.policy.epsilon = n.number("epsilon", p.policy.epsilon, 0.0, 1.0);
  p.policy.temperature = n.number("temperature", p.policy.temperature, 1e-6, 1e6);
  if (n.has("test_policy")) {
    // In held-out tests: e.g. greedy while a GNP evolves around the node, ε-greedy when tested.
    PolicyConfig test = p.policy;
    test.kind = n.choice("test_policy", test.kind, kPolicyNames);
    test.epsilon = n.number("test_epsilon", test.epsilon, 0.0, 1.0);
    p.testPolicy = test;
  }
  p.learn = n.flag("learn", p.learn);
  p.testLearn = n.flag("test_learn", p.testLearn);
  if (n.has("q_table")) {
    const std::filesystem::path file = n.text("q_table", "");
    const std::string path = (file.is_absolute() ? file : std::filesystem::path(ctx.sourcePath).parent_path() / file).string();
    try {
      InputFile read;
      p.initialTable = readQTable(path, p, &read);
      ctx.inputs->push_back(std::move(read));
    } catch (const ConfigError& e) {
      n.fail("q_table", std::string("cannot use the trained table: ") + e.what());
    }
    // The resolved scenario must load from anywhere: the table by its absolute path.
    n.set("q_table", std::filesystem::absolute(path).lexically_normal().string());
  }
  return recipe<FuzzyRlController>("fuzzy_rl", std::move(p));
}

}  // namespace

ControllerRegistry ControllerRegistry::builtin() {
  ControllerRegistry r;
  r.add({"constant", "fixed wheel speeds (calibration)", readConstant});
  r.add({"chase", "proportional turn towards the ball at a fixed speed", readChase});
  r.add({"fuzzy", "fuzzy steering and speed systems (Algorithm 1)", readFuzzy});
  r.add({"fuzzy_rl", "RL over a fuzzified input: 2a fuzzified_input, 2b fuzzy_rl", readFuzzyRl});
  r.add({"gnp", "Genetic Network Programming: plain, GNP-RL (sub_nodes > 1), fuzzy judgments", readGnpController});
  return r;
}

void ControllerRegistry::add(ControllerKind kind) {
  for (const ControllerKind& k : m_kinds) {
    if (k.name == kind.name) throw std::invalid_argument("controller kind '" + std::string(kind.name) + "' is registered twice");
  }
  m_kinds.push_back(std::move(kind));
}

ControllerConfig ControllerRegistry::read(const ConfigNode& node, const ControllerContext& context,
                                          std::string_view defaultType) const {
  const std::string type = node.text("type", std::string(defaultType));
  for (const ControllerKind& kind : m_kinds) {
    if (kind.name != type) continue;
    ControllerConfig config = kind.read(node, context);
    node.finish();
    return config;
  }
  std::string names;
  for (const ControllerKind& kind : m_kinds) names += (names.empty() ? "" : ", ") + std::string(kind.name);
  node.fail("type", "unknown controller type '" + type + "' (expected one of: " + names + ")");
}

const ControllerRegistry& builtinControllers() {
  static const ControllerRegistry registry = ControllerRegistry::builtin();
  return registry;
}

}  // namespace gnplab
