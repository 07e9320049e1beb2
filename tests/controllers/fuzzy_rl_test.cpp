// Algorithms 2a and 2b (thesis §3.3.1–3.4): unit checks of how they act, and a short seeded
// behaviour test that Fuzzy-RL learns ball pursuit.
#include "controllers/fuzzy_rl_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>

#include "sim/episode.hpp"
#include "tools/experiment/run.hpp"
#include "tests/support/scenario_support.hpp"

namespace gnplab {

namespace {

const Scenario& fuzzyRlScenario() {
  static const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/sec3_3_fuzzy_rl.yaml");
  return s;
}

/// The configuration of the shipped Fuzzy-RL controller.
FuzzyRlConfig fuzzyRlConfig() { return test::makeControllerAs<FuzzyRlController>(fuzzyRlScenario())->params(); }

FuzzyRlConfig greedyWithTable(FuzzyRlMode mode, const std::vector<std::pair<int, int>>& bestActions) {
  FuzzyRlConfig p = fuzzyRlConfig();
  p.mode = mode;
  p.policy.kind = PolicyKind::Greedy;
  std::vector<double> q(static_cast<std::size_t>(p.state.front().variable.size()) * p.actionsDeg.size(), 0.0);
  for (const auto& [state, action] : bestActions) q[static_cast<std::size_t>(state) * p.actionsDeg.size() + static_cast<std::size_t>(action)] = 1.0;
  p.initialTable = q;
  return p;
}

double turnAt(FuzzyRlController& c, double angle) {
  Observation o;
  o.ballAngleDeg = angle;
  c.act(o);
  return c.lastTurnDeg();
}

struct Learning {
  double late = 0.0;         ///< mean |angle| from step 1001 on
};

Learning learn(FuzzyRlMode mode, std::uint64_t seed, long steps, bool learning = true) {
  const Scenario& s = fuzzyRlScenario();
  FuzzyRlConfig config = fuzzyRlConfig();
  config.mode = mode;
  config.learn = learning;
  const auto world = makeWorld(s.world);
  FuzzyRlController c(config);
  world->reset(test::firstStart(s));
  c.reset(seed);
  Learning out;
  long lateSteps = 0;
  runEpisode(*world, c, steps, s.task.reward, [&](const StepView& v) {
    if (v.state.step > 1000) out.late += std::abs(v.after.ballAngleDeg), ++lateSteps;
  });
  out.late /= static_cast<double>(lateSteps);
  return out;
}

}  // namespace

TEST(FuzzyRl, FuzzifiedInputAppliesTheStrongestSetsActionAsIs) {
  // States NL NM NS ZE PS PM PL = 0..6; actions 0 +1 −1 +5 −5 +25 −25 = 0..6.
  FuzzyRlController c(greedyWithTable(FuzzyRlMode::FuzzifiedInput, {{3, 3}, {2, 5}}));
  c.reset(1);
  EXPECT_EQ(turnAt(c, 0.0), 5.0);     // ZE → +5
  EXPECT_EQ(turnAt(c, -14.0), 25.0);  // NS (0.93) beats ZE (0.07) → +25, no blending
}

TEST(FuzzyRl, FuzzyRlBlendsTheProposalsOfEveryFiringSet) {
  FuzzyRlController c(greedyWithTable(FuzzyRlMode::FuzzyRl, {{2, 3}, {3, 0}}));
  c.reset(1);
  // −7.5°: NS 0.5 proposes +5, ZE 0.5 proposes 0 → (0.5·5 + 0.5·0) / 1 = 2.5.
  EXPECT_DOUBLE_EQ(turnAt(c, -7.5), 2.5);
  // −12°: NS 0.8 (+5), ZE 0.2 (0) → 4.
  EXPECT_DOUBLE_EQ(turnAt(c, -12.0), 4.0);
}

TEST(FuzzyRl, OnlyTheMainPairLearnsAndLearningCanBeOff) {
  FuzzyRlConfig p = fuzzyRlConfig();
  FuzzyRlController c(p);
  c.reset(3);
  Observation before, after;
  before.ballAngleDeg = -12.0;  // main state NS (2)
  after.ballAngleDeg = -6.0;
  const WheelCommand cmd = c.act(before);
  c.learn(Transition{before, cmd, 10.0, after, false, false});
  for (int s = 0; s < 7; ++s) {
    for (int a = 0; a < 7; ++a) {
      if (s != 2) {
        EXPECT_EQ(c.learner().q(s, a), 0.0) << s << "," << a;
      }
    }
  }
  double learned = 0.0;
  for (int a = 0; a < 7; ++a) learned += c.learner().q(2, a);
  EXPECT_DOUBLE_EQ(learned, 0.1 * 10.0);  // α·δ·e with δ = 10 and e = 1
  p.learn = false;
  FuzzyRlController frozen(p);
  frozen.reset(3);
  const WheelCommand cmd2 = frozen.act(before);
  frozen.learn(Transition{before, cmd2, 10.0, after, false, false});
  for (double v : frozen.learner().table()) EXPECT_EQ(v, 0.0);
}

TEST(FuzzyRl, SameSeedSameRunOtherSeedOtherRun) {
  const Learning a = learn(FuzzyRlMode::FuzzyRl, 7, 1200);
  const Learning b = learn(FuzzyRlMode::FuzzyRl, 7, 1200);
  const Learning c = learn(FuzzyRlMode::FuzzyRl, 8, 1200);
  EXPECT_EQ(a.late, b.late);
  EXPECT_NE(a.late, c.late);
}

TEST(FuzzyRl, LearnsBallPursuitAndBeatsRlWithFuzzifiedInput) {
  // The thesis (Fig. 3.11, 3.13): the windowed mean |angle| drops sharply, then Fuzzy-RL holds
  // about 5° and RL with fuzzified input about 15°. Five seeds of 3000 steps on the kinematic
  // model (a robot turning 25° at once orbits the ball, so some seeds learn slower: see the
  // next test); measured: late 2b 1.9–22.4° (mean 11.5°), late 2a 16.6–40.8° (mean 26.2°), the
  // same controller not learning 93–108°.
  double lateFuzzyRl = 0.0, lateFuzzified = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Learning fr = learn(FuzzyRlMode::FuzzyRl, seed, 3000);
    const Learning fi = learn(FuzzyRlMode::FuzzifiedInput, seed, 3000);
    const Learning untrained = learn(FuzzyRlMode::FuzzyRl, seed, 3000, /*learning=*/false);
    EXPECT_GT(untrained.late, 45.0) << "seed " << seed << ": without learning the robot does not pursue";
    EXPECT_LT(fr.late, 30.0) << "seed " << seed;
    lateFuzzyRl += fr.late / 5.0;
    lateFuzzified += fi.late / 5.0;
  }
  EXPECT_LT(lateFuzzyRl, 15.0);
  EXPECT_LT(lateFuzzyRl, lateFuzzified);
}

