#pragma once
/// The physics guard: after every step the episode loop checks that the world is still a world
/// — every number of its state finite, the robot's and the ball's centres on the pitch — and
/// stops at the step where that first fails. A backend that blows up (a solver that diverges,
/// a body that tunnels through a wall) is thereby reported with the step and the state, never
/// silently continued. Cost: a handful of comparisons per step.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/field.hpp"
#include "sim/world_state.hpp"

namespace gnplab {

/// A world left the physically possible: what failed, at which step, in which state.
class PhysicsFault : public std::runtime_error {
 public:
  PhysicsFault(long step, const std::string& what) : std::runtime_error(what), m_step(step) {}
  long step() const { return m_step; }

 private:
  long m_step;
};

/// The point is on the pitch (its boundary included); false for NaN.
inline bool onPitch(const Eigen::Vector2d& p, const Field& f) {
  return p.x() >= 0.0 && p.x() <= f.widthCm && p.y() >= 0.0 && p.y() <= f.heightCm;
}

/// What is wrong with the state ("robot centre (-2.5, 40) is outside the 220 x 180 cm pitch"),
/// or an empty string when nothing is.
std::string physicsViolation(const WorldState& state, const Field& field);

/// The state as one line of text (robot position, heading, speed, wheels; ball position, velocity).
std::string describeState(const WorldState& state);

/// Throws PhysicsFault ("physics fault at step S: WHAT; state: ...") when the state is wrong.
inline void checkPhysics(const WorldState& state, const Field& field) {
  const RobotState& r = state.robot;
  const BallState& b = state.ball;
  // The fast path, a handful of comparisons (onPitch is false for a NaN position).
  const bool fine = onPitch(r.position, field) && onPitch(b.position, field) && std::isfinite(r.headingDeg) &&
                    std::isfinite(r.speed) && std::isfinite(r.leftWheel) && std::isfinite(r.rightWheel) &&
                    std::isfinite(b.velocity.x()) && std::isfinite(b.velocity.y());
  if (!fine) {
    throw PhysicsFault(state.step, "physics fault at step " + std::to_string(state.step) + ": " + physicsViolation(state, field) +
                                       "; state: " + describeState(state));
  }
}

}  // namespace gnplab
