#include "sim/environment.hpp"

#include "sim/random.hpp"

namespace gnplab {

std::vector<Environment> randomEnvironments(const Field& field, int count, std::uint64_t seed, long steps, std::string_view prefix) {
  constexpr double kMinSeparationCm = 20.0;
  const double robotMargin = field.robotHalfCm() * 1.4142135623730951;  // any heading fits
  const double ballMargin = field.ballRadiusCm();
  std::vector<Environment> out;
  for (int i = 0; i < count; ++i) {
    Rng rng(deriveSeed(seed, {0x656e76ULL, static_cast<std::uint64_t>(i)}));
    Environment e;
    e.name = std::string(prefix) + std::to_string(i + 1);
    e.steps = steps;
    e.start.robotPosition = {rng.uniform(robotMargin, field.widthCm - robotMargin),
                             rng.uniform(robotMargin, field.heightCm - robotMargin)};
    e.start.robotHeadingDeg = rng.uniform(0.0, 360.0);
    for (int attempt = 0; attempt < 1000; ++attempt) {  // rejection sampling; a tiny pitch takes the last draw
      e.start.ballPosition = {rng.uniform(ballMargin, field.widthCm - ballMargin),
                              rng.uniform(ballMargin, field.heightCm - ballMargin)};
      if ((e.start.ballPosition - e.start.robotPosition).norm() >= kMinSeparationCm) break;
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace gnplab
