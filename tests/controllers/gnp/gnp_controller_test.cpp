// The GNP graph and its controller: node list layout, both time models, GNP-RL's sub-node
// choice and learning, fuzzy judgments' branch frequencies, and the DOT export.
#include "controllers/gnp/gnp_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <set>

#include "controllers/constant_controller.hpp"
#include "controllers/fuzzy_rl_controller.hpp"
#include "controllers/gnp/dot.hpp"
#if GNPLAB_WITH_RENDER
#include "render/graph_image.hpp"
#include "render/png.hpp"
#endif
#include "tools/scenario/scenario.hpp"

namespace gnplab::gnp {

namespace {

/// Angle judgment (left < −10 ≤ ahead < 10 ≤ right) and four processing functions.
std::shared_ptr<const NodeLibrary> smallLibrary(int subNodes, TimeConfig time = {}, int executionSteps = 1) {
  JudgmentFunction angle{"ball_angle", ObservationSource::BallAngle, {-10, 10}, std::nullopt, {"left", "ahead", "right"}, std::nullopt};
  JudgmentFunction distance{"ball_distance", ObservationSource::BallDistance, {30}, std::nullopt, {"near", "far"}, std::nullopt};
  std::vector<ProcessingFunction> processing;
  processing.push_back({"turn_left", ActionKind::Turn, 10, 0, {}, {}, executionSteps});
  processing.push_back({"turn_right", ActionKind::Turn, -10, 0, {}, {}, executionSteps});
  processing.push_back({"fast", ActionKind::SetSpeed, 0, 2.0, {}, {}, executionSteps});
  processing.push_back({"slow", ActionKind::SetSpeed, 0, 0.5, {}, {}, executionSteps});
  return std::make_shared<const NodeLibrary>(std::vector<JudgmentFunction>{angle, distance}, std::vector<int>{1, 1}, processing,
                                             std::vector<int>{1, 1, 1, 1}, subNodes, time);
}

/// Node ids of smallLibrary: 0 start, 1 angle, 2 distance, 3 left, 4 right, 5 fast, 6 slow.
Individual wire(const NodeLibrary& lib, std::initializer_list<std::pair<int, std::vector<int>>> targets) {
  Rng rng(1);
  Individual ind = randomIndividual(lib, rng);
  for (const auto& [node, branches] : targets) {
    for (int s = 0; s < lib.subNodes(); ++s) {
      for (std::size_t b = 0; b < branches.size(); ++b) ind.connections[static_cast<std::size_t>(lib.connectionOffset(node, s)) + b] = branches[b];
    }
  }
  return ind;
}

Observation ballAt(double angleDeg, double distanceCm = 50.0) {
  Observation o;
  o.ballAngleDeg = angleDeg;
  o.ballDistanceCm = distanceCm;
  return o;
}

}  // namespace

TEST(NodeLibrary, SubNodesTakeTheNextFunctionsOfTheirKind) {
  const auto lib = smallLibrary(2);
  ASSERT_EQ(lib->size(), 7);
  EXPECT_EQ(lib->functionName(1, 0), "ball_angle");
  EXPECT_EQ(lib->functionName(1, 1), "ball_distance");
  EXPECT_EQ(lib->functionName(6, 0), "slow");
  EXPECT_EQ(lib->functionName(6, 1), "turn_left");
  EXPECT_EQ(lib->branches(1, 0), 3);
  EXPECT_EQ(lib->branches(1, 1), 2);
  // start (2 subs × 1) + angle (3 + 2) + distance (2 + 3) + 4 processing × 2 = 20 connections.
  EXPECT_EQ(lib->connectionCount(), 20);
  EXPECT_EQ(lib->nodeLabel(3), "P3 turn_left");
  EXPECT_THROW(smallLibrary(3), std::invalid_argument) << "3 sub-nodes, 2 judgment functions";
}

TEST(GnpController, TheBudgetModelRunsNodesUntilTheBudgetAndCarriesOn) {
  // angle → left/right/fast, each processing node back to angle. Budget 8 = J(1)+P(3)+J(1)+P(3).
  const auto lib = smallLibrary(1);
  GnpController c({lib, wire(*lib, {{0, {1}}, {1, {3, 5, 4}}, {3, {1}}, {4, {1}}, {5, {1}}}), {}, 6.8});
  c.reset(1);
  Observation o = ballAt(-30, 80);  // ball on the left
  o.robotSpeed = 1.0;
  const Drive d = toDrive(c.act(o), 6.8);
  EXPECT_EQ(c.transitions(), 4);
  EXPECT_NEAR(d.turnDeg, 20.0, 1e-9) << "two turn_left nodes ran in the step";
  EXPECT_NEAR(d.speed, 1.0, 1e-9) << "the speed holds until a node sets it";
  EXPECT_EQ(c.nodeInCharge(), 3);
  // Budget 5: J(1)+P(3)+J(1) = 5 and the processing node after that waits for the next step.
  const auto tight = smallLibrary(1, TimeConfig{TimeModel::Budget, 1, 3, 5, 8});
  GnpController t({tight, wire(*tight, {{0, {1}}, {1, {3, 5, 4}}, {3, {1}}, {4, {1}}, {5, {1}}}), {}, 6.8});
  t.reset(1);
  EXPECT_NEAR(toDrive(t.act(ballAt(-30)), 6.8).turnDeg, 10.0, 1e-9);
  EXPECT_EQ(t.transitions(), 3);
  EXPECT_NEAR(toDrive(t.act(ballAt(30)), 6.8).turnDeg, 10.0, 1e-9) << "carried on: the pending turn_left runs first";
  EXPECT_EQ(t.transitions(), 5);
}

TEST(GnpController, AStepOfTheBudgetModelSpentOnJudgmentsPasses) {
  const auto lib = smallLibrary(1);  // budget 8: J(1) + P(3) + J(1) + P(3)
  GnpController judging({lib, wire(*lib, {{0, {1}}, {1, {2, 2, 2}}, {2, {1, 1}}}), {}, 6.8});  // angle ⇄ distance
  judging.reset(1);
  judging.act(ballAt(0));
  EXPECT_TRUE(judging.stepPassed()) << "8 judgments, no processing node";
  EXPECT_FALSE(judging.avoidanceActed());
  GnpController turning({lib, wire(*lib, {{0, {1}}, {1, {3, 3, 3}}, {3, {1}}}), {}, 6.8});
  turning.reset(1);
  turning.act(ballAt(0));
  EXPECT_FALSE(turning.stepPassed());
}

TEST(GnpController, TheExecutionTimeModelKeepsAProcessingNodeInCharge) {
  const TimeConfig time{TimeModel::ExecutionTime, 1, 3, 8, 8};
  const auto lib = smallLibrary(1, time, 3);
  GnpController c({lib, wire(*lib, {{0, {1}}, {1, {3, 5, 4}}, {3, {1}}, {4, {1}}, {5, {1}}}), {}, 6.8});
  c.reset(1);
  for (int step = 0; step < 3; ++step) {  // turn_left is in charge for 3 steps, whatever the ball does
    EXPECT_NEAR(toDrive(c.act(ballAt(step == 0 ? -30 : 30)), 6.8).turnDeg, 10.0, 1e-9) << step;
  }
  EXPECT_NEAR(toDrive(c.act(ballAt(30)), 6.8).turnDeg, -10.0, 1e-9) << "then the graph judges again";
  EXPECT_FALSE(c.stepPassed());
  // A cycle of judgments only is cut after max_judgments: the step passes with the last command.
  const auto loop = smallLibrary(1, TimeConfig{TimeModel::ExecutionTime, 1, 3, 8, 5});
  GnpController l({loop, wire(*loop, {{0, {1}}, {1, {2, 2, 2}}, {2, {1, 1}}}), {}, 6.8});
  l.reset(1);
  const WheelCommand w = l.act(ballAt(0));
  EXPECT_EQ(l.transitions(), 5);
  EXPECT_TRUE(l.stepPassed()) << "no processing node acted in a step that passed";
  EXPECT_EQ(w.left, 0.0);
  EXPECT_EQ(w.right, 0.0);
  // Before any node has commanded, the step that passes carries on straight at the robot's speed.
  Observation moving = ballAt(0);
  moving.robotSpeed = 1.2;
  l.reset(2);
  const WheelCommand carryOn = l.act(moving);
  EXPECT_DOUBLE_EQ(carryOn.left, 1.2);
  EXPECT_DOUBLE_EQ(carryOn.right, 1.2);
  // After a turn, a cycle repeats the turn (repeat_command), carries straight on (straight_on)
  // or stops the robot (stand_still).
  for (JudgmentCycle cycle : {JudgmentCycle::RepeatCommand, JudgmentCycle::StraightOn, JudgmentCycle::StandStill}) {
    const auto lib2 = smallLibrary(1, TimeConfig{TimeModel::ExecutionTime, 1, 3, 8, 5, cycle});
    // start → angle judgment: left → turn_left → distance judgment ⇄ angle judgment (a cycle once ahead)
    GnpController t({lib2, wire(*lib2, {{0, {1}}, {1, {3, 2, 2}}, {3, {2}}, {2, {1, 1}}}), {}, 6.8});
    t.reset(1);
    EXPECT_NEAR(toDrive(t.act(ballAt(-30)), 6.8).turnDeg, 10.0, 1e-9);
    const Drive next = toDrive(t.act(ballAt(0)), 6.8);  // ahead: distance ⇄ angle, a judgment cycle
    EXPECT_TRUE(t.stepPassed());
    EXPECT_NEAR(next.turnDeg, cycle == JudgmentCycle::RepeatCommand ? 10.0 : 0.0, 1e-9);
    if (cycle == JudgmentCycle::StandStill) {
      EXPECT_EQ(next.speed, 0.0);
    }
  }
}

TEST(GnpController, GnpRlPicksTheBetterSubNodeAndLearnsFromTheReward) {
  const auto lib = smallLibrary(2);
  Individual ind = wire(*lib, {{0, {3}}, {3, {3}}});  // node 3 (turn_left | turn_right) loops on itself
  ind.q[static_cast<std::size_t>(3 * 2 + 1)] = 5.0;   // turn_right is worth more
  GnpLearningConfig learning;
  learning.epsilon = 0.2;
  learning.learn = false;
  GnpController c({lib, ind, learning, 6.8});
  c.reset(7);
  int right = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) right += toDrive(c.act(ballAt(0)), 6.8).turnDeg < 0 ? 1 : 0;
  // Each step runs two visits (budget 8 / cost 3); each picks turn_right with P = 1 − ε/2 = 0.9.
  EXPECT_NEAR(static_cast<double>(right) / n, 0.9 * 0.9, 0.01);
  // With learning, a reward after the step moves Q(previous visit) towards it (SARSA).
  learning.learn = true;
  learning.epsilon = 0.0;
  GnpController l({lib, ind, learning, 6.8});
  l.reset(1);
  const Observation o = ballAt(0);
  const WheelCommand cmd = l.act(o);
  l.learn(Transition{o, cmd, 10.0, o, true, false});  // terminated: no bootstrap
  // The second visit of the step updated the first: 5 + 0.1·(0 + 0.9·5 − 5) = 4.95; the
  // terminal reward then moves it to 4.95 + 0.1·(10 − 4.95).
  EXPECT_NEAR(l.individual().q[3 * 2 + 1], 4.95 + 0.1 * (10.0 - 4.95), 1e-12);
}

