#pragma once
/// Task rules that put the ball somewhere new during an episode: a pursuit test that re-places
/// the ball each time the robot reaches it measures approach after approach (speed control
/// included) instead of a robot pinning the ball against a wall for most of the run.
#include <Eigen/Core>
#include <algorithm>
#include <optional>

#include "sim/enum_names.hpp"
#include "sim/field.hpp"
#include "sim/observation.hpp"
#include "sim/random.hpp"
#include "sim/termination.hpp"

namespace gnplab {

enum class BallPlacementKind {
  None,         ///< the ball goes where the physics takes it
  WhenReached,  ///< when the robot reaches it, the ball is put at rest at a random place
  WallBand,     ///< thesis chapter 4's restricted run: the ball lives in a band along the walls; leaving it, it is put back at a random place in it
};
inline constexpr std::array<EnumName<BallPlacementKind>, 3> kBallPlacementNames{
    {{BallPlacementKind::None, "none"}, {BallPlacementKind::WhenReached, "when_reached"}, {BallPlacementKind::WallBand, "wall_band"}}};

/// A ball position drawn uniformly on the pitch at least `minSeparationCm` from `robot`
/// (rejection sampling; a pitch too small for that takes the last draw).
Eigen::Vector2d randomBallPosition(const Field& field, const Eigen::Vector2d& robot, double minSeparationCm, Rng& rng);
/// The same within `bandCm` of a wall (the ball centre's distance to the nearest wall).
Eigen::Vector2d randomBallPositionInWallBand(const Field& field, double bandCm, const Eigen::Vector2d& robot, double minSeparationCm,
                                             Rng& rng);
/// The ball centre's distance to the nearest wall, cm.
inline double distanceToNearestWall(const Field& f, const Eigen::Vector2d& p) {
  double d = f.wallDistance(kWalls[0], p);
  for (Wall w : kWalls) d = std::min(d, f.wallDistance(w, p));
  return d;
}

/// Which episodes a ball placement rule applies to.
enum class EpisodeSelection { All, Training, Tests };
inline constexpr std::array<EnumName<EpisodeSelection>, 3> kEpisodeSelectionNames{
    {{EpisodeSelection::All, "all"}, {EpisodeSelection::Training, "training"}, {EpisodeSelection::Tests, "tests"}}};

/// The generator of an episode's ball placements: its own stream of the episode seed.
inline Rng ballPlacementRng(std::uint64_t episodeSeed) { return Rng(deriveSeed(episodeSeed, {0xba11})); }

struct BallPlacementRule {
  BallPlacementKind kind = BallPlacementKind::None;
  double reachDistanceCm = kReachDistanceCm;  ///< WhenReached: the ball centre within this
  double minSeparationCm = 20.0;              ///< the new place is at least this far from the robot
  double bandCm = 20.0;                       ///< WallBand: the band's width from the walls [ours]
  EpisodeSelection appliesTo = EpisodeSelection::All;

  /// The rule as it applies to a training (test = false) or test episode: none where it does not.
  BallPlacementRule forEpisode(bool test) const {
    const bool applies = appliesTo == EpisodeSelection::All || (appliesTo == EpisodeSelection::Tests) == test;
    BallPlacementRule r = *this;
    if (!applies) r.kind = BallPlacementKind::None;
    return r;
  }

  /// The ball's new place after a step, if the rule fires.
  std::optional<Eigen::Vector2d> operator()(const Observation& after, const Field& field, Rng& rng) const {
    if (kind == BallPlacementKind::WhenReached && after.ballDistanceCm <= reachDistanceCm) {
      return randomBallPosition(field, after.robotPosition, minSeparationCm, rng);
    }
    if (kind == BallPlacementKind::WallBand && distanceToNearestWall(field, after.ballPosition) > bandCm) {
      return randomBallPositionInWallBand(field, bandCm, after.robotPosition, minSeparationCm, rng);
    }
    return std::nullopt;
  }
};

}  // namespace gnplab
