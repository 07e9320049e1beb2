#pragma once
/// Sensors: a pure function of the world state (thesis §3.1).
#include "sim/field.hpp"
#include "sim/observation.hpp"
#include "sim/world_state.hpp"

namespace gnplab {

/// What the robot observes in a state. Allocation-free; the same for every backend.
Observation observe(const WorldState& state, const Field& field);

}  // namespace gnplab
