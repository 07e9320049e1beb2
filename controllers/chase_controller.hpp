#pragma once
/// The proportional baseline: turn towards the ball at a fixed speed.
#include "controllers/controller.hpp"

namespace gnplab {

struct ChaseConfig {
  double gain = 0.5;              ///< heading change per degree of angle from ball, deg/deg
  double maxTurnDeg = 25.0;       ///< |heading change| limit, degrees/step (the RL set's largest action)
  double speed = 1.0;             ///< forward speed, cm/step
  double wheelSeparationCm = 6.8; ///< L of the robot it drives, cm
};

class ChaseController final : public Controller {
 public:
  explicit ChaseController(const ChaseConfig& params) : m_params(params) {}
  void reset(std::uint64_t) override {}
  WheelCommand act(const Observation& observation) override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<ChaseController>(*this); }
  std::string_view name() const override { return "chase"; }
  bool usedRandomness() const override { return false; }

 private:
  ChaseConfig m_params;
};

}  // namespace gnplab
