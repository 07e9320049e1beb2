#include "sim/environment.hpp"

#include "sim/ball_placement.hpp"
#include "sim/random.hpp"

#include <algorithm>

namespace gnplab {

Eigen::Vector2d randomBallPosition(const Field& field, const Eigen::Vector2d& robot, double minSeparationCm, Rng& rng) {
  const double margin = field.ballRadiusCm();
  Eigen::Vector2d p;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    p = {rng.uniform(margin, field.widthCm - margin), rng.uniform(margin, field.heightCm - margin)};
    if ((p - robot).norm() >= minSeparationCm) break;
  }
  return p;
}

Eigen::Vector2d randomBallPositionInWallBand(const Field& f, double bandCm, const Eigen::Vector2d& robot, double minSeparationCm,
                                             Rng& rng) {
  const double r = f.ballRadiusCm();
  const double depth = std::max(bandCm, r);
  Eigen::Vector2d p;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    // A wall chosen in proportion to its length, a place along it, a depth within the band.
    const double along = rng.uniform(0.0, 2.0 * (f.widthCm + f.heightCm));
    const double d = rng.uniform(r, depth);
    if (along < f.widthCm) {
      p = {std::clamp(along, r, f.widthCm - r), f.heightCm - d};  // Wall 1 (top)
    } else if (along < 2.0 * f.widthCm) {
      p = {std::clamp(along - f.widthCm, r, f.widthCm - r), d};  // Wall 3 (bottom)
    } else if (along < 2.0 * f.widthCm + f.heightCm) {
      p = {f.widthCm - d, std::clamp(along - 2.0 * f.widthCm, r, f.heightCm - r)};  // Wall 2 (right)
    } else {
      p = {d, std::clamp(along - 2.0 * f.widthCm - f.heightCm, r, f.heightCm - r)};  // Wall 4 (left)
    }
    if ((p - robot).norm() >= minSeparationCm) break;
  }
  return p;
}

StartState randomStartState(const Field& field, Rng& rng) {
  constexpr double kMinSeparationCm = 20.0;
  const double robotMargin = field.robotHalfCm() * 1.4142135623730951;  // any heading fits
  StartState start;
  start.robotPosition = {rng.uniform(robotMargin, field.widthCm - robotMargin), rng.uniform(robotMargin, field.heightCm - robotMargin)};
  start.robotHeadingDeg = rng.uniform(0.0, 360.0);
  start.ballPosition = randomBallPosition(field, start.robotPosition, kMinSeparationCm, rng);
  return start;
}

std::vector<Environment> randomEnvironments(const Field& field, int count, std::uint64_t seed, long steps, std::string_view prefix) {
  std::vector<Environment> out;
  for (int i = 0; i < count; ++i) {
    Rng rng(deriveSeed(seed, {0x656e76ULL, static_cast<std::uint64_t>(i)}));
    out.push_back({std::string(prefix) + std::to_string(i + 1), randomStartState(field, rng), steps});
  }
  return out;
}

}  // namespace gnplab
