#pragma once
/// The thesis's kinematic model (the thesis's simulator, Appendix A) with geometric contacts: cheap, deterministic,
/// allocation-free per step.
///
/// Contact model (docs/model.md §6.1):
///  - the robot is its 7.5 cm square: its rotated corners stay inside the pitch (the centre is
///    clamped by the square's extent along each axis), and a new contact with a wall is a
///    collision;
///  - the ball is a disc against that square and the walls. It is moved in sub-steps short
///    enough that it cannot pass through the robot (swept test), with the robot's pose
///    interpolated over the step; a contact pushes the ball out along the contact normal and
///    gives it at least `kickFactor` times the robot's normal speed there (a front push sends
///    it along the heading at kickFactor·speed, the thesis's push), bouncing with
///    `ballRestitution` off a robot it runs into;
///  - a ball squeezed between robot and wall stays against the wall and pushes the robot back:
///    the ball never overlaps the robot nor leaves the pitch;
///  - the reported speed is the distance actually travelled along the heading this step.
#include "sim/enum_names.hpp"
#include "sim/world.hpp"

namespace gnplab {

/// How the robot moves during one step.
enum class KinematicMotion {
  Euler,  ///< the thesis: turn by Δθ, then move v along the new heading
  Arc,    ///< exact integration of constant wheel speeds over the step (a circular arc)
};
inline constexpr std::array<EnumName<KinematicMotion>, 2> kKinematicMotionNames{
    {{KinematicMotion::Euler, "euler"}, {KinematicMotion::Arc, "arc"}}};

/// Parameters of the kinematic backend; the ball numbers are [ours] (the thesis's simulator, Appendix A).
struct KinematicConfig {
  KinematicMotion motion = KinematicMotion::Euler;
  double ballDamping = 0.05;      ///< fraction of the ball's speed lost per step (rolling friction)
  double kickFactor = 1.5;        ///< ball normal speed after a push / robot normal speed at the contact
  double ballRestitution = 0.7;   ///< fraction of normal speed kept when the ball bounces off a wall or the robot
  double ballStopSpeed = 1e-3;    ///< cm/step below which a rolling ball stops (no denormal drift)
  /// The forward speed changes by at most this per step (cm/step per step), and the turn (the
  /// heading change per step) by at most turnAccelerationLimitDeg (degrees/step per step);
  /// 0: at once, the thesis's model. Box2D's default drive (1.5 N a wheel, a 0.5 kg square of
  /// 7.5 cm) gives 1/6 and 3.46 with the other at rest (it shares one force budget between them).
  double speedAccelerationLimit = 0.0;
  double turnAccelerationLimitDeg = 0.0;
};

class KinematicWorld final : public World {
 public:
  KinematicWorld(const Field& field, const KinematicConfig& params);

  void reset(const StartState& start) override;
  void step(const WheelCommand& command) override;
  void placeBall(const Eigen::Vector2d& positionCm, const Eigen::Vector2d& velocityCmPerStep) override;
  const WorldState& state() const override { return m_state; }
  const Field& field() const override { return m_field; }
  std::string_view backendName() const override { return "kinematic"; }

 private:
  /// Where the robot's square is: centre and the cosine and sine of its heading.
  struct Pose {
    Eigen::Vector2d position;
    double cos = 1.0, sin = 0.0;
  };
  /// Move the robot's square as commanded, kept inside the pitch.
  bool moveRobot(const WheelCommand& wheels);  ///< whether it ends touching a wall
  /// Move the ball while the robot goes from `from` to `to` (a squeezed ball pushes it back).
  void moveBall(const Pose& from, const Pose& to);
  /// Keep the robot's square inside the pitch; true when it touches a wall.
  bool keepRobotInside(Eigen::Vector2d& position) const;
  /// Keep the ball's disc inside the pitch, bouncing off the walls; true when a wall stopped it.
  bool keepBallInside();

  Field m_field;
  KinematicConfig m_params;
  WorldState m_state;
  double m_turnRad = 0.0;  ///< the heading change of the step being taken, rad
  double m_cos = 1.0;      ///< cosine of the robot's heading
  double m_sin = 0.0;      ///< sine of the robot's heading
  /// The angle (rad) m_cos and m_sin are of: a step that does not turn computes the same angle
  /// again (exactly, once the heading's degrees round trip), and then skips std::cos and std::sin.
  double m_trigAngle = 0.0;
};

}  // namespace gnplab
