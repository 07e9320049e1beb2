#include "sim/physics_guard.hpp"

#include <cmath>

#include "sim/number_text.hpp"

namespace gnplab {

namespace {

std::string point(const Eigen::Vector2d& p) {
  std::string s = "(";  // (built in steps: GCC 12 warns falsely, -Wrestrict, on "(" + std::string&&)
  s += numberText(p.x());
  s += ", ";
  s += numberText(p.y());
  s += ")";
  return s;
}

}  // namespace

std::string physicsViolation(const WorldState& s, const Field& f) {
  const RobotState& r = s.robot;
  const BallState& b = s.ball;
  const std::pair<const char*, double> numbers[] = {
      {"robot x", r.position.x()}, {"robot y", r.position.y()}, {"robot heading", r.headingDeg},
      {"robot speed", r.speed},    {"left wheel", r.leftWheel}, {"right wheel", r.rightWheel},
      {"ball x", b.position.x()},  {"ball y", b.position.y()},  {"ball velocity x", b.velocity.x()},
      {"ball velocity y", b.velocity.y()}};
  for (const auto& [name, v] : numbers) {
    if (!std::isfinite(v)) return std::string(name) + " is " + numberText(v);
  }
  const std::string pitch = numberText(f.widthCm) + " x " + numberText(f.heightCm) + " cm pitch";
  if (!onPitch(r.position, f)) return "robot centre " + point(r.position) + " is outside the " + pitch;
  if (!onPitch(b.position, f)) return "ball centre " + point(b.position) + " is outside the " + pitch;
  return {};
}

std::string describeState(const WorldState& s) {
  const RobotState& r = s.robot;
  return "robot at " + point(r.position) + " heading " + numberText(r.headingDeg) + " deg, speed " + numberText(r.speed) +
         " cm/step, wheels " + numberText(r.leftWheel) + "/" + numberText(r.rightWheel) + " cm/step; ball at " +
         point(s.ball.position) + ", velocity " + point(s.ball.velocity) + " cm/step";
}

}  // namespace gnplab
