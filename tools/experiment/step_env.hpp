#pragma once
/// A scenario's task one step at a time, for a learner outside gnplab (the Python module's Env
/// and VectorEnv): Gymnasium's reset/step over the same world, reward, termination and ball
/// placement rule as a run's training episode, driven by an action from outside instead of the
/// scenario's controller. Every random choice (the start, the ball's new places) draws from the
/// env's own generator, which only reset(seed) reseeds.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/observation.hpp"
#include "sim/random.hpp"
#include "sim/trace.hpp"
#include "sim/world.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {

/// An observation as a flat vector of kObservationNames, in order.
inline constexpr std::size_t kObservationSize = 21;
extern const std::array<std::string_view, kObservationSize> kObservationNames;
/// Each quantity's bounds on `field` (±infinity for the three speeds, which no rule bounds: a
/// collision can push the robot or kick the ball).
std::array<double, kObservationSize> observationLow(const Field& field);
std::array<double, kObservationSize> observationHigh(const Field& field);
void flattenObservation(const Observation& observation, std::span<float, kObservationSize> out);
/// The smallest float at or above `x` (a bound as a float32 space holds it), and the largest at or below.
float floatAbove(double x);
float floatBelow(double x);
/// The observation a flat vector describes (the wall number rounded to the nearest wall).
Observation unflattenObservation(std::span<const double, kObservationSize> flat);

/// What a step's action is.
enum class ActionKind {
  Wheels,    ///< the wheel pair (left, right), cm/step, each within ±Field::maxWheelSpeed
  Steering,  ///< an index into a Fuzzy-RL controller's heading changes, driven at its constant speed (thesis §3.1)
};
inline constexpr std::array<EnumName<ActionKind>, 2> kActionKindNames{{{ActionKind::Wheels, "wheels"}, {ActionKind::Steering, "steering"}}};

struct StepEnvOptions {
  /// Where episodes start: empty for a random start at every reset (randomStartState), else the
  /// name of one of the task's environments or test environments.
  std::string environment{};
  /// What an action is; none: steering for a scenario whose controller is a Fuzzy-RL, the
  /// wheel pair otherwise.
  std::optional<ActionKind> action{};
  std::optional<RewardFunction> reward{};  ///< replaces the task's reward
  std::optional<long> maxEpisodeSteps{};   ///< replaces the episode's step limit
  bool recordTrace = false;              ///< keep the episode's trace (for a picture of it)
};

/// The result of one step.
struct StepOutcome {
  double reward = 0.0;
  bool terminated = false;  ///< the task's termination rule fired
  bool truncated = false;   ///< the step limit was reached (and the rule did not fire)
};

class StepEnv {
 public:
  /// Throws std::invalid_argument for an environment the task does not have or a steering action
  /// without a Fuzzy-RL controller to take the heading changes from.
  StepEnv(const Scenario& scenario, const StepEnvOptions& options);

  /// Reseed the generator (Gymnasium's reset(seed=...)); reset() without it goes on drawing.
  void seed(std::uint64_t seed);
  /// Start an episode; returns what the robot observes.
  const Observation& reset();
  /// One step with the wheel pair; throws std::invalid_argument (and leaves the state as it was)
  /// for a non-finite speed or one beyond ±maxWheelSpeed, PhysicsFault when the world goes wrong
  /// (the episode has then ended), std::logic_error before the first reset or after a step that
  /// ended the episode.
  StepOutcome step(const WheelCommand& command);
  /// One step with heading change `action` of actionsDeg() (std::invalid_argument beyond them).
  StepOutcome stepAction(long action);
  /// One step with `action` as this env takes it: the wheel pair (two values) or the index (one).
  StepOutcome stepWith(std::span<const double> action);
  /// Throws std::invalid_argument, naming the problem, unless stepWith would take `action`.
  void checkAction(std::span<const double> action) const;

  const Observation& observation() const { return m_observation; }
  const WorldState& state() const { return m_world->state(); }
  const Field& field() const { return m_world->field(); }
  ActionKind actionKind() const { return m_action; }
  /// The heading changes of a steering action, degrees/step, and their constant speed, cm/step.
  const std::vector<double>& actionsDeg() const { return m_actionsDeg; }
  double steeringSpeed() const { return m_steeringSpeed; }
  long maxEpisodeSteps() const { return m_limit; }
  long episodeSteps() const { return m_steps; }
  /// The environment the episode started from ("random" for a random start).
  const std::string& startName() const { return m_startName; }
  /// The episode so far, with recordTrace (empty otherwise).
  const Trace& trace() const { return m_trace.trace(); }
  bool started() const { return m_started; }

 private:
  friend class StepEnvBatch;  // checks a batch's actions before any env steps, then steps each
  /// std::logic_error unless an episode is under way.
  void requireEpisode() const;
  /// The step itself, of a command already checked.
  StepOutcome advance(const WheelCommand& command);
  /// The wheel pair of a checked action, and of a steering action's index.
  WheelCommand commandFor(std::span<const double> action) const;
  WheelCommand steeringWheels(std::size_t action) const;

  std::unique_ptr<World> m_world;
  RewardFunction m_reward;
  TerminationRule m_termination;
  BallPlacementRule m_placement;
  std::optional<Environment> m_fixedStart;
  std::string m_startName;
  ActionKind m_action;
  std::vector<double> m_actionsDeg;
  double m_steeringSpeed = 0.0;
  long m_limit;
  bool m_recordTrace;
  Rng m_rng;
  Observation m_observation;
  long m_steps = 0;
  bool m_started = false;
  bool m_ended = false;
  TraceRecorder m_trace{0};
};

/// n StepEnvs stepped in one call, with Gymnasium's next-step autoreset: the step after one that
/// ended an episode resets that env (its action is ignored, reward 0, both flags false).
class StepEnvBatch {
 public:
  StepEnvBatch(const Scenario& scenario, const StepEnvOptions& options, std::size_t count);

  std::size_t size() const { return m_envs.size(); }
  std::size_t actionWidth() const;  ///< 2 for wheel pairs, 1 for steering
  /// Reset every env, env i reseeded with seeds[i] when it has one (Gymnasium's vector rule for
  /// one seed s: s + i); empty `seeds`: each goes on drawing. Writes size() observations.
  void reset(std::span<const std::optional<std::uint64_t>> seeds, std::span<float> observations);
  /// `actions`: size()·actionWidth() values, row by row. Checks every action before any env
  /// steps (std::invalid_argument naming the env). After a PhysicsFault in one env, the envs
  /// before it have stepped and their outputs are lost: reset the batch.
  void step(std::span<const double> actions, std::span<float> observations, std::span<double> rewards,
            std::span<bool> terminated, std::span<bool> truncated);
  StepEnv& env(std::size_t i) { return m_envs[i]; }

 private:
  std::vector<StepEnv> m_envs;
  std::vector<char> m_ended;  ///< the last step ended env i's episode: the next step resets it
};

}  // namespace gnplab
