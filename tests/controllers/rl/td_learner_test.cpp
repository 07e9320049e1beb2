// The RL core against textbook results (Sutton & Barto) and against the thesis's naive
// whole-table sweep.
#include "controllers/rl/td_learner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controllers/rl/policy.hpp"
#include "sim/random.hpp"

namespace gnplab {

namespace {

// --- Cliff Walking (Example 6.6): 4 × 12, start bottom-left, goal bottom-right, the cliff
// between them: −100 and back to the start; −1 for every other step.
constexpr int kRows = 4, kCols = 12;
constexpr int kStart = 3 * kCols + 0, kGoal = 3 * kCols + 11;

struct CliffStep {
  int next;
  double reward;
  bool terminal;
};

CliffStep cliffStep(int s, int a) {
  int r = s / kCols, c = s % kCols;
  if (a == 0) r = std::max(0, r - 1);            // up
  if (a == 1) r = std::min(kRows - 1, r + 1);    // down
  if (a == 2) c = std::max(0, c - 1);            // left
  if (a == 3) c = std::min(kCols - 1, c + 1);    // right
  if (r == 3 && c >= 1 && c <= 10) return {kStart, -100.0, false};
  const int next = r * kCols + c;
  return {next, -1.0, next == kGoal};
}

struct CliffRun {
  double lateReturn = 0.0;   ///< mean online return of the last 100 episodes
  std::vector<int> greedyPath;
};

/// Episodes of ε-greedy control; returns the mean online return of the last 100.
double cliffEpisodes(TdLearner& learner, int episodes, Rng& rng) {
  const PolicyConfig policy{PolicyKind::EpsilonGreedy, 0.1, 1.0};
  double late = 0.0;
  for (int episode = 0; episode < episodes; ++episode) {
    learner.beginEpisode();
    int s = kStart;
    int a = selectAction(learner.row(s), policy, rng);
    double total = 0.0;
    for (int t = 0; t < 10000; ++t) {
      const CliffStep step = cliffStep(s, a);
      total += step.reward;
      const int next = step.terminal ? 0 : selectAction(learner.row(step.next), policy, rng);
      learner.update(s, a, step.reward, step.next, next, step.terminal);
      if (step.terminal) break;
      s = step.next;
      a = next;
    }
    if (episode >= episodes - 100) late += total / 100.0;
  }
  return late;
}

CliffRun cliffWalking(TdAlgorithm algorithm, std::uint64_t seed) {
  TdConfig params;
  params.algorithm = algorithm;
  params.alpha = 0.5;
  params.gamma = 1.0;
  TdLearner learner(kRows * kCols, 4, params);
  Rng rng(seed);
  CliffRun run;
  run.lateReturn = cliffEpisodes(learner, 500, rng);  // Example 6.6's setting: α = 0.5
  // With a constant α = 0.5 the values keep fluctuating, and the greedy policy of the moment
  // can cycle; the policy each method converges to is read after annealing α to 0.05.
  params.alpha = 0.05;
  TdLearner annealed(kRows * kCols, 4, params);
  annealed.setTable(learner.table());
  (void)cliffEpisodes(annealed, 500, rng);
  int s = kStart;
  run.greedyPath.push_back(s);
  for (int t = 0; t < 100 && s != kGoal; ++t) {
    s = cliffStep(s, greedyAction(annealed.row(s), rng)).next;
    run.greedyPath.push_back(s);
  }
  return run;
}

}  // namespace

TEST(CliffWalking, QLearningFindsTheOptimalPathAndSarsaTheSafeOne) {
  double sarsaReturn = 0.0, qReturn = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CliffRun q = cliffWalking(TdAlgorithm::QLearning, seed);
    const CliffRun sarsa = cliffWalking(TdAlgorithm::Sarsa, seed);
    // Q-learning's greedy path runs along the cliff edge: 13 steps.
    ASSERT_EQ(q.greedyPath.back(), kGoal) << "seed " << seed;
    EXPECT_EQ(q.greedyPath.size() - 1, 13u) << "seed " << seed;
    // SARSA's greedy path reaches the goal without walking along the edge (row 2).
    ASSERT_EQ(sarsa.greedyPath.back(), kGoal) << "seed " << seed;
    EXPECT_GT(sarsa.greedyPath.size() - 1, 13u) << "seed " << seed;
    for (int s : sarsa.greedyPath) {
      const int r = s / kCols, c = s % kCols;
      EXPECT_FALSE(r == 2 && c >= 1 && c <= 9) << "seed " << seed << ": SARSA walks the edge at column " << c;
    }
    sarsaReturn += sarsa.lateReturn / 5.0;
    qReturn += q.lateReturn / 5.0;
  }
  // The online return while exploring: SARSA's safe path beats Q-learning's falls (≈ −25 vs ≈ −50).
  EXPECT_GT(sarsaReturn, qReturn);
  RecordProperty("sarsa_online_return", std::to_string(sarsaReturn));
  RecordProperty("q_learning_online_return", std::to_string(qReturn));
}

