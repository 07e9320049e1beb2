#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gnplab {

WheelCommand limitKeepingTurn(double common, double turn, double limit) {
  const double t = std::clamp(turn, -limit, limit);
  const double room = limit - std::abs(t);
  const double c = std::clamp(common, -room, room);
  return {c - t, c + t};
}

WheelCommand saturateWheels(const WheelCommand& command, double limit) {
  if (!isFinite(command)) {
    throw std::invalid_argument("wheel command is not finite (left = " + std::to_string(command.left) +
                                ", right = " + std::to_string(command.right) + " cm/step)");
  }
  return limitKeepingTurn(0.5 * (command.right + command.left), 0.5 * (command.right - command.left), limit);
}

}  // namespace gnplab
