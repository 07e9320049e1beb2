#pragma once
/// The episode loop: sense → act → step → record. A template over the agent and the sink, so
/// a concrete controller is called without a virtual dispatch and nothing here allocates.
#include "sim/observation.hpp"
#include "sim/sensors.hpp"
#include "sim/wheel_command.hpp"
#include "sim/world.hpp"

namespace gnplab {

/// What a sink sees after every step.
struct StepView {
  const Observation& before;    ///< what the agent acted on
  const WheelCommand& command;  ///< what it commanded
  const Observation& after;     ///< what it observes after the step
  const WorldState& state;      ///< the world after the step
};

/// Run `steps` steps from the world's current state. Agent: `WheelCommand act(const Observation&)`.
/// Sink: callable with a StepView. Returns the number of steps run.
template <class Agent, class Sink>
long runEpisode(World& world, Agent& agent, long steps, Sink&& sink) {
  Observation before = observe(world.state(), world.field());
  for (long t = 0; t < steps; ++t) {
    const WheelCommand command = agent.act(before);
    world.step(command);
    const Observation after = observe(world.state(), world.field());
    sink(StepView{before, command, after, world.state()});
    before = after;
  }
  return steps;
}

}  // namespace gnplab
