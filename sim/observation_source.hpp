#pragma once
/// Observation quantities by name, so a scenario can wire any of them into a controller
/// input (a fuzzy variable, an RL state) without code.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/observation.hpp"

namespace gnplab {

enum class ObservationSource {
  BallAngle, BallDistance, WallAngle, WallDistance, RobotSpeed,
  Wall1Angle, Wall2Angle, Wall3Angle, Wall4Angle,
  Wall1Distance, Wall2Distance, Wall3Distance, Wall4Distance,
};

struct ObservationSourceInfo {
  ObservationSource source;
  std::string_view name;  ///< as written in scenarios
  double min, max;        ///< the range the quantity can take on the default pitch
};

inline constexpr std::array<ObservationSourceInfo, 13> kObservationSources{{
    {ObservationSource::BallAngle, "ball_angle_deg", -180, 180},
    {ObservationSource::BallDistance, "ball_distance_cm", 0, 300},
    {ObservationSource::WallAngle, "wall_angle_deg", -180, 180},
    {ObservationSource::WallDistance, "wall_distance_cm", 0, 90},
    {ObservationSource::RobotSpeed, "robot_speed", -10, 10},
    {ObservationSource::Wall1Angle, "wall1_angle_deg", -180, 180},
    {ObservationSource::Wall2Angle, "wall2_angle_deg", -180, 180},
    {ObservationSource::Wall3Angle, "wall3_angle_deg", -180, 180},
    {ObservationSource::Wall4Angle, "wall4_angle_deg", -180, 180},
    {ObservationSource::Wall1Distance, "wall1_distance_cm", 0, 180},
    {ObservationSource::Wall2Distance, "wall2_distance_cm", 0, 220},
    {ObservationSource::Wall3Distance, "wall3_distance_cm", 0, 180},
    {ObservationSource::Wall4Distance, "wall4_distance_cm", 0, 220},
}};

/// The scenario name of a source.
constexpr std::string_view observationSourceName(ObservationSource source) {
  for (const auto& info : kObservationSources) {
    if (info.source == source) return info.name;
  }
  return {};
}

/// The source with a scenario name.
constexpr std::optional<ObservationSource> parseObservationSource(std::string_view name) {
  for (const auto& info : kObservationSources) {
    if (info.name == name) return info.source;
  }
  return std::nullopt;
}

/// The source with a scenario name; throws std::invalid_argument, "<role> '<name>' is not an
/// observation quantity", listing the valid names.
inline ObservationSource requireObservationSource(std::string_view name, std::string_view role) {
  if (const auto source = parseObservationSource(name)) return *source;
  std::string names;
  for (const auto& info : kObservationSources) names += (names.empty() ? "" : ", ") + std::string(info.name);
  throw std::invalid_argument(std::string(role) + " '" + std::string(name) + "' is not an observation quantity (expected one of: " + names + ")");
}

/// The value of a quantity in an observation.
constexpr double observationValue(const Observation& o, ObservationSource source) {
  switch (source) {
    case ObservationSource::BallAngle: return o.ballAngleDeg;
    case ObservationSource::BallDistance: return o.ballDistanceCm;
    case ObservationSource::WallAngle: return o.wallAngleDeg;
    case ObservationSource::WallDistance: return o.wallDistanceCm;
    case ObservationSource::RobotSpeed: return o.robotSpeed;
    case ObservationSource::Wall1Angle: return o.wallAnglesDeg[0];
    case ObservationSource::Wall2Angle: return o.wallAnglesDeg[1];
    case ObservationSource::Wall3Angle: return o.wallAnglesDeg[2];
    case ObservationSource::Wall4Angle: return o.wallAnglesDeg[3];
    case ObservationSource::Wall1Distance: return o.wallDistancesCm[0];
    case ObservationSource::Wall2Distance: return o.wallDistancesCm[1];
    case ObservationSource::Wall3Distance: return o.wallDistancesCm[2];
    case ObservationSource::Wall4Distance: return o.wallDistancesCm[3];
  }
  return 0.0;
}

}  // namespace gnplab
