#pragma once
/// What every controller finally produces, and its exact conversion to and from
/// (turn per step, speed), thesis §3.1.
#include <cmath>

#include "sim/angles.hpp"

namespace gnplab {

/// Left and right wheel ground speeds, cm/step.
struct WheelCommand {
  double left = 0.0;   ///< cm/step
  double right = 0.0;  ///< cm/step
};

/// A steering and speed action: heading change this step and forward speed.
struct Drive {
  double turnDeg = 0.0;  ///< heading change, degrees/step; positive = turn left (CCW)
  double speed = 0.0;    ///< forward speed, cm/step
};

/// v_r = v + Δθ·L/2, v_l = v − Δθ·L/2 with Δθ in radians per step and L the wheel separation (cm).
inline WheelCommand toWheels(const Drive& d, double wheelSeparationCm) {
  const double half = 0.5 * degToRad(d.turnDeg) * wheelSeparationCm;
  return {d.speed - half, d.speed + half};
}

/// The inverse of toWheels: v = (v_r + v_l)/2, Δθ = (v_r − v_l)/L.
inline Drive toDrive(const WheelCommand& w, double wheelSeparationCm) {
  return {radToDeg((w.right - w.left) / wheelSeparationCm), 0.5 * (w.left + w.right)};
}

/// True when both wheel speeds are finite numbers.
inline bool isFinite(const WheelCommand& w) { return std::isfinite(w.left) && std::isfinite(w.right); }

}  // namespace gnplab
