// Chapter 5 (thesis chapter 5): the fitness of Pseudo code 13, hill climbing (Pseudo code 14) and the
// evolution around them, on the shipped ch5 scenario's node set.
#include "evolution/hill_climbing.hpp"

#include <gtest/gtest.h>

#include "controllers/gnp/gnp_controller.hpp"
#include "evolution/gnp_evolution.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::evolution {

namespace {

const Scenario& chapterFive() {
  static const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch5_gnp_fuzzy_rl.yaml");
  return s;
}

Problem chapterFiveProblem() {
  const Scenario& s = chapterFive();
  return Problem{s.world, s.task, s.evolution->fitness};
}

Observation at(double wallDistance, double wallAngle, double ballAngle, double ballDistance, double speed) {
  Observation o;
  o.wallDistanceCm = wallDistance;
  o.wallAngleDeg = wallAngle;
  o.ballAngleDeg = ballAngle;
  o.ballDistanceCm = ballDistance;
  o.robotSpeed = speed;
  return o;
}

/// A GNP scenario of one judgment (ball_angle, two branches) and one processing node (fast: 2
/// cm/step, no turn) in the execution-time model, a step spent in judgments moving as `cycle`
/// says; `rest`: the task and what follows it. Node ids: 0 start, 1 ball_angle, 2 fast.
Scenario oneJudgmentOneNode(const std::string& cycle, const std::string& rest) {
  return parseScenario(R"(version: 2
name: one_judgment_one_node
world: {backend: kinematic}
controller:
  type: gnp
  time: {model: execution_time, max_judgments: 8, judgment_cycle: )" +
                           cycle + R"(}
  judgments:
    - {name: ball_angle, input: ball_angle_deg, thresholds: [0], nodes: 1}
  processing:
    - {name: fast, speed: 2.0, nodes: 1}
)" + rest,
                       "one_judgment_one_node.yaml");
}

/// start → fast → `afterFast`; the judgment's branches lead back to itself (with afterFast = 1:
/// one step of fast, then a judgment cycle for ever).
gnp::Individual fastThen(const gnp::NodeLibrary& library, int afterFast) {
  gnp::Individual ind;
  ind.connections.assign(static_cast<std::size_t>(library.connectionCount()), 1);
  ind.connections[static_cast<std::size_t>(library.connectionOffset(0, 0))] = 2;
  ind.connections[static_cast<std::size_t>(library.connectionOffset(2, 0))] = afterFast;
  ind.q.assign(static_cast<std::size_t>(library.size() * library.subNodes()), 0.0);
  return ind;
}

}  // namespace

TEST(WallsPursuitFitness, TheBallRewardOfTable5_1) {
  EXPECT_DOUBLE_EQ(fuzzyBallReward(0), 8.0) << "Small";
  EXPECT_DOUBLE_EQ(fuzzyBallReward(-10), 8.0);
  EXPECT_DOUBLE_EQ(fuzzyBallReward(30), 4.0) << "Medium";
  EXPECT_DOUBLE_EQ(fuzzyBallReward(-90), 0.0) << "Large";
  EXPECT_DOUBLE_EQ(fuzzyBallReward(180), 0.0);
  EXPECT_DOUBLE_EQ(fuzzyBallReward(20), 6.0) << "half Small, half Medium";
  EXPECT_DOUBLE_EQ(fuzzyBallReward(60), 2.0) << "half Medium, half Large";
}

