#include "tools/experiment/step_env.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "controllers/fuzzy_rl_controller.hpp"
#include "sim/environment.hpp"
#include "sim/number_text.hpp"
#include "sim/physics_guard.hpp"
#include "sim/sensors.hpp"

namespace gnplab {

const std::array<std::string_view, kObservationSize> kObservationNames{
    "ball_angle_deg",    "ball_distance_cm",  "nearest_wall",      "wall_distance_cm",  "wall_angle_deg",
    "wall1_angle_deg",   "wall2_angle_deg",   "wall3_angle_deg",   "wall4_angle_deg",   "wall1_distance_cm",
    "wall2_distance_cm", "wall3_distance_cm", "wall4_distance_cm", "robot_x_cm",        "robot_y_cm",
    "robot_heading_deg", "robot_speed",       "ball_x_cm",         "ball_y_cm",         "ball_vx",
    "ball_vy"};

float floatAbove(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

float floatBelow(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void checkWheel(double speed, double limit, const char* wheel) {
  if (!std::isfinite(speed)) throw std::invalid_argument(std::string("the ") + wheel + " wheel speed is not a finite number");
  if (std::abs(speed) > static_cast<double>(floatAbove(limit))) {
    throw std::invalid_argument(std::string("the ") + wheel + " wheel speed " + numberText(speed) + " is outside the action space [" +
                                numberText(-limit) + ", " + numberText(limit) + "] cm/step");
  }
}

}  // namespace

std::array<double, kObservationSize> observationLow(const Field& /*field*/) {
  std::array<double, kObservationSize> low{};
  low.fill(0.0);
  for (std::size_t i : {0, 4, 5, 6, 7, 8}) low[i] = -180.0;
  low[2] = 1.0;
  low[16] = low[19] = low[20] = -kInf;
  return low;
}

std::array<double, kObservationSize> observationHigh(const Field& f) {
  std::array<double, kObservationSize> high{};
  const double diagonal = std::hypot(f.widthCm, f.heightCm);
  for (std::size_t i : {0, 4, 5, 6, 7, 8}) high[i] = 180.0;
  high[1] = diagonal;
  high[2] = static_cast<double>(kWallCount);
  high[3] = 0.5 * std::min(f.widthCm, f.heightCm);  // the nearest wall is never farther than half the pitch
  high[9] = high[11] = f.heightCm;                   // Walls 1 and 3: top and bottom
  high[10] = high[12] = f.widthCm;                   // Walls 2 and 4: right and left
  high[13] = high[17] = f.widthCm;
  high[14] = high[18] = f.heightCm;
  high[15] = 360.0;
  high[16] = high[19] = high[20] = kInf;
  return high;
}

void flattenObservation(const Observation& o, std::span<float, kObservationSize> out) {
  const auto put = [&](std::size_t i, double v) { out[i] = static_cast<float>(v); };
  put(0, o.ballAngleDeg);
  put(1, o.ballDistanceCm);
  put(2, static_cast<double>(wallNumber(o.nearestWall)));
  put(3, o.wallDistanceCm);
  put(4, o.wallAngleDeg);
  for (std::size_t w = 0; w < kWallCount; ++w) {
    put(5 + w, o.wallAnglesDeg[w]);
    put(9 + w, o.wallDistancesCm[w]);
  }
  put(13, o.robotPosition.x());
  put(14, o.robotPosition.y());
  put(15, o.robotHeadingDeg);
  put(16, o.robotSpeed);
  put(17, o.ballPosition.x());
  put(18, o.ballPosition.y());
  put(19, o.ballVelocity.x());
  put(20, o.ballVelocity.y());
}

Observation unflattenObservation(std::span<const double, kObservationSize> in) {
  Observation o;
  o.ballAngleDeg = in[0];
  o.ballDistanceCm = in[1];
  const long wall = std::lround(in[2]);
  if (!(wall >= 1 && wall <= static_cast<long>(kWallCount))) throw std::invalid_argument("nearest_wall must be a wall number, 1 to 4");
  o.nearestWall = kWalls[static_cast<std::size_t>(wall - 1)];
  o.wallDistanceCm = in[3];
  o.wallAngleDeg = in[4];
  for (std::size_t w = 0; w < kWallCount; ++w) {
    o.wallAnglesDeg[w] = in[5 + w];
    o.wallDistancesCm[w] = in[9 + w];
  }
  o.robotPosition = {in[13], in[14]};
  o.robotHeadingDeg = in[15];
  o.robotSpeed = in[16];
  o.ballPosition = {in[17], in[18]};
  o.ballVelocity = {in[19], in[20]};
  return o;
}

StepEnv::StepEnv(const Scenario& scenario, const StepEnvOptions& options)
    : m_world(makeWorld(scenario.world)),
      m_reward(options.reward.value_or(scenario.task.reward)),
      m_termination(scenario.task.termination),
      m_placement(scenario.task.ballPlacement.forEpisode(false)),
      m_startName(options.environment.empty() ? "random" : options.environment),
      m_action(ActionKind::Wheels),
      m_limit(options.maxEpisodeSteps.value_or(scenario.task.environments.front().steps)),
      m_recordTrace(options.recordTrace),
      m_rng(deriveSeed(scenario.seed, {0x73746570ULL})) {
  if (!options.environment.empty()) {
    std::string names;  // for the error
    for (const auto* list : {&scenario.task.environments, &scenario.task.testEnvironments}) {
      for (const Environment& e : *list) {
        if (e.name == options.environment && !m_fixedStart) m_fixedStart = e;
        names += (names.empty() ? "" : ", ") + e.name;
      }
    }
    if (!m_fixedStart) {
      throw std::invalid_argument("the scenario " + scenario.name + " has no environment '" + options.environment + "' (it has " + names +
                                  "; or leave it out for a random start)");
    }
    if (!options.maxEpisodeSteps) m_limit = m_fixedStart->steps;
  }
  if (m_limit < 1) throw std::invalid_argument("the episode step limit must be at least 1");
  const std::unique_ptr<Controller> controller = scenario.controller.make();
  const auto* fuzzyRl = dynamic_cast<const FuzzyRlController*>(controller.get());
  m_action = options.action.value_or(fuzzyRl ? ActionKind::Steering : ActionKind::Wheels);
  if (m_action == ActionKind::Steering) {
    if (!fuzzyRl) {
      throw std::invalid_argument("a steering action takes its heading changes from a fuzzy_rl controller, and the scenario " +
                                  scenario.name + "'s controller is " + scenario.controller.type + " (use the wheel pair)");
    }
    m_actionsDeg = fuzzyRl->params().actionsDeg;
    m_steeringSpeed = fuzzyRl->params().speed;
  }
}

void StepEnv::seed(std::uint64_t seed) { m_rng.reseed(deriveSeed(seed, {0x73746570ULL})); }

const Observation& StepEnv::reset() {
  const StartState start = m_fixedStart ? m_fixedStart->start : randomStartState(m_world->field(), m_rng);
  m_world->reset(start);
  m_observation = observe(m_world->state(), m_world->field());
  m_steps = 0;
  m_started = true;
  m_ended = false;
  if (m_recordTrace) {
    m_trace = TraceRecorder(m_limit);
    m_trace.record(m_world->state(), WheelCommand{});
  }
  return m_observation;
}

void StepEnv::requireEpisode() const {
  if (!m_started) throw std::logic_error("step() before reset(): call reset() first");
  if (m_ended) throw std::logic_error("the episode has ended (terminated or truncated): call reset() first");
}

StepOutcome StepEnv::step(const WheelCommand& command) {
  requireEpisode();
  const double limit = m_world->field().maxWheelSpeed;
  checkWheel(command.left, limit, "left");
  checkWheel(command.right, limit, "right");
  return advance(command);
}

StepOutcome StepEnv::advance(const WheelCommand& command) {
  const Observation before = m_observation;
  m_world->step(command);
  try {
    checkPhysics(m_world->state(), m_world->field());
  } catch (const PhysicsFault&) {
    m_ended = true;  // the world is broken: only a reset goes on
    throw;
  }
  m_observation = observe(m_world->state(), m_world->field());
  StepOutcome out;
  out.reward = m_reward(before, m_observation);
  out.terminated = m_termination(m_observation);
  ++m_steps;
  out.truncated = !out.terminated && m_steps >= m_limit;
  m_ended = out.terminated || out.truncated;
  if (m_recordTrace) m_trace.record(m_world->state(), command);
  // The ball's new place, as in a run's episode: the reward was the step's, the next action sees it.
  if (!m_ended && m_placement.kind != BallPlacementKind::None) {
    if (const auto ball = m_placement(m_observation, m_world->field(), m_rng)) {
      m_world->placeBall(*ball, Eigen::Vector2d::Zero());
      m_observation = observe(m_world->state(), m_world->field());
    }
  }
  return out;
}

WheelCommand StepEnv::steeringWheels(std::size_t action) const {
  const double half = 0.5 * degToRad(m_actionsDeg[action]) * m_world->field().wheelSeparationCm;
  // A sharp turn at speed asks for more than a wheel can do: the world's motor budget keeps the turn.
  return saturateWheels({m_steeringSpeed - half, m_steeringSpeed + half}, m_world->field().maxWheelSpeed);
}

WheelCommand StepEnv::commandFor(std::span<const double> action) const {
  return m_action == ActionKind::Wheels ? WheelCommand{action[0], action[1]} : steeringWheels(static_cast<std::size_t>(action[0]));
}

StepOutcome StepEnv::stepAction(long action) {
  if (action < 0 || action >= static_cast<long>(m_actionsDeg.size())) {
    throw std::invalid_argument("the action " + std::to_string(action) + " is outside the action space: 0 to " +
                                std::to_string(m_actionsDeg.size() - 1));
  }
  requireEpisode();
  return advance(steeringWheels(static_cast<std::size_t>(action)));
}

void StepEnv::checkAction(std::span<const double> action) const {
  if (m_action == ActionKind::Wheels) {
    if (action.size() != 2) throw std::invalid_argument("an action is the wheel pair (left, right): 2 values, not " + std::to_string(action.size()));
    const double limit = m_world->field().maxWheelSpeed;
    checkWheel(action[0], limit, "left");
    checkWheel(action[1], limit, "right");
    return;
  }
  if (action.size() != 1) throw std::invalid_argument("an action is one index into the heading changes, not " + std::to_string(action.size()) + " values");
  const double a = action[0];
  if (!(std::isfinite(a) && a == std::floor(a) && a >= 0 && a < static_cast<double>(m_actionsDeg.size()))) {
    throw std::invalid_argument("the action " + numberText(a) + " is outside the action space: 0 to " + std::to_string(m_actionsDeg.size() - 1));
  }
}

StepOutcome StepEnv::stepWith(std::span<const double> action) {
  checkAction(action);
  requireEpisode();
  return advance(commandFor(action));
}

StepEnvBatch::StepEnvBatch(const Scenario& scenario, const StepEnvOptions& options, std::size_t count) : m_ended(count, 0) {
  if (count == 0) throw std::invalid_argument("a batch needs at least one env");
  m_envs.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    m_envs.emplace_back(scenario, options);
    // Unseeded, env i draws from its own stream of the scenario's seed.
    m_envs.back().seed(deriveSeed(scenario.seed, {0x76656374ULL, i}));
  }
}

std::size_t StepEnvBatch::actionWidth() const { return m_envs.front().actionKind() == ActionKind::Wheels ? 2 : 1; }

void StepEnvBatch::reset(std::span<const std::optional<std::uint64_t>> seeds, std::span<float> observations) {
  if (!seeds.empty() && seeds.size() != m_envs.size()) {
    throw std::invalid_argument("one seed per env: " + std::to_string(m_envs.size()) + " seeds, not " + std::to_string(seeds.size()));
  }
  for (std::size_t i = 0; i < m_envs.size(); ++i) {
    if (!seeds.empty() && seeds[i]) m_envs[i].seed(*seeds[i]);
    flattenObservation(m_envs[i].reset(), observations.subspan(i * kObservationSize).first<kObservationSize>());
    m_ended[i] = 0;
  }
}

void StepEnvBatch::step(std::span<const double> actions, std::span<float> observations, std::span<double> rewards,
                        std::span<bool> terminated, std::span<bool> truncated) {
  const std::size_t width = actionWidth();
  for (std::size_t i = 0; i < m_envs.size(); ++i) {
    if (m_ended[i]) continue;  // its action is ignored
    try {
      m_envs[i].checkAction(actions.subspan(i * width, width));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("env " + std::to_string(i) + ": " + e.what());
    }
  }
  for (std::size_t i = 0; i < m_envs.size(); ++i) {
    const auto obs = observations.subspan(i * kObservationSize).first<kObservationSize>();
    if (m_ended[i]) {
      flattenObservation(m_envs[i].reset(), obs);
      rewards[i] = 0.0;
      terminated[i] = truncated[i] = false;
      m_ended[i] = 0;
      continue;
    }
    StepEnv& env = m_envs[i];
    env.requireEpisode();  // its action was checked above
    const StepOutcome o = env.advance(env.commandFor(actions.subspan(i * width, width)));
    flattenObservation(m_envs[i].observation(), obs);
    rewards[i] = o.reward;
    terminated[i] = o.terminated;
    truncated[i] = o.truncated;
    m_ended[i] = o.terminated || o.truncated;
  }
}

}  // namespace gnplab
