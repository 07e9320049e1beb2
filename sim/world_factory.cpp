#include "sim/world_factory.hpp"

namespace gnplab {

std::string_view backendName(Backend backend) { return backend == Backend::Box2D ? "box2d" : "kinematic"; }

std::optional<Backend> parseBackend(std::string_view name) {
  if (name == "kinematic") return Backend::Kinematic;
  if (name == "box2d") return Backend::Box2D;
  return std::nullopt;
}

std::unique_ptr<World> makeWorld(const WorldConfig& config) {
  if (config.backend == Backend::Box2D) return std::make_unique<Box2DWorld>(config.field, config.box2d);
  return std::make_unique<KinematicWorld>(config.field, config.kinematic);
}

}  // namespace gnplab
