#pragma once
/// Reading a GNP controller (`type: gnp`): its node list (judgment and processing functions,
/// how many nodes of each, sub-nodes), the time model, GNP-RL's learning settings, and the
/// individual to run (a saved file, or a random one from a seed).
#include "tools/scenario/controller_registry.hpp"

namespace gnplab {

ControllerConfig readGnpController(const ConfigNode& node, const ControllerContext& context);

}  // namespace gnplab
