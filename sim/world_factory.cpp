#include "sim/world_factory.hpp"

namespace gnplab {

std::unique_ptr<World> makeWorld(const WorldConfig& config) {
  if (config.backend == Backend::Box2D) return std::make_unique<Box2DWorld>(config.field, config.box2d);
  return std::make_unique<KinematicWorld>(config.field, config.kinematic);
}

}  // namespace gnplab