TEST(FuzzyRlStates, ChapterFourHas105StatesNumberedAsTable4_1) {
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml");
  const auto c = test::makeControllerAs<FuzzyRlController>(s);
  const FuzzyStateSpace& space = c->stateSpace();
  ASSERT_EQ(space.size(), 105);
  EXPECT_EQ(c->learner().states(), 105);
  const char* distance[] = {"NEAR", "MEDIUM", "FAR"};
  const char* wall[] = {"PL", "PM", "SMALL", "NM", "NL"};
  const char* ball[] = {"PL", "PM", "PS", "ZE", "NS", "NM", "NL"};
  for (int d = 0; d < 3; ++d) {
    for (int w = 0; w < 5; ++w) {
      for (int b = 0; b < 7; ++b) {
        const int id = space.stateOf({d, w, b});
        EXPECT_EQ(id, d * 35 + w * 7 + b);
        EXPECT_EQ(space.stateName(id), std::string(distance[d]) + "." + wall[w] + "." + ball[b]);
      }
    }
  }
  // 5 cm from the wall, heading at it, the ball dead ahead: NEAR.SMALL.ZE = 0·35 + 2·7 + 3.
  Observation o;
  o.wallDistanceCm = 5;
  o.wallAngleDeg = 0;
  o.ballAngleDeg = 0;
  FuzzyStateSpace::Degrees degrees{};
  EXPECT_EQ(space.fuzzify(o, degrees), 17);
  // Between sets on two inputs: four combinations fire, each with min(0.5, 1, 0.5) = 0.5.
  o.wallDistanceCm = 20;  // NEAR 0.5, MEDIUM 0.5
  o.ballAngleDeg = 7.5;   // ZE 0.5, PS 0.5
  space.fuzzify(o, degrees);
  std::vector<std::pair<int, double>> firing;
  space.forEachFiring(degrees, [&](int state, double mu) { firing.emplace_back(state, mu); });
  const std::vector<std::pair<int, double>> expected{{0 * 35 + 2 * 7 + 2, 0.5}, {0 * 35 + 2 * 7 + 3, 0.5}, {1 * 35 + 2 * 7 + 2, 0.5}, {1 * 35 + 2 * 7 + 3, 0.5}};
  EXPECT_EQ(firing, expected);
}

