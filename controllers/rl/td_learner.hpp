#pragma once
/// Tabular temporal-difference control over a Q-table (thesis §2.2, §3.3): SARSA, SARSA(λ), one-step
/// Q-learning and Watkins's Q(λ), with accumulating or replacing sparse traces.
///
/// The caller drives it with (s, a, r, s′, a′): a′ is the action its policy chose in s′
/// (SARSA bootstraps from it; Watkins cuts the traces when it is not greedy). A terminated
/// step does not bootstrap; a truncated one (time limit) does, like any other.
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/rl/eligibility_traces.hpp"
#include "sim/enum_names.hpp"

namespace gnplab {

enum class TdAlgorithm { Sarsa, SarsaLambda, QLearning, WatkinsQLambda };
inline constexpr std::array<EnumName<TdAlgorithm>, 4> kTdAlgorithmNames{{{TdAlgorithm::Sarsa, "sarsa"},
                                                                         {TdAlgorithm::SarsaLambda, "sarsa_lambda"},
                                                                         {TdAlgorithm::QLearning, "q_learning"},
                                                                         {TdAlgorithm::WatkinsQLambda, "watkins_q_lambda"}}};

/// "sarsa", "sarsa_lambda", "q_learning", "watkins_q_lambda".
constexpr std::string_view tdAlgorithmName(TdAlgorithm algorithm) { return enumName(kTdAlgorithmNames, algorithm); }

struct TdConfig {
  TdAlgorithm algorithm = TdAlgorithm::SarsaLambda;
  double alpha = 0.1;   ///< learning rate (thesis §2.2, §3.3)
  double gamma = 0.7;   ///< discount
  double lambda = 0.5;  ///< trace decay (λ algorithms only)
  TraceKind traces = TraceKind::Accumulating;
  double traceCutoff = 1e-8;  ///< traces below this are dropped
};

/// Learning produced a non-finite or runaway value (|δ| > kDivergedMagnitude): the run stops
/// rather than continue with, or save, a table of NaN. what() names the state, the action and
/// the parameters.
class LearningDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A TD error beyond this is divergence, not learning: rewards are O(1), no sane table comes near.
inline constexpr double kDivergedMagnitude = 1e100;

class TdLearner {
 public:
  TdLearner(int states, int actions, const TdConfig& params, double initialQ = 0.0);

  /// Start an episode: every trace to zero.
  void beginEpisode() { m_traces.clear(); }
  /// Learn from one step (Watkins's Q(λ) cuts the traces when a′ is not a greedy action of s′).
  /// Returns the TD error δ; throws LearningDiverged when it is not finite or runs away.
  double update(int s, int a, double reward, int sNext, int aNext, bool terminated);

  std::span<const double> row(int s) const { return {m_q.data() + static_cast<std::size_t>(s) * m_actions, static_cast<std::size_t>(m_actions)}; }
  double q(int s, int a) const { return m_q[index(s, a)]; }
  int states() const { return m_states; }
  int actions() const { return m_actions; }
  const std::vector<double>& table() const { return m_q; }
  /// Replace the table (a loaded, trained one); throws std::invalid_argument on a size mismatch.
  void setTable(std::vector<double> q);
  const TdConfig& params() const { return m_params; }
  std::size_t activeTraces() const { return m_traces.activeCount(); }

 private:
  std::string divergenceMessage(int s, int a, double delta) const;
  std::size_t index(int s, int a) const { return static_cast<std::size_t>(s) * static_cast<std::size_t>(m_actions) + static_cast<std::size_t>(a); }

  int m_states, m_actions;
  TdConfig m_params;
  std::vector<double> m_q;
  EligibilityTraces m_traces;
};

/// TD(λ) prediction of state values (the 19-state random walk of Sutton & Barto).
class TdLambdaValues {
 public:
  TdLambdaValues(int states, double alpha, double gamma, double lambda, TraceKind traces = TraceKind::Accumulating,
                 double cutoff = 1e-8);
  void beginEpisode() { m_traces.clear(); }
  double update(int s, double reward, int sNext, bool terminated);
  double value(int s) const { return m_v[static_cast<std::size_t>(s)]; }
  const std::vector<double>& values() const { return m_v; }

 private:
  double m_alpha, m_gamma, m_lambda;
  std::vector<double> m_v;
  EligibilityTraces m_traces;
};

}  // namespace gnplab
