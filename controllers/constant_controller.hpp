#pragma once
/// Open-loop fixed wheel speeds, for calibration and tests.
#include "controllers/controller.hpp"

namespace gnplab {

struct ConstantConfig {
  double leftWheel = 1.0;   ///< cm/step
  double rightWheel = 1.0;  ///< cm/step
};

class ConstantController final : public Controller {
 public:
  explicit ConstantController(const ConstantConfig& params) : m_command{params.leftWheel, params.rightWheel} {}
  void reset(std::uint64_t) override {}
  WheelCommand act(const Observation&) override { return m_command; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<ConstantController>(*this); }
  std::string_view name() const override { return "constant"; }
  bool usedRandomness() const override { return false; }

 private:
  WheelCommand m_command;
};

}  // namespace gnplab
