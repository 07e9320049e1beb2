#include "tools/gnplab/scenario.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tools/gnplab/config_node.hpp"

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
  EXPECT_EQ(s.world.box2d.cmPerUnit, 10.0);
  EXPECT_EQ(s.start.robotPosition, Eigen::Vector2d(110, 90));
  EXPECT_EQ(s.start.robotHeadingDeg, 90.0);
  EXPECT_EQ(s.start.ballPosition, Eigen::Vector2d(25, 90));
  EXPECT_EQ(s.controller.type, ControllerType::Chase);
  EXPECT_EQ(s.steps, 1000);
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
  EXPECT_EQ(s.start.robotHeadingDeg, -45.0);
  EXPECT_EQ(s.start.ballVelocity, Eigen::Vector2d(1, -1));
  EXPECT_EQ(s.controller.type, ControllerType::Constant);
  EXPECT_EQ(s.controller.constant.rightWheel, 0.4);
  EXPECT_EQ(s.steps, 77);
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
  EXPECT_NE(errorOf("version: 1\nworld: {backend: mujoco}\n").find("world.backend: expected one of kinematic, box2d, got 'mujoco'"),
            std::string::npos);
  EXPECT_NE(errorOf("version: 1\nstart: {ball: {vx: .nan}}\n").find("start.ball.vx: expected a number in"), std::string::npos);
}

TEST(Scenario, VersionIsRequiredAndChecked) {
  EXPECT_NE(errorOf("name: x\n").find("version: required key is missing"), std::string::npos);
  EXPECT_NE(errorOf("version: 2\n").find("s.yaml:1:10: error: version: this gnplab reads scenario format version 1"),
            std::string::npos)
      << errorOf("version: 2\n");
}

TEST(Scenario, SyntaxErrorsAndMissingFiles) {
  EXPECT_NE(errorOf("version: 1\nrun: {steps: 3\n").find("s.yaml:"), std::string::npos);
  EXPECT_NE(errorOf("version: 1\nrun: {steps: 3\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(errorOf("- a\n- b\n").find("expected a mapping of keys at the top level"), std::string::npos);
  try {
    (void)loadScenario("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scenario.yaml: error: cannot open file");
  }
}

TEST(Scenario, ControllerKeysDependOnItsType) {
  // A chase key under a constant controller is unknown.
  EXPECT_NE(errorOf("version: 1\ncontroller: {type: constant, gain: 2}\n").find("controller.gain: unknown key"),
            std::string::npos);
  const Scenario s = parseScenario("version: 1\nfield: {wheel_separation_cm: 5}\ncontroller: {type: chase}\n", "c.yaml");
  EXPECT_EQ(s.controller.chase.wheelSeparationCm, 5.0);  // the chase controller drives this robot
}

}  // namespace gnplab
