#pragma once
/// The states of a Fuzzy-RL (thesis §3.3.1, chapter 4): every combination of one term of each input
/// variable, numbered in mixed radix with the first input most significant — with the
/// chapter 4 inputs (wall distance 3, wall angle 5, ball angle 7 terms) state = d·35 + w·7 + b,
/// as Table 4.1. A combination fires with the AND (min or product) of its terms' degrees;
/// the main state is the combination of each input's strongest term. One input is the
/// one-variable Fuzzy-RL of chapter 3.
#include <array>
#include <string>
#include <vector>

#include "controllers/fuzzy/fuzzy_system.hpp"
#include "controllers/fuzzy/linguistic_variable.hpp"
#include "sim/observation_source.hpp"

namespace gnplab {

/// One input of a Fuzzy-RL state: a linguistic variable over an observation quantity.
struct FuzzyStateInput {
  LinguisticVariable variable;
  ObservationSource source = ObservationSource::BallAngle;
};

class FuzzyStateSpace {
 public:
  static constexpr int kMaxInputs = 4;
  /// The degrees of every term of every input at one observation.
  using Degrees = std::array<std::array<double, LinguisticVariable::kMaxTerms>, kMaxInputs>;

  /// Throws std::invalid_argument without inputs, with more than kMaxInputs, or with more than
  /// 100 000 states.
  FuzzyStateSpace(std::vector<FuzzyStateInput> inputs, FuzzyAnd andMethod = FuzzyAnd::Minimum);

  int size() const { return m_size; }
  const std::vector<FuzzyStateInput>& inputs() const { return m_inputs; }
  FuzzyAnd andMethod() const { return m_and; }

  /// Fuzzify every input; returns the main state (each input's strongest term, ties: the first).
  int fuzzify(const Observation& o, Degrees& degrees) const;
  /// Call f(state, firingDegree) for every combination with a positive firing degree.
  template <class F>
  void forEachFiring(const Degrees& degrees, F&& f) const {
    const int n = static_cast<int>(m_inputs.size());
    std::array<int, kMaxInputs> term{};
    for (;;) {
      double mu = 1.0;
      int state = 0;
      bool fires = true;
      for (int i = 0; i < n && fires; ++i) {
        const double d = degrees[static_cast<std::size_t>(i)][static_cast<std::size_t>(term[static_cast<std::size_t>(i)])];
        fires = d > 0.0;
        mu = m_and == FuzzyAnd::Minimum ? (i == 0 ? d : std::min(mu, d)) : mu * d;
        state = state * m_inputs[static_cast<std::size_t>(i)].variable.size() + term[static_cast<std::size_t>(i)];
      }
      if (fires) f(state, mu);
      int i = n - 1;  // the odometer: the last input turns fastest
      while (i >= 0 && ++term[static_cast<std::size_t>(i)] == m_inputs[static_cast<std::size_t>(i)].variable.size()) {
        term[static_cast<std::size_t>(i)] = 0;
        --i;
      }
      if (i < 0) return;
    }
  }
  /// The state of one term per input.
  int stateOf(const std::array<int, kMaxInputs>& terms) const;
  /// "NEAR.PL.ZE": the term names of a state, joined by '.'.
  std::string stateName(int state) const;
  /// "wall_distance_cm, wall_angle_deg, ball_angle_deg".
  std::vector<std::string> variableNames() const;

 private:
  std::vector<FuzzyStateInput> m_inputs;
  FuzzyAnd m_and;
  int m_size = 1;
};

}  // namespace gnplab
