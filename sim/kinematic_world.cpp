#include "sim/kinematic_world.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "sim/angles.hpp"

namespace gnplab {

namespace {

constexpr double kSqrt2 = 1.4142135623730951;
constexpr int kMaxBallSubSteps = 64;  // a 30 cm/step ball against a parked robot needs 20

/// How far a disc reaches into a square: depth > 0 is an overlap, and `normal` (unit, world
/// frame) points from the square towards the disc.
struct Contact {
  double depth = -1.0;
  Eigen::Vector2d normal{1.0, 0.0};
};

Contact discInSquare(const Eigen::Vector2d& centre, double radius, const Eigen::Vector2d& squareCentre, double cos,
                     double sin, double half) {
  const Eigen::Vector2d d = centre - squareCentre;
  const double lx = cos * d.x() + sin * d.y();  // the disc centre in the square's frame
  const double ly = -sin * d.x() + cos * d.y();
  double nx = lx - std::clamp(lx, -half, half);
  double ny = ly - std::clamp(ly, -half, half);
  Contact c;
  const double dist2 = nx * nx + ny * ny;
  if (dist2 > 1e-24) {
    if (dist2 >= radius * radius) return c;
    const double dist = std::sqrt(dist2);
    nx /= dist;
    ny /= dist;
    c.depth = radius - dist;
  } else {  // the centre is inside the square: out through the nearest side
    const double px = half - std::abs(lx), py = half - std::abs(ly);
    if (px < py) {
      nx = lx >= 0.0 ? 1.0 : -1.0;
      ny = 0.0;
      c.depth = radius + px;
    } else {
      nx = 0.0;
      ny = ly >= 0.0 ? 1.0 : -1.0;
      c.depth = radius + py;
    }
  }
  c.normal = {cos * nx - sin * ny, sin * nx + cos * ny};
  return c;
}

}  // namespace

KinematicWorld::KinematicWorld(const Field& field, const KinematicConfig& params) : m_field(field), m_params(params) {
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
  const double heading = degToRad(m_state.robot.headingDeg);
  m_cos = std::cos(heading);
  m_sin = std::sin(heading);
  m_trigAngle = heading;
}

void KinematicWorld::placeBall(const Eigen::Vector2d& positionCm, const Eigen::Vector2d& velocityCmPerStep) {
  m_state.ball.position = positionCm;
  m_state.ball.velocity = velocityCmPerStep;
  keepBallInside();
}

void KinematicWorld::step(const WheelCommand& command) {
  RobotState& r = m_state.robot;
  WheelCommand wheels = saturateWheels(command, m_field.maxWheelSpeed);
  if (m_params.speedAccelerationLimit > 0.0 || m_params.turnAccelerationLimitDeg > 0.0) {
    const double L = m_field.wheelSeparationCm;
    const Drive now = toDrive({r.leftWheel, r.rightWheel}, L);
    Drive next = toDrive(wheels, L);
    const auto limit = [](double from, double to, double most) { return most > 0.0 ? from + std::clamp(to - from, -most, most) : to; };
    next.speed = limit(now.speed, next.speed, m_params.speedAccelerationLimit);
    next.turnDeg = limit(now.turnDeg, next.turnDeg, m_params.turnAccelerationLimitDeg);
    wheels = toWheels(next, L);
  }
  const Pose from{r.position, m_cos, m_sin};
  bool touching = moveRobot(wheels);  // the new heading's cosine and sine are m_cos, m_sin
  const Pose to{r.position, m_cos, m_sin};
  moveBall(from, to);
  if (r.position != to.position) touching = keepRobotInside(r.position);  // again: a squeezed ball pushed it
  recordWallContact(m_state, touching, m_field.bodyClearanceCm(r.position, m_cos, m_sin), m_field.collisionRearmCm);
  r.speed = (r.position - from.position).dot(Eigen::Vector2d(to.cos, to.sin));  // what it travelled
  ++m_state.step;
}

bool KinematicWorld::keepRobotInside(Eigen::Vector2d& position) const {
  // Half the extent of the rotated square along each axis: its corners stay inside.
  const double h = m_field.robotHalfCm();
  const double ex = h * (std::abs(m_cos) + std::abs(m_sin));
  const double ey = ex;  // a square's extent is the same along both axes
  position.x() = std::clamp(position.x(), ex, m_field.widthCm - ex);
  position.y() = std::clamp(position.y(), ey, m_field.heightCm - ey);
  const double eps = 1e-9;
  return position.x() <= ex + eps || position.y() <= ey + eps || position.x() >= m_field.widthCm - ex - eps ||
         position.y() >= m_field.heightCm - ey - eps;
}

bool KinematicWorld::moveRobot(const WheelCommand& wheels) {
  RobotState& r = m_state.robot;
  const Drive drive = toDrive(wheels, m_field.wheelSeparationCm);
  const double theta0 = degToRad(r.headingDeg);
  const double dTheta = degToRad(drive.turnDeg);
  const double theta1 = theta0 + dTheta;
  const double cos0 = m_cos, sin0 = m_sin;
  if (std::bit_cast<std::uint64_t>(theta1) != std::bit_cast<std::uint64_t>(m_trigAngle)) {  // bits: -0 is not +0
    m_cos = std::cos(theta1);
    m_sin = std::sin(theta1);
    m_trigAngle = theta1;
  }
  if (m_params.motion == KinematicMotion::Arc && std::abs(dTheta) > 1e-12) {
    const double radius = drive.speed / dTheta;  // R = (L/2)(v_r + v_l)/(v_r − v_l)
    r.position.x() += radius * (m_sin - sin0);
    r.position.y() -= radius * (m_cos - cos0);
  } else if (m_params.motion == KinematicMotion::Arc) {
    r.position += drive.speed * Eigen::Vector2d(cos0, sin0);
  } else {
    r.position += drive.speed * Eigen::Vector2d(m_cos, m_sin);
  }
  r.headingDeg = wrapDeg360(radToDeg(theta1));
  m_turnRad = dTheta;
  r.leftWheel = wheels.left;
  r.rightWheel = wheels.right;
  return keepRobotInside(r.position);
}

bool KinematicWorld::keepBallInside() {
  // The wall stops the ball at contact and reflects its normal velocity (restitution).
  BallState& b = m_state.ball;
  const double rb = m_field.ballRadiusCm();
  const double hi[2] = {m_field.widthCm - rb, m_field.heightCm - rb};
  bool stopped = false;
  for (int axis = 0; axis < 2; ++axis) {
    double& p = b.position[axis];
    double& v = b.velocity[axis];
    if (p < rb) {
      p = rb;
      v = std::abs(v) * m_params.ballRestitution;
      stopped = true;
    } else if (p > hi[axis]) {
      p = hi[axis];
      v = -std::abs(v) * m_params.ballRestitution;
      stopped = true;
    }
  }
  return stopped;
}

void KinematicWorld::moveBall(const Pose& from, const Pose& to) {
  BallState& b = m_state.ball;
  RobotState& robot = m_state.robot;
  const double rb = m_field.ballRadiusCm();
  const double half = m_field.robotHalfCm();
  const Eigen::Vector2d disp = to.position - from.position;
  const double dTheta = m_turnRad;

  // Broad phase: the ball can touch the robot this step only if its distance from the robot's
  // circumcircle is less than their combined motion (bounded here by the 1-norms, without a
  // square root). Else one plain move.
  const double turnSweep = half * kSqrt2 * std::abs(dTheta);
  const double motionBound = std::abs(b.velocity.x()) + std::abs(b.velocity.y()) + std::abs(disp.x()) +
                             std::abs(disp.y()) + turnSweep;
  const double reach = motionBound + half * kSqrt2 + rb;
  if ((b.position - from.position).squaredNorm() > reach * reach) {
    b.position += b.velocity;
    keepBallInside();
  } else {
    const double motion = b.velocity.norm() + disp.norm() + turnSweep;
    // Sub-steps of at most one ball radius of relative motion: a contact is seen before the
    // ball centre is a radius deep, far from the square's middle (h + r), so it is pushed out
    // on the side it came from and cannot tunnel.
    const int k = std::clamp(static_cast<int>(std::ceil(motion / rb)), 1, kMaxBallSubSteps);
    const double fraction = 1.0 / k;
    Pose pose = from;
    Eigen::Vector2d pushedBack{0.0, 0.0};  // how far squeezes pushed the robot back
    for (int i = 1; i <= k; ++i) {
      if (i == k) {
        pose.cos = to.cos;
        pose.sin = to.sin;
      } else {  // the heading in between: (cos, sin) interpolated and normalised (no trigonometry)
        const double c = from.cos + (to.cos - from.cos) * (i * fraction);
        const double s = from.sin + (to.sin - from.sin) * (i * fraction);
        const double norm = 1.0 / std::sqrt(c * c + s * s);
        pose.cos = c * norm;
        pose.sin = s * norm;
      }
      pose.position = from.position + disp * (i * fraction) + pushedBack;
      b.position += b.velocity * fraction;

      const Contact c = discInSquare(b.position, rb, pose.position, pose.cos, pose.sin, half);
      if (c.depth > 0.0) {
        b.position += c.normal * c.depth;
        // The robot's velocity at the contact point (cm/step): translation plus rotation.
        const Eigen::Vector2d arm = b.position - c.normal * rb - pose.position;
        const Eigen::Vector2d u = disp + dTheta * Eigen::Vector2d(-arm.y(), arm.x());
        const double approach = (b.velocity - u).dot(c.normal);
        if (approach < 0.0) b.velocity -= (1.0 + m_params.ballRestitution) * approach * c.normal;
        const double kick = m_params.kickFactor * u.dot(c.normal);
        const double along = b.velocity.dot(c.normal);
        if (along < kick) b.velocity += (kick - along) * c.normal;
      }
      // Squeezed against a wall (only a ball a wall stopped can be): the ball stays, pinned,
      // and pushes the robot back.
      if (!keepBallInside()) continue;
      const Contact squeeze = discInSquare(b.position, rb, pose.position, pose.cos, pose.sin, half);
      if (squeeze.depth > 0.0) {
        pushedBack -= squeeze.normal * squeeze.depth;
        pose.position -= squeeze.normal * squeeze.depth;
        const double into = b.velocity.dot(squeeze.normal);
        if (into < 0.0) b.velocity -= into * squeeze.normal;
      }
    }
    robot.position = to.position + pushedBack;
  }

  b.velocity *= 1.0 - m_params.ballDamping;
  if (b.velocity.squaredNorm() < m_params.ballStopSpeed * m_params.ballStopSpeed) b.velocity.setZero();
}

}  // namespace gnplab
