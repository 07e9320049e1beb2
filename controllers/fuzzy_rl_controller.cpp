#include "controllers/fuzzy_rl_controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace gnplab {

namespace {

TdLearner makeLearner(const FuzzyRlConfig& p, const FuzzyStateSpace& space) {
  if (p.actionsDeg.empty()) throw std::invalid_argument("a Fuzzy-RL controller needs at least one action");
  TdLearner learner(space.size(), static_cast<int>(p.actionsDeg.size()), p.td);
  if (p.initialTable) learner.setTable(*p.initialTable);
  return learner;
}

}  // namespace

FuzzyRlController::FuzzyRlController(FuzzyRlConfig params)
    : m_params(std::move(params)), m_space(m_params.state, m_params.stateAnd),
      m_visits(static_cast<std::size_t>(m_space.size()), 0), m_learner(makeLearner(m_params, m_space)), m_policy(m_params.policy),
      m_learning(m_params.learn) {
  forgetGreedy();
}

int FuzzyRlController::greedy(int state) {
  if (m_learning) return greedyAction(m_learner.row(state), m_rng);
  int& known = m_greedy[static_cast<std::size_t>(state)];
  if (known == kGreedyUnknown) {
    const auto row = m_learner.row(state);
    const auto best = std::max_element(row.begin(), row.end());
    known = std::count(row.begin(), row.end(), *best) > 1 ? kGreedyTied : static_cast<int>(best - row.begin());
  }
  return known == kGreedyTied ? greedyAction(m_learner.row(state), m_rng) : known;
}

void FuzzyRlController::reset(std::uint64_t seed) {
  m_rng.reseed(deriveSeed(seed, {0x66727ULL}));  // the controller's own stream of the run seed
  m_seeded = m_rng;
  m_learner.beginEpisode();
  m_chosen = false;
  m_wall = -1;
}

const Observation& FuzzyRlController::withStickyWall(const Observation& o, bool update, std::optional<Observation>& sticky) {
  if (m_params.wallHysteresisCm <= 0.0) return o;  // no copy: a chapter 5 node acts every step
  int wall = static_cast<int>(o.nearestWall);
  if (m_wall >= 0 && o.wallDistancesCm[static_cast<std::size_t>(m_wall)] <= o.wallDistanceCm + m_params.wallHysteresisCm) wall = m_wall;
  if (update) m_wall = wall;
  Observation& s = sticky.emplace(o);
  s.nearestWall = static_cast<Wall>(wall);
  s.wallDistanceCm = o.wallDistancesCm[static_cast<std::size_t>(wall)];
  s.wallAngleDeg = o.wallAnglesDeg[static_cast<std::size_t>(wall)];
  return s;
}

WheelCommand FuzzyRlController::act(const Observation& raw) {
  std::optional<Observation> sticky;
  const Observation& observation = withStickyWall(raw, true, sticky);
  FuzzyStateSpace::Degrees degrees{};
  const int s = m_space.fuzzify(observation, degrees);
  if (m_learning) ++m_visits[static_cast<std::size_t>(s)];
  if (!m_chosen || s != m_state) {
    m_state = s;
    m_action = m_policy.kind == PolicyKind::Greedy ? greedy(s) : selectAction(m_learner.row(s), m_policy, m_rng);
  }
  m_chosen = false;
  double turn = m_params.actionsDeg[static_cast<std::size_t>(m_action)];
  if (m_params.mode == FuzzyRlMode::FuzzyRl) {
    double num = 0.0, den = 0.0;
    m_space.forEachFiring(degrees, [&](int state, double mu) {
      const int a = state == s ? m_action : greedy(state);
      num += mu * m_params.actionsDeg[static_cast<std::size_t>(a)];
      den += mu;
    });
    if (den > 0.0) turn = num / den;
  }
  m_lastTurn = turn;
  return toWheels(Drive{turn, m_params.speed}, m_params.wheelSeparationCm);
}

void FuzzyRlController::restoreLearnedState(const LearnedState& state) {
  if (state.counts.size() != m_visits.size()) throw std::invalid_argument("the visit counts do not fit the controller's states");
  m_learner.setTable(state.values);
  forgetGreedy();
  m_visits = state.counts;
}

std::vector<Artefact> FuzzyRlController::artefacts() const {
  if (!m_params.learn) return {};
  QTableArtefact table;
  table.algorithm = tdAlgorithmName(m_params.td.algorithm);
  table.stateVariables = m_space.variableNames();
  for (int s = 0; s < m_space.size(); ++s) table.states.push_back(m_space.stateName(s));
  table.visits = m_visits;
  table.actionsDeg = m_params.actionsDeg;
  for (int s = 0; s < m_learner.states(); ++s) {
    const auto row = m_learner.row(s);
    table.q.insert(table.q.end(), row.begin(), row.end());
  }
  return {Artefact{"q_table", std::move(table)}};
}

void FuzzyRlController::learn(const Transition& t) {
  if (!m_learning) return;
  FuzzyStateSpace::Degrees degrees{};
  std::optional<Observation> sticky;
  const int next = m_space.fuzzify(withStickyWall(t.after, false, sticky), degrees);
  const int nextAction = t.terminated ? 0 : selectAction(m_learner.row(next), m_policy, m_rng);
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
