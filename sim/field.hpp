#pragma once
/// The FIRA micro-robot soccer pitch and its named walls (thesis §3.1).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace gnplab {

/// The four named walls. Wall 1 = top (y = height), 2 = right (x = width),
/// 3 = bottom (y = 0), 4 = left (x = 0).
enum class Wall : int { Top = 0, Right = 1, Bottom = 2, Left = 3 };
inline constexpr int kWallCount = 4;
inline constexpr std::array<Wall, kWallCount> kWalls{Wall::Top, Wall::Right, Wall::Bottom, Wall::Left};

/// The thesis's number of a wall, 1..4.
constexpr int wallNumber(Wall w) { return static_cast<int>(w) + 1; }
/// The wall with thesis number 1..4.
constexpr Wall wallFromNumber(int number) { return static_cast<Wall>(number - 1); }

/// Pitch geometry and robot/ball sizes, centimetres; origin at the bottom-left corner.
struct Field {
  double widthCm = 220.0;          ///< x extent, cm
  double heightCm = 180.0;         ///< y extent, cm
  double robotSizeCm = 7.5;        ///< side of the square robot, cm
  double ballDiameterCm = 3.0;     ///< cm
  double wheelSeparationCm = 6.8;  ///< L, distance between the wheel contact points, cm [ours]
  double maxWheelSpeed = 3.0;      ///< |wheel speed| limit, cm/step [ours]: 1.8 m/s at 60 Hz, a MiroSot robot's top speed and the thesis's fastest command
  /// A wall contact is a new collision only after the robot's body has been this far clear of
  /// every wall since the last one, cm [ours]: a robot scraping along a wall, its contact
  /// flickering as it turns, collides once, not at every flicker.
  double collisionRearmCm = 1.0;

  /// Half the robot side: the collision margin of thesis §3.1 (3.75 cm).
  double robotHalfCm() const { return 0.5 * robotSizeCm; }
  /// Ball radius, cm.
  double ballRadiusCm() const { return 0.5 * ballDiameterCm; }

  /// Perpendicular distance from a point to a wall, cm.
  double wallDistance(Wall w, const Eigen::Vector2d& p) const {
    switch (w) {
      case Wall::Top: return heightCm - p.y();
      case Wall::Right: return widthCm - p.x();
      case Wall::Bottom: return p.y();
      case Wall::Left: return p.x();
    }
    return 0.0;
  }

  /// The gap between the robot's square body (centre p, heading given by its cosine and sine)
  /// and the nearest wall, cm: 0 when it touches one.
  double bodyClearanceCm(const Eigen::Vector2d& p, double cosHeading, double sinHeading) const {
    const double extent = robotHalfCm() * (std::abs(cosHeading) + std::abs(sinHeading));
    return std::min(std::min(p.x(), widthCm - p.x()), std::min(p.y(), heightCm - p.y())) - extent;
  }

  /// Direction (degrees) from any point inside the pitch to its closest point on a wall.
  static constexpr double wallDirectionDeg(Wall w) {
    switch (w) {
      case Wall::Top: return 90.0;
      case Wall::Right: return 0.0;
      case Wall::Bottom: return 270.0;
      case Wall::Left: return 180.0;
    }
    return 0.0;
  }
};

}  // namespace gnplab