TEST(WallsPursuitFitness, EachTermOfPseudoCode13) {
  const double tol = 0.25;
  // Far from every wall, ball dead ahead, at the table's speed (2.0 beyond 50 cm), closing in.
  const Observation before = at(60, 0, 0, 80, 2.0);
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(60, 0, 0, 78, 2.0), tol), 8.0 + 6.0) << "1 (far): ball reward; 2: speed";
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(60, 0, 0, 78, 1.0), tol), 8.0) << "2: not the table's speed";
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(60, 0, 0, 82, 1.0), tol), 8.0 - 15.0) << "4: moved away from the ball";
  // Within 20 cm of a wall: heading away gets 20 + the ball reward, heading towards it nothing.
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(18, 120, 90, 78, 1.0), tol), 20.0 + 0.0) << "1 (near, away)";
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(18, 90, 0, 78, 1.0), tol), 20.0 + 8.0) << "|angle| = 90 counts as away";
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(18, 30, 0, 78, 1.0), tol), 0.0) << "1 (near, towards)";
  // Within 15 cm: −50 on top.
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(10, 30, 0, 78, 1.0), tol), -50.0) << "3";
  EXPECT_DOUBLE_EQ(wallsPursuitFinalFitness(12.5), 500.0 - 125.0) << "5: at the end";
  // The accumulator adds the steps and the end.
  FitnessConfig c;
  c.kind = FitnessKind::WallsPursuitSpeed;
  FitnessAccumulator f(c);
  f.begin(before, 2);
  f.add(at(60, 0, 0, 78, 2.0));
  f.add(at(10, 30, 0, 79, 1.5));
  EXPECT_DOUBLE_EQ(f.fitness(), 14.0 + (-50.0 - 15.0) + 500.0 - 790.0);
  f.add(at(10, 30, 0, 80, 1.5));
  EXPECT_DOUBLE_EQ(f.fitness(), 14.0 + 2 * (-50.0 - 15.0) + 500.0 - 800.0) << "every step is scored";
  // §5.3.3's variants: without rules 3 and 4, and paying for an avoidance node's step near a wall.
  EXPECT_DOUBLE_EQ(wallsPursuitStepFitness(before.ballDistanceCm, at(10, 30, 0, 80, 1.0), tol, false), 0.0) << "no −50, no −15";
  c.avoidanceReward = 20.0;
  FitnessAccumulator a(c);
  a.begin(before, 3);
  a.add(at(18, 120, 90, 78, 1.0), true);   // near, an avoidance node: 20 + 0 (rule 1) + 20
  a.add(at(25, 120, 90, 78, 1.0), true);   // an avoidance node, but 25 cm from the wall: 0 (ball reward at 90°)
  a.add(at(18, 120, 90, 78, 1.0), false);  // near, no avoidance node: 20
  EXPECT_DOUBLE_EQ(a.fitness(), 40.0 + 0.0 + 20.0 + 500.0 - 780.0);
}

// A judgment cycle that carries the robot into Wall 1 and keeps it there scores what a processing
// node commanding the same motion scores: every step pays Pseudo code 13's −50 near the wall.
// (When the steps of a judgment cycle went unscored, evolution parked individuals at walls so.)
TEST(WallsPursuitFitness, AJudgmentCycleDrivingIntoAWallScoresNoMoreThanAProcessingNodeDoingTheSame) {
  const Scenario s = oneJudgmentOneNode("straight_on", R"(task:
  environments:
    - {name: at_wall1, robot: {x: 110, y: 120, speed: 2, heading_deg: 90}, ball: {x: 110, y: 40}, steps: 100}
)");
  const gnp::NodeLibrary& library = *s.controller.gnp->library;
  ASSERT_EQ(library.size(), 3);  // 0 start, 1 ball_angle, 2 fast
  gnp::Individual cycle = fastThen(library, 1);  // … the judgment, whose branches lead back to itself: a cycle
  gnp::Individual node = fastThen(library, 2);   // … itself: the node commands every step
  FitnessConfig fitness;
  fitness.kind = FitnessKind::WallsPursuitSpeed;
  GnpEvaluator evaluator(Problem{s.world, s.task, fitness}, *s.controller.gnp, 1);
  const double byCycle = evaluator.evaluateOne(cycle, 1, 0, 0);
  const double byNode = evaluator.evaluateOne(node, 1, 0, 1);
  EXPECT_LE(byCycle, byNode);
  EXPECT_EQ(byCycle, byNode) << "the same motion, the same score";
  // 100 steps, about 65 of them against the wall (−50, and −15 or nothing for the ball behind):
  // far below what the end alone (500 − 10 · 140) pays.
  EXPECT_LT(byNode, 500.0 - 10.0 * 130.0 - 50.0 * 50);
  // The cycle's steps did pass in the judgment cycle.
  gnp::GnpConfig config = *s.controller.gnp;
  config.individual = cycle;
  gnp::GnpController controller(config);
  controller.reset(1);
  Observation o;
  o.ballAngleDeg = 180;
  controller.act(o);
  EXPECT_FALSE(controller.stepPassed()) << "the first step is fast's";
  controller.act(o);
  EXPECT_TRUE(controller.stepPassed()) << "then the judgment cycle's";
}

