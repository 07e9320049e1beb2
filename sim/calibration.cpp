#include "sim/calibration.hpp"

#include <algorithm>
#include <cmath>

#include "sim/angles.hpp"

namespace gnplab {

namespace {

Eigen::Vector2d robotAt(const TraceRow& r) { return {r.robotX, r.robotY}; }
Eigen::Vector2d ballAt(const TraceRow& r) { return {r.ballX, r.ballY}; }

/// The ball's displacement during step k (rows k−1 → k), cm/step.
Eigen::Vector2d ballStep(const Trace& t, std::size_t k) { return ballAt(t.rows[k]) - ballAt(t.rows[k - 1]); }

WheelCommand constant(double left, double right, long /*step*/) { return {left, right}; }

/// A robot parked in a corner, out of the way of a ball case.
StartState ballOnly(const Field& field, Eigen::Vector2d ball, Eigen::Vector2d velocity) {
  StartState s;
  s.robotPosition = {field.widthCm - 10.0, 10.0};
  s.robotHeadingDeg = 90.0;
  s.ballPosition = ball;
  s.ballVelocity = velocity;
  return s;
}

}  // namespace

std::vector<CalibrationCase> calibrationCases(const Field& field) {
  using namespace std::placeholders;
  const Eigen::Vector2d centre{0.5 * field.widthCm, 0.5 * field.heightCm};
  const double L = field.wheelSeparationCm;
  std::vector<CalibrationCase> cases;

  {  // A straight line from rest: the distance covered (Box2D loses what its acceleration costs).
    CalibrationCase c;
    c.name = "straight";
    c.quantity = "distance travelled in 120 steps at 1 cm/step (cm)";
    c.start.robotPosition = {centre.x() - 60.0, centre.y() + 30.0};
    c.start.robotHeadingDeg = 0.0;
    c.steps = 120;
    c.command = std::bind(constant, 1.0, 1.0, _1);
    c.measure = [](const Trace& t) { return (robotAt(t.rows.back()) - robotAt(t.rows.front())).norm(); };
    c.expected = 120.0;
    c.tolerance = 0.05;
    cases.push_back(c);
  }
  {  // A spin on the spot: the angle turned, and the centre should stay put.
    CalibrationCase c;
    c.name = "spin";
    c.quantity = "heading turned in 60 steps with wheels at -0.5 and +0.5 cm/step (deg)";
    c.start.robotPosition = centre + Eigen::Vector2d(0.0, 30.0);
    c.steps = 60;
    c.command = std::bind(constant, -0.5, 0.5, _1);
    c.measure = [](const Trace& t) {
      double turned = 0.0;
      for (std::size_t k = 1; k < t.rows.size(); ++k) turned += normalizeDeg180(t.rows[k].headingDeg - t.rows[k - 1].headingDeg);
      return turned;
    };
    c.expected = 60.0 * radToDeg(1.0 / L);
    c.tolerance = 0.10;
    cases.push_back(c);
  }
  for (const double ratio : {2.0, 1.5, 1.2}) {  // Circles: right/left wheel speed `ratio`, mean 1 cm/step.
    CalibrationCase c;
    char name[32];
    std::snprintf(name, sizeof name, "circle_%.1f", ratio);
    c.name = name;
    c.quantity = "radius of the circle driven (cm)";
    const double left = 2.0 / (1.0 + ratio), right = ratio * left;
    const double radius = 0.5 * L * (right + left) / (right - left);
    c.start.robotPosition = centre - Eigen::Vector2d(0.0, radius);
    c.start.robotHeadingDeg = 0.0;
    c.start.robotSpeed = 1.0;  // already driving: the circle, not the start, is measured
    c.steps = static_cast<long>(std::ceil(2.0 * kPi * radius));  // one lap at 1 cm/step
    c.command = std::bind(constant, left, right, _1);
    c.measure = [](const Trace& t) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const TraceRow& r : t.rows) mean += robotAt(r);
      mean /= static_cast<double>(t.rows.size());
      double sum = 0.0;
      for (const TraceRow& r : t.rows) sum += (robotAt(r) - mean).norm();
      return sum / static_cast<double>(t.rows.size());
    };
    c.expected = radius;
    c.tolerance = 0.05;
    cases.push_back(c);
  }
  {  // Acceleration from rest to 2 cm/step: how many steps to 90 % of it.
    CalibrationCase c;
    c.name = "accelerate";
    c.quantity = "steps from rest to 90 % of 2 cm/step";
    c.start.robotPosition = {centre.x() - 80.0, centre.y() - 40.0};
    c.start.robotHeadingDeg = 0.0;
    c.steps = 60;
    c.command = std::bind(constant, 2.0, 2.0, _1);
    c.measure = [](const Trace& t) {
      for (const TraceRow& r : t.rows) {
        if (r.speed >= 0.9 * 2.0) return static_cast<double>(r.step);
      }
      return static_cast<double>(t.rows.back().step + 1);
    };
    c.expected = 1.0;
    c.tolerance = 12.0;  // Box2D's drive force limit: a few steps, not an instant; relative to 1 step
    cases.push_back(c);
  }
  {  // Pressed flat against Wall 1, driving on and turning hard (thesis §2.2, §3.3's fastest turn): the
     // kinematic square turns freely; Box2D's corners catch on the wall and slow the turn.
    CalibrationCase c;
    c.name = "turn_at_wall";
    c.quantity = "heading turned in 60 steps facing a wall at 0.6 cm/step and 25 deg/step (deg)";
    c.start.robotPosition = {centre.x(), field.heightCm - field.robotHalfCm()};
    c.start.robotHeadingDeg = 90.0;
    c.start.robotSpeed = 0.6;
    c.steps = 60;
    const WheelCommand w = toWheels({25.0, 0.6}, L);
    c.command = std::bind(constant, w.left, w.right, _1);
    c.measure = cases[1].measure;  // the spin's: heading turned
    c.expected = 60.0 * 25.0;
    c.tolerance = 0.25;
    cases.push_back(c);
  }
  {  // The robot drives into a ball at rest: the speed the ball leaves with.
    CalibrationCase c;
    c.name = "push";
    c.quantity = "ball speed after a push at 1 cm/step (cm/step)";
    c.start.robotPosition = centre - Eigen::Vector2d(40.0, 0.0);
    c.start.robotHeadingDeg = 0.0;
    c.start.robotSpeed = 1.0;
    c.start.ballPosition = centre - Eigen::Vector2d(20.0, 0.0);
    c.steps = 40;
    c.command = std::bind(constant, 1.0, 1.0, _1);
    c.measure = [](const Trace& t) {
      // The step after the ball first moves: in that one the push also moves it out of the robot.
      for (std::size_t k = 1; k + 1 < t.rows.size(); ++k) {
        if (ballStep(t, k).norm() > 1e-9) return ballStep(t, k + 1).norm();
      }
      return 0.0;
    };
    // A bounce off an immovable robot, (1 + e)·v, then a step of rolling friction; Box2D's robot
    // has a finite mass: (1 + e)·m_robot/(m_robot + m_ball)·v.
    c.expected = (1.0 + 0.7) * 0.95;
    c.tolerance = 0.15;
    cases.push_back(c);
  }
  {  // A ball rolling into Wall 2: the fraction of its speed it keeps.
    CalibrationCase c;
    c.name = "bounce";
    c.quantity = "ball speed after / before a wall bounce";
    c.start = ballOnly(field, {field.widthCm - 15.0, centre.y()}, {2.0, 0.0});
    c.steps = 30;
    c.command = std::bind(constant, 0.0, 0.0, _1);
    c.measure = [](const Trace& t) {
      // The speed two steps before the step that turns it round, against the speed one step after.
      for (std::size_t k = 2; k < t.rows.size(); ++k) {
        if (k >= 3 && ballStep(t, k).x() < 0.0 && ballStep(t, k - 1).x() >= 0.0) {
          if (k + 1 >= t.rows.size()) return 0.0;
          return ballStep(t, k + 1).norm() / ballStep(t, k - 2).norm();
        }
      }
      return 0.0;
    };
    c.expected = 0.7 * std::pow(0.95, 3);  // restitution, and rolling friction over the three steps between
    c.tolerance = 0.20;
    cases.push_back(c);
  }
  {  // A ball rolling free: how far it goes before it stops (rolling friction).
    CalibrationCase c;
    c.name = "roll";
    c.quantity = "distance a ball rolls from 2 cm/step (cm)";
    c.start = ballOnly(field, {40.0, centre.y() + 40.0}, {2.0, 0.0});
    c.steps = 300;
    c.command = std::bind(constant, 0.0, 0.0, _1);
    c.measure = [](const Trace& t) { return (ballAt(t.rows.back()) - ballAt(t.rows.front())).norm(); };
    c.expected = 2.0 / 0.05;  // Σ 2·0.95^k, the kinematic default damping
    c.tolerance = 0.10;
    cases.push_back(c);
  }
  return cases;
}