TEST(GnpController, AFuzzyJudgmentDrawsBranchesInProportionToTheDegrees) {
  // Two terms crossing at 0: at x = −5 their degrees are 0.75 and 0.25.
  LinguisticVariable v("ball_angle_deg", -180, 180,
                       {{"L", {MembershipShape::LeftShoulder, {-10, 10, 0, 0}}}, {"R", {MembershipShape::RightShoulder, {-10, 10, 0, 0}}}});
  JudgmentFunction fuzzy{"angle_fuzzy", ObservationSource::BallAngle, {}, v, {"L", "R"}, std::nullopt};
  std::vector<ProcessingFunction> processing{{"left", ActionKind::Turn, 10, 0, {}, {}, 1}, {"right", ActionKind::Turn, -10, 0, {}, {}, 1}};
  const auto lib = std::make_shared<const NodeLibrary>(std::vector<JudgmentFunction>{fuzzy}, std::vector<int>{1}, processing,
                                                       std::vector<int>{1, 1}, 1, TimeConfig{TimeModel::Budget, 1, 3, 4, 8});
  Rng rng(1);
  Individual ind = randomIndividual(*lib, rng);
  ind.connections = {1, 2, 3, 1, 1};  // start → J1; J1: L → P2 (left), R → P3 (right); both back to J1
  GnpController c({lib, ind, {}, 6.8});
  c.reset(3);
  const int n = 40000;
  int left = 0;
  for (int i = 0; i < n; ++i) left += toDrive(c.act(ballAt(-5)), 6.8).turnDeg > 0 ? 1 : 0;  // one J + one P per step
  const double expected[2] = {0.75 * n, 0.25 * n};
  const double observed[2] = {static_cast<double>(left), static_cast<double>(n - left)};
  double chi2 = 0.0;
  for (int i = 0; i < 2; ++i) chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
  EXPECT_LT(chi2, 10.83) << "chi-square, 1 degree of freedom, p = 0.001; left " << left;
}

