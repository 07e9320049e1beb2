#pragma once
/// The Box2D backend (docs/model.md §6.2): a top-down, zero-gravity world with a bi-wheel robot
/// driven at its wheel contact points, a rolling ball and four static walls.
/// This header never shows a Box2D type: box2d_world.cpp is the only file that includes Box2D.
#include <memory>

#include "sim/world.hpp"

namespace gnplab {

/// Physical parameters, realistic FIRA-like defaults [ours]. Lengths stay in cm at this
/// interface; the world converts with cmPerUnit at the boundary.
struct Box2DConfig {
  double cmPerUnit = 5.0;             ///< length scale: 1 Box2D unit = 5 cm (robot 1.5, ball radius 0.3, pitch 44 × 36): Box2D's 0.005-unit slop is then 0.025 cm of overlap
  double stepSeconds = 1.0 / 60.0;    ///< duration of one time step, s
  int subSteps = 4;                   ///< Box2D steps per time step
  int velocityIterations = 8;         ///< solver iterations per sub-step
  int positionIterations = 3;         ///< solver iterations per sub-step
  double robotMassKg = 0.5;           ///< robot mass, kg
  double ballMassKg = 0.046;          ///< ball mass, kg (a golf ball)
  double wheelMaxForceN = 1.5;        ///< drive force limit of each wheel, N
  double tyreFriction = 0.8;          ///< μ of the tyres against sideways slip
  double ballLinearDamping = 3.0;     ///< rolling friction of the ball, 1/s
  double ballRestitution = 0.6;       ///< ball bounciness against walls and robot
  double robotRestitution = 0.1;      ///< robot bounciness against walls
  double contactFriction = 0.2;       ///< Coulomb friction between bodies in contact
};

class Box2DWorld final : public World {
 public:
  Box2DWorld(const Field& field, const Box2DConfig& params);
  ~Box2DWorld() override;
  Box2DWorld(const Box2DWorld&) = delete;
  Box2DWorld& operator=(const Box2DWorld&) = delete;

  void reset(const StartState& start) override;
  void step(const WheelCommand& command) override;
  void placeBall(const Eigen::Vector2d& positionCm, const Eigen::Vector2d& velocityCmPerStep) override;
  const WorldState& state() const override { return m_state; }
  const Field& field() const override { return m_field; }
  std::string_view backendName() const override { return "box2d"; }

 private:
  struct Physics;
  void readState();

  Field m_field;
  Box2DConfig m_params;
  std::unique_ptr<Physics> m_physics;
  WheelCommand m_target;
  WorldState m_state;
};

}  // namespace gnplab
