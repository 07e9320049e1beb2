#pragma once
/// Choosing a backend by name: the one place that knows both.
#include <memory>
#include <optional>
#include <string_view>

#include "sim/box2d_world.hpp"
#include "sim/enum_names.hpp"
#include "sim/kinematic_world.hpp"

namespace gnplab {

enum class Backend { Kinematic, Box2D };
inline constexpr std::array<EnumName<Backend>, 2> kBackendNames{{{Backend::Kinematic, "kinematic"}, {Backend::Box2D, "box2d"}}};

/// "kinematic" or "box2d".
constexpr std::string_view backendName(Backend backend) { return enumName(kBackendNames, backend); }
/// The one that is not `backend`.
constexpr Backend otherBackend(Backend backend) { return backend == Backend::Kinematic ? Backend::Box2D : Backend::Kinematic; }
/// The backend with that name, or nothing.
constexpr std::optional<Backend> parseBackend(std::string_view name) { return parseEnum(kBackendNames, name); }

/// A world's complete description: which backend, the pitch and both backends' parameters
/// (so a run can switch backend without losing the other's settings).
struct WorldConfig {
  Backend backend = Backend::Kinematic;
  Field field;
  KinematicConfig kinematic;
  Box2DConfig box2d;
};

/// A new world of the configured backend.
std::unique_ptr<World> makeWorld(const WorldConfig& config);

}  // namespace gnplab