TEST(FuzzyRlStates, ProductAndAndOneInputAreCasesOfTheSameCode) {
  const LinguisticVariable v("ball_angle_deg", -180, 180, {{"L", {MembershipShape::LeftShoulder, {-10, 10, 0, 0}}},
                                                           {"R", {MembershipShape::RightShoulder, {-10, 10, 0, 0}}}});
  const FuzzyStateSpace one({{v, ObservationSource::BallAngle}});
  const FuzzyStateSpace two({{v, ObservationSource::BallAngle}, {v, ObservationSource::WallAngle}}, FuzzyAnd::Product);
  Observation o;
  o.ballAngleDeg = -5;  // L 0.75, R 0.25
  o.wallAngleDeg = 5;   // L 0.25, R 0.75
  FuzzyStateSpace::Degrees d{};
  EXPECT_EQ(one.fuzzify(o, d), 0);
  double total = 0.0;
  one.forEachFiring(d, [&](int, double mu) { total += mu; });
  EXPECT_DOUBLE_EQ(total, 1.0);
  EXPECT_EQ(two.fuzzify(o, d), 1) << "L for the ball, R for the wall: 0·2 + 1";
  std::vector<double> mus;
  two.forEachFiring(d, [&](int, double mu) { mus.push_back(mu); });
  EXPECT_EQ(mus, (std::vector<double>{0.75 * 0.25, 0.75 * 0.75, 0.25 * 0.25, 0.25 * 0.75}));
}

TEST(FuzzyRlStates, WallHysteresisKeepsACornerFromFlippingTheState) {
  // In the corner of Walls 2 and 3 the nearest wall alternates while the robot dithers; the wall
  // inputs then alternate between the two walls' angles, and so does the state.
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml");
  const auto statesVisited = [&](double hysteresisCm) {
    FuzzyRlConfig config = test::makeControllerAs<FuzzyRlController>(s)->params();
    config.wallHysteresisCm = hysteresisCm;
    FuzzyRlController c(config);
    c.reset(1);
    for (int step = 0; step < 20; ++step) {
      Observation o;
      const bool right = step % 2 == 0;
      o.wallDistancesCm = {175, right ? 5.0 : 5.1, right ? 5.1 : 5.0, 215};
      o.wallAnglesDeg = {0, -30, 60, 0};  // Wall 2 nearly ahead on the left, Wall 3 to the right
      o.nearestWall = right ? Wall::Right : Wall::Bottom;
      o.wallDistanceCm = 5.0;
      o.wallAngleDeg = right ? -30 : 60;
      c.act(o);
    }
    int visited = 0;
    for (long v : c.visits()) visited += v > 0 ? 1 : 0;
    return visited;
  };
  EXPECT_EQ(statesVisited(0.0), 2) << "without hysteresis the state flips with the nearest wall";
  EXPECT_EQ(statesVisited(3.0), 1) << "with it the remembered wall holds";
}

