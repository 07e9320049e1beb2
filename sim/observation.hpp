#pragma once
/// What controllers see (thesis §3.1).
///
/// SIGN CONVENTION of every relative angle below (thesis §4.3.1): degrees in (-180, 180],
/// computed as heading − bearing, so
///   NEGATIVE = the target is to the LEFT of the heading,
///   POSITIVE = the target is to the RIGHT.
/// |angle from a wall| >= 90 means the robot is heading away from that wall.
#include <Eigen/Core>
#include <array>

#include "sim/field.hpp"

namespace gnplab {

struct Observation {
  double ballAngleDeg = 0.0;    ///< angle from ball, degrees, sign convention above
  double ballDistanceCm = 0.0;  ///< centre-to-centre distance, cm

  Wall nearestWall = Wall::Top;  ///< wall with the smallest perpendicular distance (ties: lower number)
  double wallDistanceCm = 0.0;   ///< perpendicular distance to the nearest wall, cm
  double wallAngleDeg = 0.0;     ///< angle from the nearest wall, degrees, sign convention above

  std::array<double, kWallCount> wallAnglesDeg{};    ///< angle from each wall, index = wall number − 1
  std::array<double, kWallCount> wallDistancesCm{};  ///< distance to each wall, index = wall number − 1

  Eigen::Vector2d robotPosition{0.0, 0.0};  ///< cm
  double robotHeadingDeg = 0.0;             ///< degrees in [0, 360)
  double robotSpeed = 0.0;                  ///< forward speed, cm/step
  Eigen::Vector2d ballPosition{0.0, 0.0};   ///< cm
  Eigen::Vector2d ballVelocity{0.0, 0.0};   ///< cm/step

  /// Angle from a named wall, degrees.
  double wallAngle(Wall w) const { return wallAnglesDeg[static_cast<int>(w)]; }
  /// Distance to a named wall, cm.
  double wallDistance(Wall w) const { return wallDistancesCm[static_cast<int>(w)]; }
};

}  // namespace gnplab
