#pragma once
// A world that breaks the way a physics backend can: a decorator over a real backend whose
// robot tunnels through the top wall (its centre beyond the pitch) once it gets above a line.
// For the physics guard's tests: whether an episode breaks depends on what the controller does.
#include <memory>

#include "sim/world.hpp"

namespace gnplab::test {

class TunnellingWorld : public World {
 public:
  TunnellingWorld(std::unique_ptr<World> inner, double tunnelAboveYCm) : m_inner(std::move(inner)), m_line(tunnelAboveYCm) {}
  void reset(const StartState& start) override {
    m_inner->reset(start);
    m_state = m_inner->state();
  }
  void step(const WheelCommand& command) override {
    m_inner->step(command);
    m_state = m_inner->state();
    if (m_state.robot.position.y() > m_line) m_state.robot.position.y() = m_inner->field().heightCm + 2.5;
  }
  void placeBall(const Eigen::Vector2d& p, const Eigen::Vector2d& v) override {
    m_inner->placeBall(p, v);
    m_state.ball = m_inner->state().ball;
  }
  const WorldState& state() const override { return m_state; }
  const Field& field() const override { return m_inner->field(); }
  std::string_view backendName() const override { return m_inner->backendName(); }

 private:
  std::unique_ptr<World> m_inner;
  double m_line;
  WorldState m_state;
};

}  // namespace gnplab::test
