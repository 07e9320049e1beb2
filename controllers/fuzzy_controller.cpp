#include "controllers/fuzzy_controller.hpp"

#include <stdexcept>

namespace gnplab {

WiredFuzzySystem::WiredFuzzySystem(FuzzySystem s) : system(std::move(s)) {
  for (const LinguisticVariable& v : system.inputs()) {
    const auto source = parseObservationSource(v.name());
    if (!source) {
      std::string names;
      for (const auto& info : kObservationSources) names += (names.empty() ? "" : ", ") + std::string(info.name);
      throw std::invalid_argument("input '" + v.name() + "' is not an observation quantity (expected one of: " + names + ")");
    }
    sources.push_back(*source);
  }
}

double WiredFuzzySystem::evaluate(const Observation& o) const {
  std::array<double, FuzzySystem::kMaxInputs> x{};
  for (std::size_t i = 0; i < sources.size(); ++i) x[i] = observationValue(o, sources[i]);
  return system.evaluate(std::span<const double>(x.data(), sources.size()));
}

FuzzyController::FuzzyController(FuzzyControllerParams params) : m_params(std::move(params)) {
  if (!m_params.steering) throw std::invalid_argument("a fuzzy controller needs a steering system");
}

Drive FuzzyController::drive(const Observation& observation) const {
  return {m_params.steering->evaluate(observation),
          m_params.speed ? m_params.speed->evaluate(observation) : m_params.constantSpeed};
}

}  // namespace gnplab
