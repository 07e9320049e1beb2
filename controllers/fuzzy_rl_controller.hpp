#pragma once
/// Learning ball pursuit with a fuzzified input (thesis §3.3.1), over one input variable or
/// several (thesis chapter 4: the states are the combinations of one term of each, FuzzyStateSpace):
///  - Algorithm 2a, RL with fuzzified input: the state is the fuzzy set of largest degree;
///    its ε-greedy action is applied as is.
///  - Algorithm 2b, Fuzzy-RL: every set with a non-zero degree proposes an action — the main
///    (largest-degree) set by the policy, the others greedily — and the heading change is the
///    centre of mass Σ μᵢ·angle(aᵢ) / Σ μᵢ. Only the main state–action pair is learned.
/// Both drive at a constant speed with the turn from the RL action set.
#include <optional>
#include <vector>

#include "controllers/controller.hpp"
#include "controllers/fuzzy/linguistic_variable.hpp"
#include "controllers/rl/fuzzy_state_space.hpp"
#include "controllers/rl/policy.hpp"
#include "controllers/rl/td_learner.hpp"
#include "sim/observation_source.hpp"
#include "sim/random.hpp"

namespace gnplab {

enum class FuzzyRlMode {
  FuzzifiedInput,  ///< Algorithm 2a
  FuzzyRl,         ///< Algorithm 2b
};
inline constexpr std::array<EnumName<FuzzyRlMode>, 2> kFuzzyRlModeNames{
    {{FuzzyRlMode::FuzzifiedInput, "fuzzified_input"}, {FuzzyRlMode::FuzzyRl, "fuzzy_rl"}}};

struct FuzzyRlConfig {
  FuzzyRlMode mode = FuzzyRlMode::FuzzyRl;
  std::vector<FuzzyStateInput> state;  ///< the fuzzified inputs; the combinations of their terms are the states
  FuzzyAnd stateAnd = FuzzyAnd::Minimum;  ///< a combination's firing degree: the AND of its terms' degrees
  std::vector<double> actionsDeg{0, 1, -1, 5, -5, 25, -25}; ///< heading changes, degrees/step (thesis §3.1)
  double speed = 0.6;                                       ///< constant forward speed, cm/step (§3.3.3)
  TdConfig td;
  PolicyConfig policy;                                      ///< ε-greedy with ε = 0.1 by default
  std::optional<PolicyConfig> testPolicy;                   ///< the policy in held-out tests; none: `policy`
  bool learn = true;                                        ///< update the table from rewards
  /// Learn online in held-out tests even when `learn` is off (a trained node frozen while a GNP
  /// evolves learns on in its tests, thesis §5.3.2); the rewards come from task.test_reward.
  bool testLearn = false;
  std::optional<std::vector<double>> initialTable;          ///< a trained table to start from
  double wheelSeparationCm = 6.8;
  /// [ours] The "nearest wall" the wall inputs read stays the same until another wall is this
  /// much nearer (cm): in a corner the nearest wall otherwise flips between the two walls at
  /// every step, and with it the state and the action, and the robot dithers there. 0 = off.
  double wallHysteresisCm = 0.0;
};

class FuzzyRlController final : public Controller {
 public:
  /// Throws std::invalid_argument without a state input, without actions, or with an initial
  /// table of the wrong size.
  explicit FuzzyRlController(FuzzyRlConfig params);

  /// New episode: the policy's generator is reseeded and the traces cleared; the table is kept.
  void reset(std::uint64_t seed) override;
  WheelCommand act(const Observation& observation) override;
  void learn(const Transition& transition) override;
  void setTesting(bool testing) override {
    m_policy = testing && m_params.testPolicy ? *m_params.testPolicy : m_params.policy;
    m_learning = m_params.learn || (testing && m_params.testLearn);
    forgetGreedy();
  }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<FuzzyRlController>(*this); }
  std::string_view name() const override { return "fuzzy_rl"; }
  /// A greedy policy draws only to break a tie (an untrained state's row).
  bool usedRandomness() const override { return !(m_rng == m_seeded); }
  /// The Q-table, when the controller learns.
  std::vector<Artefact> artefacts() const override;
  LearnedState learnedState() const override { return {m_learner.table(), m_visits}; }
  void restoreLearnedState(const LearnedState& state) override;

  const TdLearner& learner() const { return m_learner; }
  const FuzzyStateSpace& stateSpace() const { return m_space; }
  /// Steps spent in each state (as the main state) while learning, over every episode so far.
  const std::vector<long>& visits() const { return m_visits; }
  const FuzzyRlConfig& params() const { return m_params; }
  /// The heading change (degrees) the last act() commanded.
  double lastTurnDeg() const { return m_lastTurn; }

 private:
  /// The observation with the wall inputs read from the remembered wall (wallHysteresisCm):
  /// `o` itself without hysteresis, else `sticky` filled in. `update` moves the memory on (act),
  /// without it the same choice is only looked at (learn).
  const Observation& withStickyWall(const Observation& o, bool update, std::optional<Observation>& sticky);
  /// greedyAction of a state's row. A table that does not learn keeps each row's unique best
  /// action once found (a chapter 5 node consults several rows a step); a row with ties draws,
  /// as greedyAction does, so the results are those of greedyAction.
  int greedy(int state);
  void forgetGreedy() { m_greedy.assign(static_cast<std::size_t>(m_space.size()), kGreedyUnknown); }
  static constexpr int kGreedyUnknown = -2, kGreedyTied = -1;

  FuzzyRlConfig m_params;
  FuzzyStateSpace m_space;
  int m_wall = -1;  ///< the remembered nearest wall (−1: none yet)
  std::vector<long> m_visits;  ///< steps per main state while learning (the model's coverage)
  std::vector<int> m_greedy;   ///< per state, while not learning: its best action, kGreedyTied or kGreedyUnknown
  TdLearner m_learner;
  Rng m_rng;
  Rng m_seeded;             ///< m_rng as reset() seeded it
  PolicyConfig m_policy;    ///< the policy in use: params().policy, or its test policy in tests
  int m_state = 0;          ///< the main state of the pending step
  int m_action = 0;         ///< its action
  bool m_learning = true;   ///< learn() updates the table: `learn`, or `test_learn` in tests
  bool m_chosen = false;    ///< learn() already chose the action for the next act()
  double m_lastTurn = 0.0;
};

}  // namespace gnplab