TEST(RandomWalk, TdLambdaLearnsTheTrueValuesOfThe19StateWalk) {
  // States 1..19 between terminals 0 (reward −1) and 20 (reward +1); true V(k) = (k − 10)/10.
  TdLambdaValues v(21, 0.01, 1.0, 0.8);
  Rng rng(11);
  for (int episode = 0; episode < 5000; ++episode) {
    v.beginEpisode();
    int s = 10;
    while (true) {
      const int next = s + (rng.below(2) == 0 ? -1 : 1);
      const bool terminal = next == 0 || next == 20;
      v.update(s, next == 20 ? 1.0 : next == 0 ? -1.0 : 0.0, next, terminal);
      if (terminal) break;
      s = next;
    }
  }
  double squared = 0.0;
  for (int k = 1; k <= 19; ++k) squared += std::pow(v.value(k) - (k - 10) / 10.0, 2);
  const double rms = std::sqrt(squared / 19.0);
  RecordProperty("rms_error", std::to_string(rms));
  EXPECT_LT(rms, 0.05);
}

namespace {

/// The thesis's SARSA(λ) (Pseudo code 5): a dense trace for every pair, swept every step.
struct NaiveSarsaLambda {
  std::vector<double> q, e;
  int actions;
  double alpha, gamma, lambda;
  void update(int s, int a, double r, int s2, int a2) {
    const std::size_t i = static_cast<std::size_t>(s * actions + a);
    const double delta = r + gamma * q[static_cast<std::size_t>(s2 * actions + a2)] - q[i];
    e[i] += 1.0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      q[k] += alpha * delta * e[k];
      e[k] *= gamma * lambda;
    }
  }
};

}  // namespace

TEST(SparseTraces, EqualTheThesisWholeTableSweep) {
  const int states = 7, actions = 7;
  for (const double cutoff : {0.0, 1e-8}) {
    TdConfig params;  // SARSA(λ), α 0.1, γ 0.7, λ 0.5
    params.traceCutoff = cutoff;
    TdLearner sparse(states, actions, params);
    NaiveSarsaLambda naive{std::vector<double>(states * actions, 0.0), std::vector<double>(states * actions, 0.0), actions,
                           0.1, 0.7, 0.5};
    Rng rng(5);
    int s = 0, a = 0;
    for (int t = 0; t < 20000; ++t) {
      const int s2 = static_cast<int>(rng.below(states));
      const int a2 = static_cast<int>(rng.below(actions));
      const double r = rng.uniform(-1, 30);
      sparse.update(s, a, r, s2, a2, false);
      naive.update(s, a, r, s2, a2);
      s = s2;
      a = a2;
    }
    double worst = 0.0, largest = 0.0;
    for (std::size_t k = 0; k < naive.q.size(); ++k) {
      worst = std::max(worst, std::abs(naive.q[k] - sparse.table()[k]));
      largest = std::max(largest, std::abs(naive.q[k]));
    }
    if (cutoff == 0.0) {
      EXPECT_EQ(worst, 0.0) << "with no cut-off the sparse traces are the same arithmetic";
    } else {
      EXPECT_LT(worst, 1e-9 * largest) << "relative to the largest Q of " << largest;
      EXPECT_LT(sparse.activeTraces(), 30u) << "traces below the cut-off are dropped";
    }
  }
}

TEST(SparseTraces, AnIdleRunLeavesNoDenormalTraces) {
  EligibilityTraces traces(100, TraceKind::Accumulating, 1e-8);
  std::vector<double> table(100, 0.0);
  traces.visit(3);
  traces.visit(3);
  traces.visit(7);
  EXPECT_EQ(traces.value(3), 2.0);
  for (int t = 0; t < 100; ++t) traces.applyAndDecay(table, 0.0, 0.35);
  EXPECT_EQ(traces.activeCount(), 0u);
  EXPECT_EQ(traces.value(3), 0.0);
  EligibilityTraces replacing(10, TraceKind::Replacing, 0.0);
  replacing.visit(1);
  replacing.visit(1);
  EXPECT_EQ(replacing.value(1), 1.0);
}

