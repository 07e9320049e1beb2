#include "controllers/fuzzy_rl_controller.hpp"

#include <stdexcept>

namespace gnplab {

namespace {

TdLearner makeLearner(const FuzzyRlConfig& p) {
  if (!p.state) throw std::invalid_argument("a Fuzzy-RL controller needs a state variable");
  if (p.actionsDeg.empty()) throw std::invalid_argument("a Fuzzy-RL controller needs at least one action");
  TdLearner learner(p.state->size(), static_cast<int>(p.actionsDeg.size()), p.td);
  if (p.initialTable) learner.setTable(*p.initialTable);
  return learner;
}

}  // namespace

FuzzyRlController::FuzzyRlController(FuzzyRlConfig params) : m_params(std::move(params)), m_learner(makeLearner(m_params)) {}

void FuzzyRlController::reset(std::uint64_t seed) {
  m_rng.reseed(deriveSeed(seed, {0x66727ULL}));  // the controller's own stream of the run seed
  m_learner.beginEpisode();
  m_chosen = false;
}

int FuzzyRlController::mainState(const Observation& o, std::array<double, LinguisticVariable::kMaxTerms>& degrees) const {
  return m_params.state->strongestTerm(observationValue(o, m_params.source), degrees);
}

WheelCommand FuzzyRlController::act(const Observation& observation) {
  std::array<double, LinguisticVariable::kMaxTerms> degrees{};
  const int s = mainState(observation, degrees);
  if (!m_chosen || s != m_state) {
    m_state = s;
    m_action = selectAction(m_learner.row(s), m_params.policy, m_rng);
  }
  m_chosen = false;
  double turn = m_params.actionsDeg[static_cast<std::size_t>(m_action)];
  if (m_params.mode == FuzzyRlMode::FuzzyRl) {
    double num = 0.0, den = 0.0;
    for (int i = 0; i < m_params.state->size(); ++i) {
      const double mu = degrees[static_cast<std::size_t>(i)];
      if (mu <= 0.0) continue;
      const int a = i == s ? m_action : greedyAction(m_learner.row(i), m_rng);
      num += mu * m_params.actionsDeg[static_cast<std::size_t>(a)];
      den += mu;
    }
    if (den > 0.0) turn = num / den;
  }
  m_lastTurn = turn;
  return toWheels(Drive{turn, m_params.speed}, m_params.wheelSeparationCm);
}

std::vector<Artefact> FuzzyRlController::artefacts() const {
  if (!m_params.learn) return {};
  QTableArtefact table;
  table.algorithm = tdAlgorithmName(m_params.td.algorithm);
  table.stateVariable = m_params.state->name();
  for (const FuzzyTerm& t : m_params.state->terms()) table.states.push_back(t.name);
  table.actionsDeg = m_params.actionsDeg;
  for (int s = 0; s < m_learner.states(); ++s) {
    const auto row = m_learner.row(s);
    table.q.insert(table.q.end(), row.begin(), row.end());
  }
  return {Artefact{"q_table", std::move(table)}};
}

void FuzzyRlController::learn(const Transition& t) {
  if (!m_params.learn) return;
  std::array<double, LinguisticVariable::kMaxTerms> degrees{};
  const int next = mainState(t.after, degrees);
  const int nextAction = t.terminated ? 0 : selectAction(m_learner.row(next), m_params.policy, m_rng);
  m_learner.update(m_state, m_action, t.reward, next, nextAction, t.terminated);
  if (t.terminated || t.truncated) {
    m_learner.beginEpisode();
    m_chosen = false;
    return;
  }
  m_state = next;
  m_action = nextAction;
  m_chosen = true;
}

}  // namespace gnplab
