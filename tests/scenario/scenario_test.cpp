#include "tools/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "tools/experiment/report/run_report.hpp"
#include "tools/experiment/run.hpp"

#include "controllers/chase_controller.hpp"
#include "controllers/constant_controller.hpp"
#include "tests/support/scenario_support.hpp"
#include "tools/scenario/config_node.hpp"

namespace gnplab {

namespace {

/// The error message a document produces, or "" if it parses.
std::string errorOf(const std::string& yaml) {
  try {
    (void)parseScenario(yaml, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, MinimalFileTakesTheDocumentedDefaults) {
  const Scenario s = parseScenario("version: 1\n", "dir/minimal.yaml");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.world.backend, Backend::Kinematic);
  EXPECT_EQ(s.world.field.widthCm, 220.0);
  EXPECT_EQ(s.world.field.heightCm, 180.0);
  EXPECT_EQ(s.world.field.robotSizeCm, 7.5);
  EXPECT_EQ(s.world.field.ballDiameterCm, 3.0);
  EXPECT_EQ(s.world.field.wheelSeparationCm, 6.8);
  EXPECT_EQ(s.world.box2d.cmPerUnit, 5.0);
  ASSERT_EQ(s.task.environments.size(), 1u);
  EXPECT_EQ(test::firstStart(s).robotPosition, Eigen::Vector2d(110, 90));
  EXPECT_EQ(test::firstStart(s).robotHeadingDeg, 90.0);
  EXPECT_EQ(test::firstStart(s).ballPosition, Eigen::Vector2d(25, 90));
  EXPECT_EQ(s.controller.type, "chase");
  EXPECT_EQ(test::firstSteps(s), 1000);
  EXPECT_TRUE(s.task.termination.any.empty());
  EXPECT_TRUE(s.task.testEnvironments.empty());
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.metrics.wallCloseCm, 15.0);
  EXPECT_TRUE(s.output.summaryJson);
}

TEST(Scenario, ReadsEverySection) {
  const Scenario s = parseScenario(R"(version: 1
name: custom
world:
  backend: box2d
  kinematic: {motion: arc, ball_damping: 0.1}
  box2d: {sub_steps: 8, robot_mass_kg: 0.6}
field: {wheel_separation_cm: 7.0}
start:
  robot: {x: 50, y: 60, heading_deg: -45, speed: 0.5}
  ball: {x: 70, y: 80, vx: 1, vy: -1}
controller: {type: constant, left_wheel: 0.2, right_wheel: 0.4}
run: {steps: 77, seed: 12345678901}
metrics: {window_steps: 10, speed_tolerance: 0.1}
output: {trace_csv: false}
)", "x.yaml");
  EXPECT_EQ(s.name, "custom");
  EXPECT_EQ(s.world.backend, Backend::Box2D);
  EXPECT_EQ(s.world.kinematic.motion, KinematicMotion::Arc);
  EXPECT_EQ(s.world.kinematic.ballDamping, 0.1);
  EXPECT_EQ(s.world.box2d.subSteps, 8);
  EXPECT_EQ(s.world.box2d.robotMassKg, 0.6);
  EXPECT_EQ(s.world.field.wheelSeparationCm, 7.0);
  EXPECT_EQ(test::firstStart(s).robotHeadingDeg, -45.0);
  EXPECT_EQ(test::firstStart(s).ballVelocity, Eigen::Vector2d(1, -1));
  EXPECT_EQ(s.controller.type, "constant");
  Observation o;
  EXPECT_EQ(s.controller.make()->act(o).right, 0.4);
  EXPECT_EQ(test::firstSteps(s), 77);
  EXPECT_EQ(s.seed, 12345678901u);
  EXPECT_EQ(s.metrics.windowSteps, 10);
  EXPECT_FALSE(s.output.traceCsv);
}

TEST(Scenario, UnknownKeyNamesLineColumnPathAndTheKnownKeys) {
  const std::string e = errorOf("version: 1\ncontroller:\n  type: chase\n  gian: 0.5\n");
  EXPECT_NE(e.find("s.yaml:4:3: error: controller.gian: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("gain"), std::string::npos) << e;
  EXPECT_NE(errorOf("version: 1\nbogus: 3\n").find("s.yaml:2:1: error: bogus: unknown key"), std::string::npos);
}

TEST(Scenario, WrongTypeIsLocated) {
  const std::string e = errorOf("version: 1\nrun:\n  steps: many\n");
  EXPECT_NE(e.find("s.yaml:3:10: error: run.steps: expected an integer, got 'many'"), std::string::npos) << e;
  EXPECT_NE(errorOf("version: 1\nstart:\n  robot: {x: [1, 2]}\n").find("start.robot.x: expected a number"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 1\nworld: 3\n").find("world: expected a mapping"), std::string::npos);
  EXPECT_NE(errorOf("version: 1\noutput: {trace_csv: maybe}\n").find("output.trace_csv: expected true or false"),
            std::string::npos);
}

TEST(Scenario, OutOfRangeValuesAreRejected) {
  EXPECT_NE(errorOf("version: 1\nstart:\n  robot: {x: 300}\n").find("s.yaml:3:14: error: start.robot.x: expected a number in [3.75, 216.25], got 300"),
            std::string::npos)
      << errorOf("version: 1\nstart:\n  robot: {x: 300}\n");
  EXPECT_NE(errorOf("version: 1\nrun: {steps: 0}\n").find("run.steps: expected an integer in [1,"), std::string::npos);
  EXPECT_NE(errorOf("version: 1\nworld: {backend: mujoco}\n").find("world.backend: expected kinematic or box2d, got 'mujoco'"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 1\nstart: {ball: {vx: .nan}}\n").find("start.ball.vx: expected a number in"), std::string::npos);
}

TEST(Scenario, VersionIsRequiredAndChecked) {
  EXPECT_NE(errorOf("name: x\n").find("version: required key is missing"), std::string::npos);
  EXPECT_NE(errorOf("version: 3\n").find("s.yaml:1:10: error: version: this gnplab reads scenario format versions 1 to 2"),
            std::string::npos)
      << errorOf("version: 3\n");
}

TEST(Scenario, SyntaxErrorsAndMissingFiles) {
  EXPECT_NE(errorOf("version: 1\nrun: {steps: 3\n").find("s.yaml:"), std::string::npos);
  EXPECT_NE(errorOf("version: 1\nrun: {steps: 3\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(errorOf("- a\n- b\n").find("expected a mapping of keys at the top level"), std::string::npos);
  try {
    (void)loadScenario("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scenario.yaml: error: cannot open file: No such file or directory");
  }
}

TEST(Scenario, ControllerKeysDependOnItsType) {
  // A chase key under a constant controller is unknown.
  EXPECT_NE(errorOf("version: 1\ncontroller: {type: constant, gain: 2}\n").find("controller.gain: unknown key"),
            std::string::npos);
  const Scenario s = parseScenario("version: 1\nfield: {wheel_separation_cm: 5}\ncontroller: {type: chase, speed: 1}\n", "c.yaml");
  // The chase controller drives this robot: straight ahead at 1 cm/step, wheels ±0 for a ball dead ahead.
  Observation ahead;
  const WheelCommand w = s.controller.make()->act(ahead);
  EXPECT_EQ(w.left, 1.0);
  EXPECT_EQ(w.right, 1.0);
  Observation left;
  left.ballAngleDeg = -10.0;  // 10° to the left: turn left by gain·10 = 5°
  const WheelCommand t = s.controller.make()->act(left);
  EXPECT_NEAR(toDrive(t, 5.0).turnDeg, 5.0, 1e-12);
  EXPECT_NE(errorOf("version: 1\ncontroller: {type: bogus}\n").find("controller.type: unknown controller type 'bogus' (expected one of: constant, chase, fuzzy, fuzzy_rl, gnp)"),
            std::string::npos)
      << errorOf("version: 1\ncontroller: {type: bogus}\n");
}

constexpr const char* kFourEnvironments = R"(version: 2
name: four
task:
  reward: ball_pursuit
  termination:
    - {rule: ball_reached}
    - {rule: too_far_from_ball, distance_cm: 150}
  environments:
    - {name: wall1, robot: {x: 110, y: 130, speed: 1.5, heading_deg: 180}, ball: {x: 110, y: 175}, steps: 200}
    - {name: wall2, robot: {x: 170, y: 90, speed: 1.5, heading_deg: 270}, ball: {x: 215, y: 90}, steps: 200}
    - {name: wall3, robot: {x: 110, y: 50, speed: 1.5, heading_deg: 180}, ball: {x: 110, y: 5}, steps: 200}
    - {name: wall4, robot: {x: 50, y: 90, speed: 1.5, heading_deg: 90}, ball: {x: 5, y: 90}}
  test_environments:
    - {name: corner, robot: {x: 30, y: 30}, ball: {x: 200, y: 160}, steps: 300}
  random_test_environments: {count: 3, seed: 9, steps: 250}
run: {steps: 400}
controller: {type: chase, speed: 1.5}
)";

TEST(Scenario, Version2HasEnvironmentsTerminationAndHeldOutTests) {
  const Scenario s = parseScenario(kFourEnvironments, "four.yaml");
  ASSERT_EQ(s.task.environments.size(), 4u);
  EXPECT_EQ(s.task.environments[1].name, "wall2");
  EXPECT_EQ(s.task.environments[1].start.robotHeadingDeg, 270.0);
  EXPECT_EQ(s.task.environments[1].start.ballPosition, Eigen::Vector2d(215, 90));
  EXPECT_EQ(s.task.environments[0].steps, 200);
  EXPECT_EQ(s.task.environments[3].steps, 400) << "run.steps is the default";
  EXPECT_EQ(totalSteps(s.task), 1000);
  ASSERT_EQ(s.task.termination.any.size(), 2u);
  EXPECT_EQ(s.task.termination.any[0].kind, TerminationKind::BallReached);
  EXPECT_EQ(s.task.termination.any[0].distanceCm, 7.0);
  EXPECT_EQ(s.task.termination.any[1].distanceCm, 150.0);
  ASSERT_EQ(s.task.testEnvironments.size(), 4u);
  EXPECT_EQ(s.task.testEnvironments[0].name, "corner");
  EXPECT_EQ(s.task.testEnvironments[3].name, "random3");
  EXPECT_EQ(s.task.testEnvironments[3].steps, 250);
  // Random test environments are a pure function of their seed, inside the pitch and apart.
  const Scenario again = parseScenario(kFourEnvironments, "four.yaml");
  for (std::size_t i = 1; i < 4; ++i) {
    const StartState& a = s.task.testEnvironments[i].start;
    EXPECT_EQ(a.ballPosition, again.task.testEnvironments[i].start.ballPosition);
    EXPECT_EQ(a.robotHeadingDeg, again.task.testEnvironments[i].start.robotHeadingDeg);
    EXPECT_GE((a.ballPosition - a.robotPosition).norm(), 20.0);
    EXPECT_GT(a.robotPosition.x(), 5.3);
    EXPECT_LT(a.robotPosition.y(), 180 - 5.3);
  }
  // --steps overrides every environment.
  ScenarioOverrides o;
  o.steps = 50;
  const Scenario shortened = parseScenario(kFourEnvironments, "four.yaml", o);
  for (const Environment& e : shortened.task.environments) EXPECT_EQ(e.steps, 50);
  for (const Environment& e : shortened.task.testEnvironments) EXPECT_EQ(e.steps, 50);
}

TEST(Scenario, Version2KeysInAVersion1FileAreLocatedErrors) {
  const std::string e = errorOf("version: 1\ntask:\n  termination: [{rule: ball_reached}]\n");
  EXPECT_NE(e.find("s.yaml:3:16: error: task.termination: needs scenario format version 2"), std::string::npos) << e;
  EXPECT_NE(errorOf("version: 2\nstart: {}\ntask: {environments: [{name: a}]}\n").find("give either start or task.environments"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 2\ntask: {environments: [{name: a}, {name: a}]}\n").find("two environments are named 'a'"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 2\ntask: {environments: [{name: a b}]}\n").find("task.environments[0].name: expected 1 to 64 letters"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 2\ntask: {termination: [{rule: forever}]}\n").find("expected ball_reached or too_far_from_ball, got 'forever'"),
            std::string::npos);
}

TEST(Scenario, OverridesObeyTheRulesOfTheKeysTheyReplace) {
  ScenarioOverrides o;
  o.seed = 7;
  o.backend = Backend::Box2D;
  const Scenario s = parseScenario("version: 1\nrun: {seed: 3}\n", "o.yaml", o);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.world.backend, Backend::Box2D);
  EXPECT_NE(s.resolvedYaml.find("seed: 7"), std::string::npos) << s.resolvedYaml;
  o.seed = std::numeric_limits<std::uint64_t>::max();  // beyond what run.seed accepts
  try {
    (void)parseScenario("version: 1\n", "o.yaml", o);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("run.seed: expected an integer"), std::string::npos) << e.what();
  }
}

TEST(Scenario, TheResolvedScenarioHasEveryDefaultAndReadsBackTheSame) {
  const Scenario s = parseScenario(kFourEnvironments, "four.yaml");
  for (const char* key : {"ball_damping: 0.05", "cm_per_unit: 5", "max_wheel_speed: 3", "gain: 0.5", "reach_distance_cm: 7",
                          "px_per_cm: 4", "seed: 1", "name: four"}) {
    EXPECT_NE(s.resolvedYaml.find(key), std::string::npos) << key << "\n" << s.resolvedYaml;
  }
  const Scenario again = parseScenario(s.resolvedYaml, "resolved.yaml");
  EXPECT_EQ(again.resolvedYaml.substr(again.resolvedYaml.find('\n')), s.resolvedYaml.substr(s.resolvedYaml.find('\n')))
      << "resolving is idempotent";
  ASSERT_EQ(again.task.testEnvironments.size(), 4u);
  EXPECT_EQ(again.task.testEnvironments[2].start.ballPosition, s.task.testEnvironments[2].start.ballPosition);
}

namespace {

/// A controller that runs any other controller and scales its wheel speeds: the shape of a
/// GNP processing node that holds a trained Fuzzy-RL.
class ScaledController final : public Controller {
 public:
  ScaledController(std::unique_ptr<Controller> inner, double gain) : m_inner(std::move(inner)), m_gain(gain) {}
  void reset(std::uint64_t seed) override { m_inner->reset(seed); }
  WheelCommand act(const Observation& o) override {
    const WheelCommand w = m_inner->act(o);
    return {m_gain * w.left, m_gain * w.right};
  }
  void learn(const Transition& t) override { m_inner->learn(t); }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<ScaledController>(m_inner->clone(), m_gain); }
  std::string_view name() const override { return "scaled"; }
  std::vector<Artefact> artefacts() const override {
    std::vector<Artefact> out = m_inner->artefacts();
    for (Artefact& a : out) a.name = "inner." + a.name;
    return out;
  }

 private:
  std::unique_ptr<Controller> m_inner;
  double m_gain;
};

}  // namespace

TEST(ControllerRegistry, AKindCanEmbedAnyRegisteredControllerToAnyDepth) {
  ControllerRegistry registry = ControllerRegistry::builtin();
  registry.add({"scaled", "scales another controller's wheels", [](const ConfigNode& n, const ControllerContext& ctx) {
                  const double gain = n.number("gain", 1.0, 0.0, 10.0);
                  n.require("inner");
                  auto inner = std::make_shared<const ControllerConfig>(ctx.registry.read(n.map("inner"), ctx));
                  return ControllerConfig{"scaled", [inner, gain] { return std::make_unique<ScaledController>(inner->make(), gain); }, nullptr};
                }});
  EXPECT_THROW(registry.add({"scaled", "", nullptr}), std::invalid_argument);
  const std::string table = std::string(GNPLAB_SOURCE_DIR) + "/scenarios/trained/sec3_3_fuzzy_rl_q_table.yaml";
  const std::string yaml = R"(version: 1
task: {reward: ball_pursuit}
run: {steps: 300}
controller:
  type: scaled
  gain: 0.5
  inner:
    type: scaled
    gain: 2
    inner:
      type: fuzzy_rl
      q_table: )" + table + R"(
      state:
        name: ball_angle_deg
        range: [-180, 180]
        terms:
          - {name: NL, shape: left_shoulder, points: [-90, -45]}
          - {name: NM, shape: triangle, points: [-90, -45, -15]}
          - {name: NS, shape: triangle, points: [-45, -15, 0]}
          - {name: ZE, shape: triangle, points: [-15, 0, 15]}
          - {name: PS, shape: triangle, points: [0, 15, 45]}
          - {name: PM, shape: triangle, points: [15, 45, 90]}
          - {name: PL, shape: right_shoulder, points: [45, 90]}
)";
  const Scenario nested = parseScenario(yaml, "nested.yaml", {}, registry);
  EXPECT_EQ(nested.controller.type, "scaled");
  // The same Fuzzy-RL, unwrapped: gains 0.5 · 2 cancel, so both runs are identical.
  std::string plainYaml = yaml;
  plainYaml.replace(plainYaml.find("controller:"), plainYaml.find("      type: fuzzy_rl") - plainYaml.find("controller:"), "controller:\n");
  const Scenario plain = parseScenario(plainYaml, "plain.yaml", {}, registry);
  EXPECT_EQ(plain.controller.type, "fuzzy_rl");
  const RunResult a = runScenario(nested);
  const RunResult b = runScenario(plain);
  ASSERT_EQ(a.episodes[0].trace.rows.size(), b.episodes[0].trace.rows.size());
  for (std::size_t i = 0; i < a.episodes[0].trace.rows.size(); ++i) {
    EXPECT_EQ(a.episodes[0].trace.rows[i].robotX, b.episodes[0].trace.rows[i].robotX) << i;
    EXPECT_EQ(a.episodes[0].trace.rows[i].ballY, b.episodes[0].trace.rows[i].ballY) << i;
  }
  EXPECT_LT(a.episodes[0].total.meanAbsBallAngleDeg, 30.0) << "the trained table pursues through two wrappers";
  // What the inner Fuzzy-RL learned comes out through the wrappers' own interface.
  ASSERT_EQ(a.artefacts.size(), 1u);
  EXPECT_EQ(a.artefacts[0].name, "inner.inner.q_table");
  EXPECT_THROW((void)parseScenario(yaml, "nested.yaml"), ConfigError) << "the builtin registry has no 'scaled'";
}

TEST(ConfigNode, EchoedTextIsEscapedAndTruncated) {
  EXPECT_EQ(messageText("plain"), "plain");
  EXPECT_EQ(messageText("a\x01" "b\x1b[31m"), "a\\x01b\\x1b[31m");
  EXPECT_EQ(messageText("\xff\xfe ok"), "\\xff\\xfe ok");
  EXPECT_EQ(messageText("caf\xc3\xa9 90\xc2\xb0"), "caf\xc3\xa9 90\xc2\xb0") << "valid UTF-8 stays";
  EXPECT_EQ(messageText(std::string(1000, 'k'), 10), "kkkkkkkkkk... (1000 bytes)");
}

TEST(Scenario, TheResolvedScenarioIsValidatedDefaultsIncluded) {
  const auto errorOf = [](const std::string& text) {
    try {
      (void)parseScenario(text, "s.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(errorOf("version: 1\nfield: {width_cm: 50, height_cm: 40}\n"),
            "s.yaml:1:1: error: start.robot.x: the default 110 is outside [3.75, 46.25] given the other settings; set start.robot.x");
  EXPECT_NE(errorOf("version: 1\nfield: {robot_size_cm: 3}\n").find("field.wheel_separation_cm: the default 6.8 is outside"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 1\nrun: {steps: 100}\nmetrics: {late_from_step: 1000}\n").find("late span would be empty"),
            std::string::npos);
  EXPECT_EQ(errorOf("version: 1\nrun: {steps: 100}\nmetrics: {late_from_step: 100}\n"), "") << "the last step is a span of one";
}

}  // namespace gnplab
