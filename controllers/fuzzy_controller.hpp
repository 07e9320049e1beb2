#pragma once
/// A controller made of fuzzy systems (Algorithm 1, thesis §3.2): a steering system gives the
/// heading change per step, a speed system (or a constant) the forward speed. Each system's
/// inputs are observation quantities named by their variables ("ball_angle_deg", ...).
#include <optional>
#include <vector>

#include "controllers/controller.hpp"
#include "controllers/fuzzy/fuzzy_system.hpp"
#include "sim/observation_source.hpp"

namespace gnplab {

/// A fuzzy system wired to the observation: input i reads sources[i].
struct WiredFuzzySystem {
  FuzzySystem system;
  std::vector<ObservationSource> sources;

  /// Wires every input by its variable name; throws std::invalid_argument naming an input
  /// that is not an observation quantity.
  explicit WiredFuzzySystem(FuzzySystem s);
  double evaluate(const Observation& o) const;
};

struct FuzzyControllerConfig {
  std::optional<WiredFuzzySystem> steering;  ///< heading change, degrees/step (positive = left); required
  std::optional<WiredFuzzySystem> speed;     ///< forward speed, cm/step; if absent, constantSpeed
  double constantSpeed = 1.0;                ///< cm/step
  double wheelSeparationCm = 6.8;
};

class FuzzyController final : public Controller {
 public:
  /// Throws std::invalid_argument without a steering system.
  explicit FuzzyController(FuzzyControllerConfig params);
  void reset(std::uint64_t) override {}
  WheelCommand act(const Observation& observation) override { return toWheels(drive(observation), m_params.wheelSeparationCm); }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<FuzzyController>(*this); }
  std::string_view name() const override { return "fuzzy"; }
  bool usedRandomness() const override { return false; }
  std::vector<const FuzzySystem*> fuzzySystems() const override;

  /// The steering and speed outputs for an observation.
  Drive drive(const Observation& observation) const;

 private:
  FuzzyControllerConfig m_params;
};

}  // namespace gnplab
