#include "controllers/chase_controller.hpp"

#include <algorithm>

namespace gnplab {

WheelCommand ChaseController::act(const Observation& observation) {
  // A negative angle means the ball is on the left; a positive turn turns left.
  const double turn = std::clamp(-m_params.gain * observation.ballAngleDeg, -m_params.maxTurnDeg, m_params.maxTurnDeg);
  return toWheels(Drive{turn, m_params.speed}, m_params.wheelSeparationCm);
}

}  // namespace gnplab
