#include "sim/environment.hpp"

#include "sim/ball_placement.hpp"
#include "sim/random.hpp"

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

std::vector<Environment> randomEnvironments(const Field& field, int count, std::uint64_t seed, long steps, std::string_view prefix) {
  constexpr double kMinSeparationCm = 20.0;
  const double robotMargin = field.robotHalfCm() * 1.4142135623730951;  // any heading fits
  std::vector<Environment> out;
  for (int i = 0; i < count; ++i) {
    Rng rng(deriveSeed(seed, {0x656e76ULL, static_cast<std::uint64_t>(i)}));
    Environment e;
    e.name = std::string(prefix) + std::to_string(i + 1);
    e.steps = steps;
    e.start.robotPosition = {rng.uniform(robotMargin, field.widthCm - robotMargin),
                             rng.uniform(robotMargin, field.heightCm - robotMargin)};
    e.start.robotHeadingDeg = rng.uniform(0.0, 360.0);
    e.start.ballPosition = randomBallPosition(field, e.start.robotPosition, kMinSeparationCm, rng);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace gnplab