TEST(GnpDot, TheReachableGraphIsExportedAndDrawn) {
  const auto lib = smallLibrary(1);
  const Individual ind = wire(*lib, {{0, {1}}, {1, {3, 5, 4}}, {3, {1}}, {4, {1}}, {5, {1}}});
  const std::string dot = toDot(ind, *lib, "test");
  EXPECT_NE(dot.find("n0 -> n1"), std::string::npos) << dot;
  EXPECT_NE(dot.find("n1 -> n3 [label=\"left\"]"), std::string::npos) << dot;
  EXPECT_EQ(dot.find("n2 ["), std::string::npos) << "node 2 is unreachable";
  EXPECT_NE(dot.find("2 of 7 nodes unreachable"), std::string::npos) << dot;
#if GNPLAB_WITH_RENDER
  for (int drawing = 0; drawing < 2; ++drawing) {  // a second drawing in one process (Graphviz keeps state)
    const Image png = decodePng(renderDotPng(dot));
    EXPECT_GT(png.width, 100);
    EXPECT_GT(png.height, 100);
  }
#endif
}

TEST(ChapterFiveNodes, AvoidanceHeadingsTurnAwayFromEachWall) {
  // Wall 1: 225° or 315°; Wall 2: 135° or 225°; Wall 3: 45° or 135°; Wall 4: 45° or 315°.
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Top, -45), 315) << "heading up and right, the wall on the left";
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Top, 45), 225);
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Right, 45), 135) << "heading right and up, the wall on the right";
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Right, -45), 225);
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Bottom, 45), 45) << "heading down and right, the wall on the right";
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Bottom, -45), 135);
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Left, 45), 315) << "heading left and down, the wall on the right";
  EXPECT_EQ(avoidanceHeadingDeg(Wall::Left, -45), 45);
}

