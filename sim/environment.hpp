#pragma once
/// Environments: the start states a task runs its episodes from, each with its own length
/// (thesis chapter 5: four environments of 200 steps, fitness summed).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/field.hpp"
#include "sim/world_state.hpp"

namespace gnplab {

struct Environment {
  std::string name;   ///< used in output file names and tables
  StartState start;
  long steps = 1000;  ///< the episode's step limit
};

class Rng;

/// A start state drawn from `rng`: robot anywhere on the pitch with its square inside, any
/// heading, at rest; the ball at rest anywhere inside, at least 20 cm from the robot.
StartState randomStartState(const Field& field, Rng& rng);

/// `count` start states drawn from `seed` by randomStartState. Names are PREFIX1, PREFIX2, …
/// (random1, random2, …); the same seed always gives the same environments.
std::vector<Environment> randomEnvironments(const Field& field, int count, std::uint64_t seed, long steps,
                                            std::string_view prefix = "random");

}  // namespace gnplab