double CalibrationOutcome::relativeGap() const {
  return std::abs(box2dValue - kinematicValue) / std::max(std::abs(kinematicValue), 1e-9);
}

CalibrationOutcome runCalibrationCase(const CalibrationCase& c, const WorldConfig& world) {
  CalibrationOutcome out;
  for (const Backend backend : {Backend::Kinematic, Backend::Box2D}) {
    WorldConfig config = world;
    config.backend = backend;
    const std::unique_ptr<World> w = makeWorld(config);
    w->reset(c.start);
    TraceRecorder recorder(c.steps);
    recorder.record(w->state(), WheelCommand{});
    for (long k = 1; k <= c.steps; ++k) {
      const WheelCommand command = c.command(k);
      w->step(command);
      recorder.record(w->state(), command);
    }
    (backend == Backend::Kinematic ? out.kinematic : out.box2d) = recorder.take();
  }
  out.kinematicValue = c.measure(out.kinematic);
  out.box2dValue = c.measure(out.box2d);
  out.deviation = summarizeDeviation(traceDeviation(out.kinematic, out.box2d), 5.0);
  return out;
}

std::vector<Box2DVariant> box2dVariants() {
  std::vector<Box2DVariant> v;
  const auto scaled = [&](std::string key, double Box2DConfig::*field, double most = 1e9) {
    for (const double f : {0.5, 2.0}) {
      v.push_back({key + (f < 1 ? " x 0.5" : " x 2"), [field, f, most](Box2DConfig& b) { b.*field = std::min(most, b.*field * f); }});
    }
  };
  scaled("wheel_max_force_n", &Box2DConfig::wheelMaxForceN);
  scaled("robot_mass_kg", &Box2DConfig::robotMassKg);
  scaled("tyre_friction", &Box2DConfig::tyreFriction);
  scaled("contact_friction", &Box2DConfig::contactFriction);
  scaled("ball_restitution", &Box2DConfig::ballRestitution, 1.0);  // at most perfectly elastic
  scaled("ball_linear_damping", &Box2DConfig::ballLinearDamping);
  v.push_back({"sub_steps 1", [](Box2DConfig& b) { b.subSteps = 1; }});
  v.push_back({"sub_steps 8", [](Box2DConfig& b) { b.subSteps = 8; }});
  return v;
}

}  // namespace gnplab