TEST(ChapterFiveNodes, WallJudgmentAvoidanceAndSteeringOnlyPursuit) {
  JudgmentFunction wall{"near_wall", ObservationSource::BallAngle, {}, std::nullopt, {"none", "Wall 1", "Wall 2", "Wall 3", "Wall 4"}, 20.0};
  ProcessingFunction avoid{"avoid_wall1", ActionKind::AvoidWall, 0, 0, {}, {}, 5};
  avoid.wall = Wall::Top;
  avoid.maxTurnDeg = 25;
  ProcessingFunction pursue{"pursue", ActionKind::Controller, 0, 0, [] { return std::make_unique<ConstantController>(ConstantConfig{0.5, 1.0}); },
                            "constant", 1};
  pursue.steeringOnly = true;
  ProcessingFunction speed{"speed_control", ActionKind::SpeedTable, 0, 0, {}, {}, 1};
  const auto lib = std::make_shared<const NodeLibrary>(std::vector<JudgmentFunction>{wall}, std::vector<int>{1},
                                                       std::vector<ProcessingFunction>{avoid, pursue, speed}, std::vector<int>{1, 1, 1}, 1,
                                                       TimeConfig{TimeModel::ExecutionTime, 1, 3, 8, 8});
  // 0 start → 1 wall judgment: none → 4 speed → 3 pursue → 1; Wall 1 → 2 avoid → 1; others → 4.
  GnpController c({lib, wire(*lib, {{0, {1}}, {1, {4, 2, 4, 4, 4}}, {2, {1}}, {3, {1}}, {4, {3}}}), {}, 6.8});
  c.reset(1);
  Observation o = ballAt(0, 60);
  o.wallDistanceCm = 50;  // near no wall
  o.robotSpeed = 1.0;
  EXPECT_EQ(toDrive(c.act(o), 6.8).speed, 2.0) << "none: the speed node, 2.0 beyond 50 cm";
  EXPECT_EQ(c.nodeInCharge(), 4);
  const Drive p = toDrive(c.act(o), 6.8);
  EXPECT_EQ(c.nodeInCharge(), 3);
  EXPECT_NEAR(p.turnDeg, toDrive(WheelCommand{0.5, 1.0}, 6.8).turnDeg, 1e-12) << "the embedded controller's turn";
  EXPECT_EQ(p.speed, 2.0) << "steering only: the speed stays the speed node's";
  // Near Wall 1, heading 60° (up and right: the wall on the left, angle −30): turn towards 315°,
  // at most 25°/step, for the node's 5 steps, the target held though the angle changes sign.
  o.nearestWall = Wall::Top;
  o.wallDistanceCm = 10;
  o.wallAnglesDeg = {-30, 0, 0, 0};
  o.robotHeadingDeg = 60;
  EXPECT_NEAR(toDrive(c.act(o), 6.8).turnDeg, -25.0, 1e-12);
  EXPECT_EQ(c.nodeInCharge(), 2);
  for (double heading : {35.0, 10.0, 345.0}) {
    o.robotHeadingDeg = heading;
    o.wallAnglesDeg = {heading < 180 ? heading - 90 : heading - 450, 0, 0, 0};
    EXPECT_NEAR(toDrive(c.act(o), 6.8).turnDeg, -25.0, 1e-12) << heading;
  }
  o.robotHeadingDeg = 320;  // 5° short of 315°: the last step turns only that far
  EXPECT_NEAR(toDrive(c.act(o), 6.8).turnDeg, -5.0, 1e-12);
  EXPECT_EQ(c.nodeInCharge(), 2) << "still the avoidance node: its 5 steps";
}

