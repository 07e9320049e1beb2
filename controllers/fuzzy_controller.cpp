#include "controllers/fuzzy_controller.hpp"

#include <stdexcept>

namespace gnplab {

WiredFuzzySystem::WiredFuzzySystem(FuzzySystem s) : system(std::move(s)) {
  for (const LinguisticVariable& v : system.inputs()) sources.push_back(requireObservationSource(v.name(), "input"));
}

double WiredFuzzySystem::evaluate(const Observation& o) const {
  std::array<double, FuzzySystem::kMaxInputs> x{};
  for (std::size_t i = 0; i < sources.size(); ++i) x[i] = observationValue(o, sources[i]);
  return system.evaluate(std::span<const double>(x.data(), sources.size()));
}

FuzzyController::FuzzyController(FuzzyControllerConfig params) : m_params(std::move(params)) {
  if (!m_params.steering) throw std::invalid_argument("a fuzzy controller needs a steering system");
}

Drive FuzzyController::drive(const Observation& observation) const {
  return {m_params.steering->evaluate(observation),
          m_params.speed ? m_params.speed->evaluate(observation) : m_params.constantSpeed};
}

std::vector<const FuzzySystem*> FuzzyController::fuzzySystems() const {
  std::vector<const FuzzySystem*> systems{&m_params.steering->system};
  if (m_params.speed) systems.push_back(&m_params.speed->system);
  return systems;
}

}  // namespace gnplab
