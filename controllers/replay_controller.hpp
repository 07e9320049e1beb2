#pragma once
/// Open loop: the wheel commands of a recorded trace, replayed one per step (gnplab compare
/// --replay), then standing still.
#include <memory>
#include <stdexcept>
#include <vector>

#include "controllers/controller.hpp"
#include "sim/trace.hpp"

namespace gnplab {

/// The commands of a trace's steps 1, 2, … (row 0 is the start). Throws std::invalid_argument
/// if the trace skips a step (a picture trace of a long episode): a replay needs every step.
inline std::vector<WheelCommand> recordedCommands(const Trace& trace) {
  std::vector<WheelCommand> commands;
  for (std::size_t i = 1; i < trace.rows.size(); ++i) {
    const TraceRow& r = trace.rows[i];
    if (r.step != trace.rows[i - 1].step + 1) {
      throw std::invalid_argument("the trace goes from step " + std::to_string(trace.rows[i - 1].step) + " to " + std::to_string(r.step) +
                                  ": a replay needs every step");
    }
    commands.push_back({r.leftWheel, r.rightWheel});
  }
  return commands;
}

class ReplayController final : public Controller {
 public:
  explicit ReplayController(std::vector<WheelCommand> commands)
      : m_commands(std::make_shared<const std::vector<WheelCommand>>(std::move(commands))) {}
  void reset(std::uint64_t) override { m_next = 0; }
  WheelCommand act(const Observation&) override { return m_next < m_commands->size() ? (*m_commands)[m_next++] : WheelCommand{}; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<ReplayController>(*this); }
  std::string_view name() const override { return "replay"; }
  bool usedRandomness() const override { return false; }

 private:
  std::shared_ptr<const std::vector<WheelCommand>> m_commands;  ///< shared by clones: never changes
  std::size_t m_next = 0;
};

}  // namespace gnplab
