#pragma once
/// The speed-control table of thesis §5.3.2, shared by the speed-control node,
/// the fitness function and the desired-speed metric.

namespace gnplab {

/// Desired forward speed (cm/step) for a distance from the ball (cm):
/// 0.5 below 10 cm, 1.0 below 20, 1.5 below 50, 2.0 from 50 on.
constexpr double desiredSpeedForDistance(double distanceCm) {
  if (distanceCm < 10.0) return 0.5;
  if (distanceCm < 20.0) return 1.0;
  if (distanceCm < 50.0) return 1.5;
  return 2.0;
}

/// True when a speed is within tolerance (cm/step) of the table's speed for that distance.
constexpr bool isDesiredSpeed(double speed, double distanceCm, double tolerance) {
  const double d = speed - desiredSpeedForDistance(distanceCm);
  return d <= tolerance && -d <= tolerance;
}

}  // namespace gnplab
