#include "sim/kinematic_world.hpp"

#include <algorithm>
#include <cmath>

#include "sim/angles.hpp"

namespace gnplab {

KinematicWorld::KinematicWorld(const Field& field, const KinematicParams& params)
    : m_field(field), m_params(params) {
  reset(StartState{});
}

void KinematicWorld::reset(const StartState& start) {
  m_state = WorldState{};
  m_state.robot.position = start.robotPosition;
  m_state.robot.headingDeg = wrapDeg360(start.robotHeadingDeg);
  m_state.robot.speed = start.robotSpeed;
  m_state.robot.leftWheel = m_state.robot.rightWheel = start.robotSpeed;
  m_state.ball.position = start.ballPosition;
  m_state.ball.velocity = start.ballVelocity;
}

void KinematicWorld::step(const WheelCommand& command) {
  const WheelCommand wheels = saturateWheels(command, m_field.maxWheelSpeed);
  moveRobot(wheels);
  moveBall();
  ++m_state.step;
}

void KinematicWorld::moveRobot(const WheelCommand& wheels) {
  RobotState& r = m_state.robot;
  const Drive drive = toDrive(wheels, m_field.wheelSeparationCm);
  const double theta0 = degToRad(r.headingDeg);
  const double dTheta = degToRad(drive.turnDeg);
  const double theta1 = theta0 + dTheta;
  if (m_params.motion == KinematicMotion::Arc && std::abs(dTheta) > 1e-12) {
    const double radius = drive.speed / dTheta;  // R = (L/2)(v_r + v_l)/(v_r − v_l)
    r.position.x() += radius * (std::sin(theta1) - std::sin(theta0));
    r.position.y() -= radius * (std::cos(theta1) - std::cos(theta0));
  } else {
    const double theta = m_params.motion == KinematicMotion::Arc ? theta0 : theta1;
    r.position.x() += drive.speed * std::cos(theta);
    r.position.y() += drive.speed * std::sin(theta);
  }
  r.headingDeg = wrapDeg360(radToDeg(theta1));
  r.speed = drive.speed;
  r.leftWheel = wheels.left;
  r.rightWheel = wheels.right;

  // Keep the centre at least half a robot from every wall; a new contact is a collision.
  const double m = m_field.robotHalfCm();
  r.position.x() = std::clamp(r.position.x(), m, m_field.widthCm - m);
  r.position.y() = std::clamp(r.position.y(), m, m_field.heightCm - m);
  const double eps = 1e-9;
  const bool touching = r.position.x() <= m + eps || r.position.y() <= m + eps ||
                        r.position.x() >= m_field.widthCm - m - eps || r.position.y() >= m_field.heightCm - m - eps;
  if (touching && !m_state.touchingWall) ++m_state.wallCollisions;
  m_state.touchingWall = touching;
}

void KinematicWorld::moveBall() {
  BallState& b = m_state.ball;
  const RobotState& r = m_state.robot;
  const double rb = m_field.ballRadiusCm();

  b.position += b.velocity;

  // Contact: the robot pushes the ball along its direction of travel and the ball is moved
  // out to the contact distance along the centre line.
  const double contact = m_field.robotHalfCm() + rb;
  const Eigen::Vector2d offset = b.position - r.position;
  const double dist = offset.norm();
  if (dist <= contact) {
    const double theta = degToRad(r.headingDeg);
    const Eigen::Vector2d heading{std::cos(theta), std::sin(theta)};
    const Eigen::Vector2d normal = dist > 1e-12 ? Eigen::Vector2d(offset / dist) : heading;
    b.position = r.position + normal * contact;
    const Eigen::Vector2d travel = r.speed >= 0.0 ? heading : Eigen::Vector2d(-heading);
    const double pushed = m_params.kickFactor * std::abs(r.speed);
    const double along = b.velocity.dot(travel);
    if (along < pushed) b.velocity += (pushed - along) * travel;
  }

  // Bounce off the walls.
  const double lo[2] = {rb, rb};
  const double hi[2] = {m_field.widthCm - rb, m_field.heightCm - rb};
  for (int axis = 0; axis < 2; ++axis) {
    double& p = b.position[axis];
    double& v = b.velocity[axis];
    if (p < lo[axis]) {
      p = std::min(2.0 * lo[axis] - p, hi[axis]);
      v = std::abs(v) * m_params.ballRestitution;
    } else if (p > hi[axis]) {
      p = std::max(2.0 * hi[axis] - p, lo[axis]);
      v = -std::abs(v) * m_params.ballRestitution;
    }
  }

  b.velocity *= 1.0 - m_params.ballDamping;
  if (b.velocity.squaredNorm() < m_params.ballStopSpeed * m_params.ballStopSpeed) b.velocity.setZero();
}

}  // namespace gnplab
