#pragma once
/// Angle helpers. Conventions (thesis §3.1): headings are degrees counter-clockwise from +x,
/// kept in [0, 360); relative angles are degrees in (-180, 180].
#include <cmath>

namespace gnplab {

inline constexpr double kPi = 3.14159265358979323846;

/// Degrees to radians.
constexpr double degToRad(double deg) { return deg * (kPi / 180.0); }
/// Radians to degrees.
constexpr double radToDeg(double rad) { return rad * (180.0 / kPi); }

/// An angle in degrees normalised to (-180, 180].
inline double normalizeDeg180(double deg) {
  if (deg > -180.0 && deg <= 180.0) return deg;  // the usual case: fmod would return it unchanged
  double a = std::fmod(deg, 360.0);
  if (a <= -180.0) a += 360.0;
  else if (a > 180.0) a -= 360.0;
  return a;
}

/// A heading in degrees wrapped to [0, 360).
inline double wrapDeg360(double deg) {
  if (deg >= 0.0 && deg < 360.0) return deg;  // the usual case: fmod would return it unchanged
  double a = std::fmod(deg, 360.0);
  if (a < 0.0) a += 360.0;
  if (a >= 360.0) a -= 360.0;  // fmod(-1e-20) + 360 rounds to 360
  return a;
}

/// Signed angle of a target seen from a heading, both in degrees, thesis §3.1:
/// heading − bearing in (-180, 180]; negative = target to the LEFT, positive = to the RIGHT.
inline double relativeAngleDeg(double headingDeg, double bearingDeg) {
  return normalizeDeg180(headingDeg - bearingDeg);
}

}  // namespace gnplab
