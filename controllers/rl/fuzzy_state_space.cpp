#include "controllers/rl/fuzzy_state_space.hpp"

#include <stdexcept>

namespace gnplab {

FuzzyStateSpace::FuzzyStateSpace(std::vector<FuzzyStateInput> inputs, FuzzyAnd andMethod)
    : m_inputs(std::move(inputs)), m_and(andMethod) {
  if (m_inputs.empty()) throw std::invalid_argument("a Fuzzy-RL state needs at least one input variable");
  if (m_inputs.size() > kMaxInputs) throw std::invalid_argument("a Fuzzy-RL state has at most 4 input variables");
  for (const FuzzyStateInput& in : m_inputs) {
    m_size *= in.variable.size();
    if (m_size > 100'000) throw std::invalid_argument("a Fuzzy-RL state space of more than 100 000 states");
  }
}

int FuzzyStateSpace::fuzzify(const Observation& o, Degrees& degrees) const {
  int state = 0;
  for (std::size_t i = 0; i < m_inputs.size(); ++i) {
    const LinguisticVariable& v = m_inputs[i].variable;
    state = state * v.size() + v.strongestTerm(observationValue(o, m_inputs[i].source), degrees[i]);
  }
  return state;
}

int FuzzyStateSpace::stateOf(const std::array<int, kMaxInputs>& terms) const {
  int state = 0;
  for (std::size_t i = 0; i < m_inputs.size(); ++i) state = state * m_inputs[i].variable.size() + terms[i];
  return state;
}

std::string FuzzyStateSpace::stateName(int state) const {
  std::vector<int> terms(m_inputs.size());
  for (std::size_t i = m_inputs.size(); i-- > 0;) {
    terms[i] = state % m_inputs[i].variable.size();
    state /= m_inputs[i].variable.size();
  }
  std::string name;
  for (std::size_t i = 0; i < m_inputs.size(); ++i) {
    if (i > 0) name += '.';
    name += m_inputs[i].variable.terms()[static_cast<std::size_t>(terms[i])].name;
  }
  return name;
}

std::vector<std::string> FuzzyStateSpace::variableNames() const {
  std::vector<std::string> names;
  for (const FuzzyStateInput& in : m_inputs) names.push_back(in.variable.name());
  return names;
}

}  // namespace gnplab
