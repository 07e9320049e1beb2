#pragma once
/// Choosing a backend by name: the one place that knows both.
#include <memory>
#include <optional>
#include <string_view>

#include "sim/box2d_world.hpp"
#include "sim/kinematic_world.hpp"

namespace gnplab {

enum class Backend { Kinematic, Box2D };

/// "kinematic" or "box2d".
std::string_view backendName(Backend backend);
/// The backend with that name, or nothing.
std::optional<Backend> parseBackend(std::string_view name);

/// A world's complete description: which backend, the pitch and both backends' parameters
/// (so a run can switch backend without losing the other's settings).
struct WorldConfig {
  Backend backend = Backend::Kinematic;
  Field field;
  KinematicParams kinematic;
  Box2DParams box2d;
};

/// A new world of the configured backend.
std::unique_ptr<World> makeWorld(const WorldConfig& config);

}  // namespace gnplab
