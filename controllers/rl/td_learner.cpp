#include "controllers/rl/td_learner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gnplab {

TdLearner::TdLearner(int states, int actions, const TdConfig& params, double initialQ)
    : m_states(states), m_actions(actions), m_params(params),
      m_q(static_cast<std::size_t>(states) * static_cast<std::size_t>(actions), initialQ),
      m_traces(m_q.size(), params.traces, params.traceCutoff) {
  if (states <= 0 || actions <= 0) throw std::invalid_argument("a Q-table needs at least one state and one action");
}

void TdLearner::setTable(std::vector<double> q) {
  if (q.size() != m_q.size()) throw std::invalid_argument("Q-table size mismatch");
  m_q = std::move(q);
}

std::string TdLearner::divergenceMessage(int s, int a, double delta) const {
  std::ostringstream out;
  out << "TD learning diverged: the TD error is " << delta << " in state " << s << ", action " << a << " (" << tdAlgorithmName(m_params.algorithm)
      << ", alpha " << m_params.alpha << ", gamma " << m_params.gamma << ", lambda " << m_params.lambda
      << "); lower alpha, gamma or lambda";
  return out.str();
}

double TdLearner::update(int s, int a, double reward, int sNext, int aNext, bool terminated) {
  const TdAlgorithm alg = m_params.algorithm;
  const bool offPolicy = alg == TdAlgorithm::QLearning || alg == TdAlgorithm::WatkinsQLambda;
  const auto next = row(sNext);
  const double best = *std::max_element(next.begin(), next.end());
  const bool nextIsGreedy = next[static_cast<std::size_t>(aNext)] == best;  // read before the update
  double target = reward;
  if (!terminated) target += m_params.gamma * (offPolicy ? best : next[static_cast<std::size_t>(aNext)]);
  const double delta = target - m_q[index(s, a)];
  if (!(std::abs(delta) <= kDivergedMagnitude)) throw LearningDiverged(divergenceMessage(s, a, delta));
  const bool lambda = alg == TdAlgorithm::SarsaLambda || alg == TdAlgorithm::WatkinsQLambda;
  if (!lambda) {
    m_q[index(s, a)] += m_params.alpha * delta;
    return delta;
  }
  m_traces.visit(index(s, a));
  m_traces.applyAndDecay(m_q, m_params.alpha * delta, m_params.gamma * m_params.lambda);
  if (terminated || (alg == TdAlgorithm::WatkinsQLambda && !nextIsGreedy)) m_traces.clear();
  return delta;
}

TdLambdaValues::TdLambdaValues(int states, double alpha, double gamma, double lambda, TraceKind traces, double cutoff)
    : m_alpha(alpha), m_gamma(gamma), m_lambda(lambda), m_v(static_cast<std::size_t>(states), 0.0),
      m_traces(m_v.size(), traces, cutoff) {}

double TdLambdaValues::update(int s, double reward, int sNext, bool terminated) {
  const double target = reward + (terminated ? 0.0 : m_gamma * m_v[static_cast<std::size_t>(sNext)]);
  const double delta = target - m_v[static_cast<std::size_t>(s)];
  if (!(std::abs(delta) <= kDivergedMagnitude)) throw LearningDiverged("TD(lambda) prediction diverged in state " + std::to_string(s));
  m_traces.visit(static_cast<std::size_t>(s));
  m_traces.applyAndDecay(m_v, m_alpha * delta, m_gamma * m_lambda);
  if (terminated) m_traces.clear();
  return delta;
}

}  // namespace gnplab
