#include "sim/box2d_world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "sim/angles.hpp"

namespace gnplab {

namespace {

constexpr double kGravity = 9.81;  // m/s², only for the tyres' sideways grip

b2Vec2 vec(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }
float f32(double v) { return static_cast<float>(v); }

}  // namespace

/// The Box2D objects of one episode. A fresh b2World per reset costs about one step and
/// removes every chance of state leaking from one episode into the next.
struct Box2DWorld::Physics {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* walls = nullptr;
  b2Body* robot = nullptr;
  b2Body* ball = nullptr;
};

Box2DWorld::Box2DWorld(const Field& field, const Box2DConfig& params) : m_field(field), m_params(params) {
  reset(StartState{});
}

Box2DWorld::~Box2DWorld() = default;

void Box2DWorld::reset(const StartState& start) {
  m_physics = std::make_unique<Physics>();
  b2World& world = m_physics->world;
  const double s = 1.0 / m_params.cmPerUnit;  // units per cm
  const double w = m_field.widthCm * s;
  const double h = m_field.heightCm * s;
  const double t = 1.0;  // wall thickness, units, outside the pitch

  b2BodyDef wallDef;
  m_physics->walls = world.CreateBody(&wallDef);
  const struct {
    Wall wall;
    double cx, cy, hx, hy;
  } wallBoxes[] = {
      {Wall::Top, 0.5 * w, h + 0.5 * t, 0.5 * w + t, 0.5 * t},
      {Wall::Right, w + 0.5 * t, 0.5 * h, 0.5 * t, 0.5 * h + t},
      {Wall::Bottom, 0.5 * w, -0.5 * t, 0.5 * w + t, 0.5 * t},
      {Wall::Left, -0.5 * t, 0.5 * h, 0.5 * t, 0.5 * h + t},
  };
  for (const auto& box : wallBoxes) {
    b2PolygonShape shape;
    shape.SetAsBox(f32(box.hx), f32(box.hy), vec(box.cx, box.cy), 0.0f);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.friction = f32(m_params.contactFriction);
    fixture.restitution = 0.0f;  // Box2D mixes restitution by max: the moving body's value rules
    fixture.userData.pointer = static_cast<uintptr_t>(wallNumber(box.wall));
    m_physics->walls->CreateFixture(&fixture);
  }

  const double side = m_field.robotSizeCm * s;
  b2BodyDef robotDef;
  robotDef.type = b2_dynamicBody;
  robotDef.position = vec(start.robotPosition.x() * s, start.robotPosition.y() * s);
  robotDef.angle = f32(degToRad(start.robotHeadingDeg));
  const double v0 = start.robotSpeed * s / m_params.stepSeconds;
  robotDef.linearVelocity = vec(v0 * std::cos(degToRad(start.robotHeadingDeg)), v0 * std::sin(degToRad(start.robotHeadingDeg)));
  robotDef.allowSleep = false;
  m_physics->robot = world.CreateBody(&robotDef);
  b2PolygonShape robotShape;
  robotShape.SetAsBox(f32(0.5 * side), f32(0.5 * side));
  b2FixtureDef robotFixture;
  robotFixture.shape = &robotShape;
  robotFixture.density = f32(m_params.robotMassKg / (side * side));
  robotFixture.friction = f32(m_params.contactFriction);
  robotFixture.restitution = f32(m_params.robotRestitution);
  m_physics->robot->CreateFixture(&robotFixture);

  const double radius = m_field.ballRadiusCm() * s;
  b2BodyDef ballDef;
  ballDef.type = b2_dynamicBody;
  ballDef.bullet = true;  // continuous collision: a fast ball must not tunnel through a wall
  ballDef.position = vec(start.ballPosition.x() * s, start.ballPosition.y() * s);
  ballDef.linearVelocity = vec(start.ballVelocity.x() * s / m_params.stepSeconds, start.ballVelocity.y() * s / m_params.stepSeconds);
  ballDef.linearDamping = f32(m_params.ballLinearDamping);
  ballDef.angularDamping = f32(m_params.ballLinearDamping);
  m_physics->ball = world.CreateBody(&ballDef);
  b2CircleShape ballShape;
  ballShape.m_radius = f32(radius);
  b2FixtureDef ballFixture;
  ballFixture.shape = &ballShape;
  ballFixture.density = f32(m_params.ballMassKg / (kPi * radius * radius));
  ballFixture.friction = f32(m_params.contactFriction);
  ballFixture.restitution = f32(m_params.ballRestitution);
  m_physics->ball->CreateFixture(&ballFixture);

  m_target = {start.robotSpeed, start.robotSpeed};
  m_state = WorldState{};
  readState();
}

void Box2DWorld::step(const WheelCommand& command) {
  m_target = saturateWheels(command, m_field.maxWheelSpeed);
  b2Body& robot = *m_physics->robot;
  const double s = 1.0 / m_params.cmPerUnit;
  const double toUnitsPerSecond = s / m_params.stepSeconds;
  const double dt = m_params.stepSeconds / m_params.subSteps;
  const double newtons = 100.0 * s;  // 1 N = 1 kg·m/s² = 100·s kg·unit/s²
  const double maxForce = m_params.wheelMaxForceN * newtons;
  const double a = 0.5 * m_field.wheelSeparationCm * s;  // wheel offset from the centre, units
  const double targetL = m_target.left * toUnitsPerSecond;
  const double targetR = m_target.right * toUnitsPerSecond;

  for (int i = 0; i < m_params.subSteps; ++i) {
    const double mass = robot.GetMass();
    const double inertia = robot.GetInertia();
    const b2Vec2 forward = robot.GetWorldVector(b2Vec2(1.0f, 0.0f));
    const b2Vec2 left = robot.GetWorldVector(b2Vec2(0.0f, 1.0f));
    const b2Vec2 pl = robot.GetWorldPoint(vec(0.0, a));
    const b2Vec2 pr = robot.GetWorldPoint(vec(0.0, -a));
    const double dl = targetL - b2Dot(robot.GetLinearVelocityFromWorldPoint(pl), forward);
    const double dr = targetR - b2Dot(robot.GetLinearVelocityFromWorldPoint(pr), forward);
    // Wheel forces that would reach both targets in this sub-step: the sum drives the centre
    // (Fl + Fr = m·Δv/dt), the difference turns the body (a·(Fr − Fl) = I·Δω/dt). Saturated.
    const double sum = mass * (dl + dr) / (2.0 * dt);
    const double diff = inertia * (dr - dl) / (2.0 * a * a * dt);
    // The two motors share one budget, as a drive with a torque limit does: the turning part is
    // kept first, so a saturated robot still steers.
    const WheelCommand force = limitKeepingTurn(0.5 * sum, 0.5 * diff, maxForce);
    const double fl = force.left, fr = force.right;
    robot.ApplyForce(f32(fl) * forward, pl, true);
    robot.ApplyForce(f32(fr) * forward, pr, true);
    // The tyres remove sideways slip up to their grip, μ·m·g over the sub-step.
    const double lateral = b2Dot(robot.GetLinearVelocity(), left);
    const double maxImpulse = m_params.tyreFriction * mass * kGravity * 100.0 * s * dt;
    const double impulse = std::clamp(-mass * lateral, -maxImpulse, maxImpulse);
    robot.ApplyLinearImpulseToCenter(f32(impulse) * left, true);

    m_physics->world.Step(f32(dt), m_params.velocityIterations, m_params.positionIterations);
  }
  ++m_state.step;
  readState();
}

void Box2DWorld::placeBall(const Eigen::Vector2d& positionCm, const Eigen::Vector2d& velocityCmPerStep) {
  const double rb = m_field.ballRadiusCm();
  const double x = std::clamp(positionCm.x(), rb, m_field.widthCm - rb);
  const double y = std::clamp(positionCm.y(), rb, m_field.heightCm - rb);
  const double s = 1.0 / m_params.cmPerUnit;
  b2Body& ball = *m_physics->ball;
  ball.SetTransform(vec(x * s, y * s), 0.0f);
  ball.SetLinearVelocity(vec(velocityCmPerStep.x() * s / m_params.stepSeconds, velocityCmPerStep.y() * s / m_params.stepSeconds));
  ball.SetAngularVelocity(0.0f);
  m_state.ball.position = {x, y};
  m_state.ball.velocity = velocityCmPerStep;
}

void Box2DWorld::readState() {
  const b2Body& robot = *m_physics->robot;
  const b2Body& ball = *m_physics->ball;
  const double cm = m_params.cmPerUnit;
  const double toCmPerStep = cm * m_params.stepSeconds;
  const double a = 0.5 * m_field.wheelSeparationCm / cm;

  RobotState& r = m_state.robot;
  r.position = {robot.GetPosition().x * cm, robot.GetPosition().y * cm};
  r.headingDeg = wrapDeg360(radToDeg(robot.GetAngle()));
  const b2Vec2 forward = robot.GetWorldVector(b2Vec2(1.0f, 0.0f));
  r.speed = b2Dot(robot.GetLinearVelocity(), forward) * toCmPerStep;
  r.leftWheel = b2Dot(robot.GetLinearVelocityFromWorldPoint(robot.GetWorldPoint(vec(0.0, a))), forward) * toCmPerStep;
  r.rightWheel = b2Dot(robot.GetLinearVelocityFromWorldPoint(robot.GetWorldPoint(vec(0.0, -a))), forward) * toCmPerStep;

  m_state.ball.position = {ball.GetPosition().x * cm, ball.GetPosition().y * cm};
  m_state.ball.velocity = {ball.GetLinearVelocity().x * toCmPerStep, ball.GetLinearVelocity().y * toCmPerStep};

  bool touching = false;
  for (const b2ContactEdge* edge = robot.GetContactList(); edge != nullptr; edge = edge->next) {
    if (edge->other == m_physics->walls && edge->contact->IsTouching()) touching = true;
  }
  const double heading = robot.GetAngle();
  recordWallContact(m_state, touching, m_field.bodyClearanceCm(r.position, std::cos(heading), std::sin(heading)), m_field.collisionRearmCm);
}

}  // namespace gnplab
