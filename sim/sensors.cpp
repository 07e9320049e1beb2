#include "sim/sensors.hpp"

#include <cmath>

#include "sim/angles.hpp"

namespace gnplab {

Observation observe(const WorldState& state, const Field& field) {
  Observation o;
  const RobotState& r = state.robot;
  o.robotPosition = r.position;
  o.robotHeadingDeg = r.headingDeg;
  o.robotSpeed = r.speed;
  o.ballPosition = state.ball.position;
  o.ballVelocity = state.ball.velocity;

  const Eigen::Vector2d toBall = state.ball.position - r.position;
  o.ballDistanceCm = toBall.norm();
  o.ballAngleDeg = relativeAngleDeg(r.headingDeg, radToDeg(std::atan2(toBall.y(), toBall.x())));

  o.wallDistanceCm = INFINITY;
  for (Wall w : kWalls) {
    const int i = static_cast<int>(w);
    o.wallDistancesCm[i] = field.wallDistance(w, r.position);
    o.wallAnglesDeg[i] = relativeAngleDeg(r.headingDeg, Field::wallDirectionDeg(w));
    if (o.wallDistancesCm[i] < o.wallDistanceCm) {
      o.wallDistanceCm = o.wallDistancesCm[i];
      o.nearestWall = w;
    }
  }
  o.wallAngleDeg = o.wallAngle(o.nearestWall);
  return o;
}

}  // namespace gnplab
