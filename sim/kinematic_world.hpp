#pragma once
/// The thesis's kinematic model (SPEC §1.3): cheap, deterministic, allocation-free per step.
#include "sim/world.hpp"

namespace gnplab {

/// How the robot moves during one step.
enum class KinematicMotion {
  Euler,  ///< the thesis: turn by Δθ, then move v along the new heading
  Arc,    ///< exact integration of constant wheel speeds over the step (a circular arc)
};

/// Parameters of the kinematic backend; the ball numbers are [ours] (SPEC §1.3).
struct KinematicParams {
  KinematicMotion motion = KinematicMotion::Euler;
  double ballDamping = 0.05;      ///< fraction of the ball's speed lost per step (rolling friction)
  double kickFactor = 1.5;        ///< ball speed after a push / robot speed
  double ballRestitution = 0.7;   ///< fraction of normal speed kept when the ball bounces off a wall
  double ballStopSpeed = 1e-3;    ///< cm/step below which a rolling ball stops (no denormal drift)
};

class KinematicWorld final : public World {
 public:
  KinematicWorld(const Field& field, const KinematicParams& params);

  void reset(const StartState& start) override;
  void step(const WheelCommand& command) override;
  const WorldState& state() const override { return m_state; }
  const Field& field() const override { return m_field; }
  std::string_view backendName() const override { return "kinematic"; }

 private:
  void moveRobot(const WheelCommand& wheels);
  void moveBall();

  Field m_field;
  KinematicParams m_params;
  WorldState m_state;
};

}  // namespace gnplab