namespace {

/// A chapter 4 scenario cut to its first `episodes` learning episodes, with the given seed.
Scenario chapterFour(const char* file, std::size_t episodes, std::uint64_t seed) {
  Scenario s = loadScenario(std::string(GNPLAB_SOURCE_DIR "/scenarios/") + file);
  s.task.environments.resize(std::min(episodes, s.task.environments.size()));
  s.seed = seed;
  return s;
}

/// The mean of a metric over windows [from, to) of a run's training.
double meanOver(const std::vector<SpanMetrics>& windows, std::size_t from, std::size_t to, std::size_t metric) {
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k) sum += kSpanMetrics[metric].value(windows[k]);
  return sum / static_cast<double>(to - from);
}

}  // namespace

TEST(FuzzyRlWalls, LearningLowersTheCloseToWallCountAndTheAngleFromBall) {
  // The unrestricted run (thesis chapter 4, Figures 4.6 and 4.8): the first 20 episodes of 500 steps
  // against the last 20 of 300, over three seeds.
  const std::size_t close = metricIndex("wall_close_steps");
  double closeFirst = 0, closeLast = 0, angleFirst = 0, angleLast = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Scenario s = chapterFour("ch4_fuzzy_rl_walls.yaml", 300, seed);
    s.task.testEnvironments.clear();
    const std::vector<SpanMetrics> w = runScenario(s, RunRecording{.keepTraces = false, .traceFolder = {}}).trainingWindows();
    ASSERT_EQ(w.size(), 300u);
    closeFirst += meanOver(w, 0, 20, close) / 3;
    closeLast += meanOver(w, 280, 300, close) / 3;
    angleFirst += meanOver(w, 0, 20, kBallAngleMetric) / 3;
    angleLast += meanOver(w, 280, 300, kBallAngleMetric) / 3;
  }
  std::printf("close-to-wall steps per window %.1f -> %.1f, |angle from ball| %.1f -> %.1f deg\n", closeFirst, closeLast, angleFirst,
              angleLast);
  EXPECT_LT(closeLast, 0.5 * closeFirst);
  EXPECT_LT(angleLast, 0.5 * angleFirst);
}

TEST(FuzzyRlWalls, TheBandRunKeepsOffTheWallsBetterThanPursuitAlone) {
  // Chapter 4's restricted run against the chapter 3 Fuzzy-RL learning on the same episodes,
  // on the held-out tests with the ball near each wall and at the centre, over three seeds.
  const auto measure = [](const char* file) {
    MetricValues sum{};
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const MetricValues m = runScenario(chapterFour(file, 2000, seed), RunRecording{.keepTraces = false, .traceFolder = {}}).meanTotal(true);
      for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += m[i] / 3;
    }
    return sum;
  };
  const MetricValues walls = measure("ch4_fuzzy_rl_walls_band.yaml");
  const MetricValues pursuit = measure("ch4_pursuit_only.yaml");
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) {
    std::printf("%-24s ch4 %8.1f  pursuit only %8.1f\n", std::string(kSpanMetrics[i].name).c_str(), walls[i], pursuit[i]);
  }
  const std::size_t close = metricIndex("wall_close_steps"), contact = metricIndex("wall_contact_steps");
  EXPECT_LT(walls[contact], 0.5 * pursuit[contact]);
  EXPECT_LT(walls[close], pursuit[close]);
  EXPECT_LT(walls[kBallAngleMetric], 45.0) << "and still pursues the ball";
}

