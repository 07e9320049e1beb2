#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gnplab {

WheelCommand saturateWheels(const WheelCommand& command, double limit) {
  if (!isFinite(command)) {
    throw std::invalid_argument("wheel command is not finite (left = " + std::to_string(command.left) +
                                ", right = " + std::to_string(command.right) + " cm/step)");
  }
  // A motor pair with a shared budget: the turn (half the wheel difference) is kept first and
  // the common speed gets what is left, so a saturated command still turns as asked.
  const double turn = std::clamp(0.5 * (command.right - command.left), -limit, limit);
  const double room = limit - std::abs(turn);
  const double speed = std::clamp(0.5 * (command.right + command.left), -room, room);
  return {speed - turn, speed + turn};
}

}  // namespace gnplab