TEST(ChapterFiveNodes, ATrainedNodeIsGreedyInTrainingAndFollowsItsTestPolicyInTests) {
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  const ProcessingFunction& node = s.controller.gnp->library->processing().back();
  ASSERT_EQ(node.name, "fuzzy_rl_pursuit");
  EXPECT_TRUE(node.steeringOnly);
  const std::unique_ptr<Controller> made = node.makeController();
  auto& rl = dynamic_cast<FuzzyRlController&>(*made);
  EXPECT_EQ(rl.params().policy.kind, PolicyKind::Greedy);
  ASSERT_TRUE(rl.params().testPolicy.has_value());
  EXPECT_EQ(rl.params().testPolicy->kind, PolicyKind::EpsilonGreedy);
  EXPECT_FALSE(rl.params().learn);
  // Greedy: the same observation gives the same turn every time; ε-greedy sometimes another.
  const auto turns = [&](bool testing) {
    rl.setTesting(testing);
    rl.reset(3);
    std::set<double> seen;
    for (int i = 0; i < 200; ++i) seen.insert(toDrive(rl.act(ballAt(-60)), 6.8).turnDeg);
    return seen.size();
  };
  EXPECT_EQ(turns(false), 1u);
  EXPECT_GT(turns(true), 1u);
}

}  // namespace gnplab::gnp
