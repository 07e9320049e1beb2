#pragma once
/// The episode loop: sense → act → step → record. A template over the agent and the sink, so
/// a concrete controller is called without a virtual dispatch and nothing here allocates.
#include <utility>

#include "sim/observation.hpp"
#include "sim/reward.hpp"
#include "sim/transition.hpp"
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
  double reward = 0.0;          ///< the task reward of the step (0 without a reward function)
};

/// Run `steps` steps from the world's current state. Agent: `WheelCommand act(const Observation&)`
/// and, when a reward function is given, `void learn(const Transition&)` after every step (the
/// last one marked truncated: the time limit, not the task, ends it). Sink: callable with a
/// StepView. Returns the number of steps run.
template <class Agent, class Sink>
long runEpisode(World& world, Agent& agent, long steps, const RewardFunction& reward, Sink&& sink) {
  Observation before = observe(world.state(), world.field());
  for (long t = 0; t < steps; ++t) {
    const WheelCommand command = agent.act(before);
    world.step(command);
    const Observation after = observe(world.state(), world.field());
    const double r = reward(before, after);
    if (reward.kind != RewardKind::None) agent.learn(Transition{before, command, r, after, false, t + 1 == steps});
    sink(StepView{before, command, after, world.state(), r});
    before = after;
  }
  return steps;
}

/// An episode without learning.
template <class Agent, class Sink>
long runEpisode(World& world, Agent& agent, long steps, Sink&& sink) {
  return runEpisode(world, agent, steps, RewardFunction{}, std::forward<Sink>(sink));
}

}  // namespace gnplab