// Appendix B's reading, measured as an option: the robot stands still in a step spent in
// judgments and the step scores nothing. Unscored steps are refused for a robot that moves in them.
TEST(WallsPursuitFitness, UnscoredJudgmentCyclesOnlyForARobotThatStandsStillInThem) {
  const std::string rest = R"(task:
  environments:
    - {name: open, robot: {x: 110, y: 90, speed: 2, heading_deg: 0}, ball: {x: 150, y: 90}, steps: 50}
  test_environments:
    - {name: test, robot: {x: 110, y: 90, speed: 2, heading_deg: 0}, ball: {x: 150, y: 90}, steps: 50}
evolution:
  generations: 1
  fitness: {name: walls_pursuit_speed, score_judgment_cycles: false}
)";
  try {
    oneJudgmentOneNode("straight_on", rest);
    ADD_FAILURE() << "unscored cycles of a moving robot were accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("score_judgment_cycles"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stand_still"), std::string::npos) << e.what();
  }
  const Scenario s = oneJudgmentOneNode("stand_still", rest);
  gnp::Individual cycle = fastThen(*s.controller.gnp->library, 1);  // one step of fast, then standing
  GnpEvaluator unscored(Problem{s.world, s.task, s.evolution->fitness}, *s.controller.gnp, 1);
  FitnessConfig scoredConfig = s.evolution->fitness;
  scoredConfig.scoreJudgmentCycles = true;
  GnpEvaluator scored(Problem{s.world, s.task, scoredConfig}, *s.controller.gnp, 1);
  const double u = unscored.evaluateOne(cycle, 1, 0, 0), all = scored.evaluateOne(cycle, 1, 0, 0);
  // After fast's step the robot stands 38 cm short of the ball, facing it: scored, each of the 49
  // standing steps earns the ball reward 8 (no speed reward, no penalty); unscored, none does.
  EXPECT_NEAR(all - u, 49 * 8.0, 1e-9) << "the 49 standing steps, each the ball reward of facing it";
}

TEST(HillClimbing, NeverLowersTheFitnessAndSkipsOnlyWhatCannotMatter) {
  const Scenario& s = chapterFive();
  const gnp::NodeLibrary& library = *s.controller.gnp->library;
  GnpEvaluator evaluator(chapterFiveProblem(), *s.controller.gnp, 2);
  Rng rng(3);
  const gnp::Individual start = gnp::randomIndividual(library, rng);
  const HillClimbResult fast = hillClimb(start, library, evaluator, 7, 1, 0, true);
  const HillClimbResult full = hillClimb(start, library, evaluator, 7, 1, 0, false);
  std::vector<gnp::Individual> one{start};
  std::vector<double> f;
  std::vector<std::vector<std::uint8_t>> used;
  evaluator.evaluateAlike(one, f, used, 7, 1, std::vector<std::uint64_t>{0});
  EXPECT_GE(fast.fitness, f.front());
  EXPECT_EQ(fast.individual, full.individual) << "skipping never-read connections changes nothing";
  EXPECT_EQ(fast.fitness, full.fitness);
  EXPECT_GT(fast.skippedEvaluations, 0);
  EXPECT_EQ(fast.evaluations + fast.skippedEvaluations, full.evaluations);
  std::printf("hill climbing: fitness %.1f -> %.1f, %ld candidates simulated, %ld skipped (full search: %ld)\n", f.front(), fast.fitness,
              fast.evaluations, fast.skippedEvaluations, full.evaluations);
}

TEST(HillClimbing, TheSameForOneAndTwoThreads) {
  const Scenario& s = chapterFive();
  const gnp::NodeLibrary& library = *s.controller.gnp->library;
  GnpEvaluator one(chapterFiveProblem(), *s.controller.gnp, 1), two(chapterFiveProblem(), *s.controller.gnp, 2);
  Rng rng(4);
  const gnp::Individual start = gnp::randomIndividual(library, rng);
  const HillClimbResult a = hillClimb(start, library, one, 9, 6, 1), b = hillClimb(start, library, two, 9, 6, 1);
  EXPECT_EQ(a.individual, b.individual);
  EXPECT_EQ(a.fitness, b.fitness);
}

