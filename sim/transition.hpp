#pragma once
/// One step of experience for online learners.
#include "sim/observation.hpp"
#include "sim/wheel_command.hpp"

namespace gnplab {

/// Gymnasium's distinction matters for SARSA(λ): a terminated episode does not bootstrap
/// from `after`, a truncated one (the time limit) does.
struct Transition {
  const Observation& before;
  const WheelCommand& command;
  double reward = 0.0;
  const Observation& after;
  bool terminated = false;  ///< the task ended (no bootstrap from `after`)
  bool truncated = false;   ///< the time limit ended the episode (bootstrap from `after`)
};

}  // namespace gnplab
