#pragma once
/// The episode loop: sense → act → step → guard → reward → terminate? → record. A template over the
/// agent and the sink, so a concrete controller is called without a virtual dispatch and
/// nothing here allocates.
#include <type_traits>
#include <utility>

#include "sim/ball_placement.hpp"
#include "sim/observation.hpp"
#include "sim/physics_guard.hpp"
#include "sim/reward.hpp"
#include "sim/sensors.hpp"
#include "sim/termination.hpp"
#include "sim/transition.hpp"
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
  bool terminated = false;      ///< the termination rule ended the episode at this step
};

/// How an episode ended.
struct EpisodeEnd {
  long steps = 0;           ///< steps run
  bool terminated = false;  ///< ended by the termination rule (else by the step limit)
  bool stopped = false;     ///< ended because the sink returned false (a stop request)
};

/// Run at most `steps` steps from the world's current state. Agent: `WheelCommand
/// act(const Observation&)` and, when a reward function is given, `void learn(const
/// Transition&)` after every step: the step where the rule fires is `terminated`, the last
/// step of the limit `truncated`. Sink: callable with a StepView; a sink that returns bool ends
/// the episode after the step where it returns false (EpisodeEnd::stopped). After the sink, the ball
/// placement rule may put the ball somewhere new (drawing from `rng`); the agent then acts on
/// what it observes there. Throws PhysicsFault at the step the world's state goes wrong.
template <class Agent, class Sink>
EpisodeEnd runEpisode(World& world, Agent& agent, long steps, const RewardFunction& reward, const TerminationRule& termination,
                      const BallPlacementRule& placement, Rng& rng, Sink&& sink) {
  const WorldState& state = world.state();  // the world's own: it changes as the world steps
  const Field& field = world.field();
  Observation before = observe(state, field);
  for (long t = 0; t < steps; ++t) {
    const WheelCommand command = agent.act(before);
    world.step(command);
    checkPhysics(state, field);  // a NaN or a body off the pitch stops here, at its step
    const Observation after = observe(state, field);
    const double r = reward(before, after);
    const bool terminated = termination(after);
    if (reward.kind != RewardKind::None) {
      agent.learn(Transition{before, command, r, after, terminated, !terminated && t + 1 == steps});
    }
    const StepView view{before, command, after, state, r, terminated};
    if constexpr (std::is_same_v<std::invoke_result_t<Sink&, const StepView&>, bool>) {
      if (!sink(view)) return {t + 1, terminated, !terminated};
    } else {
      sink(view);
    }
    if (terminated) return {t + 1, true};
    before = after;
    if (placement.kind != BallPlacementKind::None) {
      if (const auto ball = placement(after, field, rng)) {
        world.placeBall(*ball, Eigen::Vector2d::Zero());
        before = observe(state, field);
      }
    }
  }
  return {steps, false};
}

/// The same without a ball placement rule.
template <class Agent, class Sink>
EpisodeEnd runEpisode(World& world, Agent& agent, long steps, const RewardFunction& reward,
                      const TerminationRule& termination, Sink&& sink) {
  Rng unused(0);
  return runEpisode(world, agent, steps, reward, termination, BallPlacementRule{}, unused, std::forward<Sink>(sink));
}

/// An episode that runs to its step limit.
template <class Agent, class Sink>
EpisodeEnd runEpisode(World& world, Agent& agent, long steps, const RewardFunction& reward, Sink&& sink) {
  return runEpisode(world, agent, steps, reward, TerminationRule{}, std::forward<Sink>(sink));
}

/// An episode without learning.
template <class Agent, class Sink>
EpisodeEnd runEpisode(World& world, Agent& agent, long steps, Sink&& sink) {
  return runEpisode(world, agent, steps, RewardFunction{}, TerminationRule{}, std::forward<Sink>(sink));
}

}  // namespace gnplab