// Climbing several individuals together (one batch per connection for all of them) is climbing
// each on its own: the same individuals, fitness and counts.
TEST(HillClimbing, ClimbsTogetherAsOneByOne) {
  const Scenario& s = chapterFive();
  const gnp::NodeLibrary& library = *s.controller.gnp->library;
  GnpEvaluator evaluator(chapterFiveProblem(), *s.controller.gnp, 2);
  Rng rng(5);
  std::vector<gnp::Individual> starts;
  for (int i = 0; i < 3; ++i) starts.push_back(gnp::randomIndividual(library, rng));
  const std::vector<HillClimbResult> together = hillClimbTogether(starts, library, evaluator, 9, 6, 2);
  ASSERT_EQ(together.size(), 3u);
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const HillClimbResult alone = hillClimb(starts[r], library, evaluator, 9, 6, 2 + r);
    EXPECT_EQ(together[r].individual, alone.individual) << "climb " << r;
    EXPECT_EQ(together[r].fitness, alone.fitness) << "climb " << r;
    EXPECT_EQ(together[r].evaluations, alone.evaluations) << "climb " << r;
    EXPECT_EQ(together[r].skippedEvaluations, alone.skippedEvaluations) << "climb " << r;
  }
  EXPECT_NE(together[0].individual, together[1].individual);
}

TEST(HillClimbing, ClimbsTheFittestOrTheFittestOfDifferentFitness) {
  const std::vector<double> fitness{5, 7, 7, 3, 7, 5, 1};
  const std::vector<std::size_t> ranked{1, 2, 4, 0, 5, 3, 6};
  EXPECT_EQ(hillClimbTargets(ranked, fitness, 3, false), (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(hillClimbTargets(ranked, fitness, 3, true), (std::vector<std::size_t>{1, 0, 3}));
  EXPECT_EQ(hillClimbTargets(ranked, fitness, 10, true), (std::vector<std::size_t>{1, 0, 3, 6}));  // only four values
  EXPECT_EQ(hillClimbTargets(ranked, fitness, 10, false).size(), 7u);
}

TEST(HillClimbing, AnEvolutionClimbsItsElitesOnTheGenerationsItSays) {
  const Scenario& s = chapterFive();
  EvolutionConfig c = s.evolution->generation;
  c.generations = 7;
  c.elites = 3;
  c.mutants = 17;
  c.crossovers = 20;
  GnpEvaluator evaluator(chapterFiveProblem(), *s.controller.gnp, 2);
  GnpEvolution evolution(c, s.controller.gnp->library, evaluator, 5);
  std::vector<GenerationStats> stats;
  while (!evolution.done()) stats.push_back(evolution.runGeneration());
  for (const GenerationStats& g : stats) {
    EXPECT_EQ(g.hillClimbed, g.generation == 1 || g.generation == 5) << g.generation << ": Appendix B's code climbs at 1, 5, 10, …";
    EXPECT_GE(g.top[0], g.top[1]);
    EXPECT_GE(g.top[1], g.top[2]);
  }
  for (std::size_t k = 1; k < stats.size(); ++k) {
    EXPECT_GE(stats[k].best, stats[k - 1].best) << "kept elites keep their fitness: the best never falls";
  }
  EXPECT_GT(stats[0].hillClimbEvaluations, 0);
}

TEST(HillClimbing, EachScheduleClimbsTheGenerationsItsSourceSays) {
  EvolutionConfig c;
  c.hillClimbEvery = 5;
  const auto climbed = [&](HillClimbSchedule schedule) {
    c.hillClimbSchedule = schedule;
    std::vector<int> out;
    for (int g = 1; g <= 21; ++g) {
      if (c.hillClimbs(g)) out.push_back(g);
    }
    return out;
  };
  EXPECT_EQ(climbed(HillClimbSchedule::ThesisCode), (std::vector<int>{1, 5, 10, 15, 20})) << "Appendix B's code";
  EXPECT_EQ(climbed(HillClimbSchedule::ThesisText), (std::vector<int>{5, 10, 15, 20})) << "§5.4's text";
  EXPECT_EQ(climbed(HillClimbSchedule::FromFirst), (std::vector<int>{1, 6, 11, 16, 21}));
  c.hillClimbEvery = 0;
  EXPECT_TRUE(climbed(HillClimbSchedule::ThesisCode).empty());
}

}  // namespace gnplab::evolution