TEST(TdLearner, TerminationDoesNotBootstrapButTruncationDoes) {
  TdConfig params;
  params.algorithm = TdAlgorithm::Sarsa;
  params.alpha = 1.0;
  params.gamma = 0.5;
  TdLearner a(2, 1, params, 10.0), b(2, 1, params, 10.0);
  a.update(0, 0, 1.0, 1, 0, /*terminated=*/true);
  EXPECT_EQ(a.q(0, 0), 1.0);  // r only
  b.update(0, 0, 1.0, 1, 0, /*terminated=*/false);
  EXPECT_EQ(b.q(0, 0), 6.0);  // r + γ·Q(s′, a′), as for a time limit
}

TEST(TdLearner, WatkinsCutsTracesAfterAnExploratoryAction) {
  TdConfig params;
  params.algorithm = TdAlgorithm::WatkinsQLambda;
  TdLearner l(3, 2, params);
  l.setTable({0, 0, 0, 0, 1, 0});   // in state 2, action 0 is greedy and action 1 is not
  l.update(0, 0, 1.0, 1, 0, false);  // a′ = 0 ties for best in state 1: greedy
  EXPECT_GT(l.activeTraces(), 0u);
  l.update(1, 0, 1.0, 2, 1, false);  // a′ = 1 is exploratory in state 2
  EXPECT_EQ(l.activeTraces(), 0u);
  // Q-learning bootstraps from the best next action, not the chosen one.
  TdConfig q;
  q.algorithm = TdAlgorithm::QLearning;
  q.alpha = 1.0;
  q.gamma = 1.0;
  TdLearner ql(2, 2, q);
  ql.setTable({0, 0, 5, -3});
  ql.update(0, 0, 0.0, 1, 1, false);
  EXPECT_EQ(ql.q(0, 0), 5.0);
}

TEST(Policy, EpsilonGreedySoftmaxAndRandomTies) {
  Rng rng(9);
  const std::vector<double> q{0.0, 2.0, 1.0};
  int counts[3] = {0, 0, 0};
  const PolicyConfig eps{PolicyKind::EpsilonGreedy, 0.3, 1.0};
  for (int i = 0; i < 30000; ++i) ++counts[selectAction(q, eps, rng)];
  EXPECT_NEAR(counts[1] / 30000.0, 0.7 + 0.1, 0.01);  // greedy, plus its share of exploration
  EXPECT_NEAR(counts[0] / 30000.0, 0.1, 0.01);
  int soft[3] = {0, 0, 0};
  const PolicyConfig softmax{PolicyKind::Softmax, 0.0, 1.0};
  for (int i = 0; i < 30000; ++i) ++soft[selectAction(q, softmax, rng)];
  const double z = 1 + std::exp(2.0) + std::exp(1.0);
  EXPECT_NEAR(soft[1] / 30000.0, std::exp(2.0) / z, 0.01);
  EXPECT_NEAR(soft[2] / 30000.0, std::exp(1.0) / z, 0.01);
  int ties[3] = {0, 0, 0};
  const std::vector<double> flat{1.0, 1.0, 1.0};
  for (int i = 0; i < 30000; ++i) ++ties[greedyAction(flat, rng)];
  for (int t : ties) EXPECT_NEAR(t / 30000.0, 1.0 / 3.0, 0.01);
}

TEST(TdLearner, DivergenceStopsLearningNamingTheStateAndParameters) {
  TdConfig params;
  params.alpha = params.gamma = params.lambda = 1.0;
  const auto messageOf = [&](double nextQ) {
    TdLearner learner(2, 2, params);
    learner.setTable({0.0, 0.0, nextQ, 0.0});  // state 1, action 0 has run away
    try {
      learner.update(0, 1, 1.0, 1, 0, false);
    } catch (const LearningDiverged& e) {
      EXPECT_EQ(learner.q(0, 1), 0.0) << "the refused update is not applied";
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(messageOf(1e6), "") << "large is not divergence";
  for (double runaway : {1e150, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    const std::string message = messageOf(runaway);
    EXPECT_NE(message.find("TD learning diverged"), std::string::npos) << runaway;
    EXPECT_NE(message.find("in state 0, action 1 (sarsa_lambda, alpha 1, gamma 1, lambda 1)"), std::string::npos) << message;
  }
}

}  // namespace gnplab
