#pragma once
/// The state of a world: robot, ball and counters. Units: cm, degrees, cm per step.
#include <Eigen/Core>

namespace gnplab {

/// The bi-wheel robot.
struct RobotState {
  Eigen::Vector2d position{110.0, 90.0};  ///< centre, cm
  double headingDeg = 90.0;               ///< degrees CCW from +x, in [0, 360)
  double speed = 0.0;                     ///< forward speed along the heading, cm/step
  double leftWheel = 0.0;                 ///< left wheel ground speed, cm/step
  double rightWheel = 0.0;                ///< right wheel ground speed, cm/step
};

/// The ball.
struct BallState {
  Eigen::Vector2d position{25.0, 90.0};  ///< centre, cm
  Eigen::Vector2d velocity{0.0, 0.0};    ///< cm/step
};

/// Everything a world exposes after a step.
struct WorldState {
  RobotState robot;
  BallState ball;
  long step = 0;             ///< steps taken since reset
  long wallCollisions = 0;   ///< robot-wall collisions since reset (a counted event, thesis §3.1; see recordWallContact)
  bool touchingWall = false; ///< the robot is in contact with a wall now
  bool collisionArmed = true; ///< the next contact is a new collision (the robot has been clear of the walls since the last)
};

/// Both backends' collision count, after each step: a contact that begins while armed is a new
/// collision; the robot is armed again once its body is `rearmCm` clear of every wall.
inline void recordWallContact(WorldState& s, bool touching, double clearanceCm, double rearmCm) {
  if (touching && s.collisionArmed) {
    ++s.wallCollisions;
    s.collisionArmed = false;
  }
  if (!touching && clearanceCm >= rearmCm) s.collisionArmed = true;
  s.touchingWall = touching;
}

/// Where an episode starts (thesis §3.3.3, Appendix B give such states).
struct StartState {
  Eigen::Vector2d robotPosition{110.0, 90.0};  ///< cm
  double robotHeadingDeg = 90.0;               ///< degrees
  double robotSpeed = 0.0;                     ///< initial forward speed, cm/step
  Eigen::Vector2d ballPosition{25.0, 90.0};    ///< cm
  Eigen::Vector2d ballVelocity{0.0, 0.0};      ///< cm/step
};

}  // namespace gnplab
