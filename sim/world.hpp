#pragma once
/// The World interface every physics backend implements. Everything above sim/
/// (controllers, rewards, evolution, rendering) sees worlds only through it.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "sim/field.hpp"
#include "sim/wheel_command.hpp"
#include "sim/world_state.hpp"

namespace gnplab {

class World {
 public:
  virtual ~World() = default;

  /// Put robot and ball at a start state; counters go to zero.
  virtual void reset(const StartState& start) = 0;
  /// Advance one time step with the given wheel speeds (cm/step). Speeds beyond
  /// Field::maxWheelSpeed are saturated; a NaN or infinite speed throws std::invalid_argument
  /// and leaves the state untouched.
  virtual void step(const WheelCommand& command) = 0;
  /// Put the ball somewhere during an episode (chapter 4 puts it back into a band along the
  /// walls); the position is clamped into the pitch. Counters are kept.
  virtual void placeBall(const Eigen::Vector2d& positionCm, const Eigen::Vector2d& velocityCmPerStep) = 0;
  /// The state after the last reset or step: one object for the world's life, which each reset
  /// and step updates in place (the episode loop holds on to it).
  virtual const WorldState& state() const = 0;
  /// The pitch this world simulates.
  virtual const Field& field() const = 0;
  /// "kinematic" or "box2d".
  virtual std::string_view backendName() const = 0;
};

/// The left/right pair {common − turn, common + turn}, limited to ±limit as a motor pair with one
/// budget: the turn (half the difference) is kept first and the common part gets what is left.
/// For wheel speeds and motor forces alike.
/// (Inline, as saturateWheels: both run every step, and sub-step, of both worlds.)
inline WheelCommand limitKeepingTurn(double common, double turn, double limit) {
  const double t = std::clamp(turn, -limit, limit);
  const double room = limit - std::abs(t);
  const double c = std::clamp(common, -room, room);
  return {c - t, c + t};
}

/// Throws std::invalid_argument naming the command.
[[noreturn]] void throwNotFinite(const WheelCommand& command);

/// Saturate wheel speeds to ±limit keeping the turn (a shared motor budget: the wheel
/// difference is kept, the common speed reduced); throws std::invalid_argument on NaN or infinity.
inline WheelCommand saturateWheels(const WheelCommand& command, double limit) {
  if (!isFinite(command)) throwNotFinite(command);
  return limitKeepingTurn(0.5 * (command.right + command.left), 0.5 * (command.right - command.left), limit);
}

}  // namespace gnplab