// Figure 4.8's falling close-to-wall count in the band run comes with Pseudo code 9 as its text
// reads (pursuit only far *and* heading away): the count falls during training, as in the
// thesis, while pursuit is given up. gnplab's reading (far *or* heading away) keeps pursuing a
// ball that lives in the band, and with it the count, high. 300 episodes, three seeds.
TEST(FuzzyRlWalls, TheBandRunAsTheTextReadsLearnsToKeepOffTheWallsAndGivesUpPursuit) {
  EXPECT_EQ(test::scenarioSettings("ch4_fuzzy_rl_walls_band_as_written.yaml", {"name:", "  reward:"}),
            test::scenarioSettings("ch4_fuzzy_rl_walls_band.yaml", {"name:", "  reward:"}))
      << "the band run but for the reward";
  const std::size_t close = metricIndex("wall_close_steps");
  const auto curve = [&](const char* file) {
    std::array<double, 4> out{};  // close-to-wall first 20, last 20; |angle from ball| first 20, last 20
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Scenario s = chapterFour(file, 300, seed);
      s.task.testEnvironments.clear();
      const std::vector<SpanMetrics> w = runScenario(s, RunRecording{.keepTraces = false, .traceFolder = {}}).trainingWindows();
      out[0] += meanOver(w, 0, 20, close) / 3;
      out[1] += meanOver(w, 280, 300, close) / 3;
      out[2] += meanOver(w, 0, 20, kBallAngleMetric) / 3;
      out[3] += meanOver(w, 280, 300, kBallAngleMetric) / 3;
    }
    std::printf("%s: close-to-wall %.1f -> %.1f, |angle from ball| %.1f -> %.1f deg\n", file, out[0], out[1], out[2], out[3]);
    return out;
  };
  const auto text = curve("ch4_fuzzy_rl_walls_band_as_written.yaml");
  const auto ours = curve("ch4_fuzzy_rl_walls_band.yaml");
  EXPECT_LT(text[1], 0.25 * text[0]) << "the text's reading: the count falls (Fig. 4.8)";
  EXPECT_GT(ours[1], 0.75 * ours[0]) << "gnplab's: it stays high, the ball being in the band";
  EXPECT_GT(text[3], 60.0) << "the text's reading gives up pursuit";
  EXPECT_LT(ours[3], 0.75 * ours[2]) << "gnplab's pursues better as it learns";
}

// Why 2b on the kinematic model learns within the thesis's 500 steps (Figs. 3.11/3.13) in only
// some seeds: its 25° actions turn the robot at once, and close to the ball it orbits it. With
// Box2D's drive limits on the same model (a turn builds up over steps) it learns in time in
// nearly every seed. Learned: a mean |angle from ball| below 20° over steps 501–1000; 10 seeds.
TEST(FuzzyRl, TheKinematicModelsInstantTurnsAreWhatSlowsLearningInSomeSeeds) {
  const auto learnedBy1000 = [](const char* file) {
    int learned = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      Scenario s = loadScenario(std::string(GNPLAB_SOURCE_DIR "/scenarios/") + file);
      s.seed = seed;
      const std::vector<SpanMetrics> w = runScenario(s, RunRecording{.keepTraces = false, .traceFolder = {}}).trainingWindows();
      double angle = 0.0;
      for (std::size_t k = 10; k < 20; ++k) angle += kSpanMetrics[kBallAngleMetric].value(w[k]) / 10;  // steps 501–1000
      learned += angle < 20.0;
    }
    return learned;
  };
  EXPECT_EQ(test::scenarioSettings("sec3_3_fuzzy_rl_drive_limits.yaml", {"name:", "  kinematic:"}),
            test::scenarioSettings("sec3_3_fuzzy_rl.yaml", {"name:"}))
      << "2b's scenario but for the drive limits";
  const int plain = learnedBy1000("sec3_3_fuzzy_rl.yaml"), limited = learnedBy1000("sec3_3_fuzzy_rl_drive_limits.yaml");
  std::printf("learned within 1000 steps: %d of 10 seeds, with drive limits %d\n", plain, limited);
  EXPECT_GE(limited, 8);
  EXPECT_GT(limited, plain);
}

}  // namespace gnplab
