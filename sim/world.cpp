#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gnplab {

[[noreturn]] void throwNotFinite(const WheelCommand& command) {
  throw std::invalid_argument("wheel command is not finite (left = " + std::to_string(command.left) +
                              ", right = " + std::to_string(command.right) + " cm/step)");
}

}  // namespace gnplab
