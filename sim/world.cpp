#include "sim/world.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gnplab {

WheelCommand saturateWheels(const WheelCommand& command, double limit) {
  if (!isFinite(command)) {
    throw std::invalid_argument("wheel command is not finite (left = " + std::to_string(command.left) +
                                ", right = " + std::to_string(command.right) + " cm/step)");
  }
  return {std::clamp(command.left, -limit, limit), std::clamp(command.right, -limit, limit)};
}

}  // namespace gnplab
