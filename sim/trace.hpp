#pragma once
/// A recorded episode: one row per step, written as trace.csv and drawn as trace.png.
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "sim/wheel_command.hpp"
#include "sim/world_state.hpp"

namespace gnplab {

/// The state after a step and the wheel command applied during it (row 0: the start, no command).
struct TraceRow {
  long step = 0;
  double robotX = 0.0, robotY = 0.0;  ///< cm
  double headingDeg = 0.0;            ///< degrees in [0, 360)
  double speed = 0.0;                 ///< forward speed, cm/step
  double leftWheel = 0.0;             ///< commanded left wheel speed, cm/step
  double rightWheel = 0.0;            ///< commanded right wheel speed, cm/step
  double ballX = 0.0, ballY = 0.0;    ///< cm
};

struct Trace {
  std::vector<TraceRow> rows;
};

/// Records a trace during an episode; reserve() beforehand keeps the loop allocation-free.
class TraceRecorder {
 public:
  explicit TraceRecorder(long expectedSteps) { m_trace.rows.reserve(static_cast<std::size_t>(expectedSteps) + 1); }
  void start(const WorldState& s) { record(s, WheelCommand{}); }
  void record(const WorldState& s, const WheelCommand& command) {
    m_trace.rows.push_back({s.step, s.robot.position.x(), s.robot.position.y(), s.robot.headingDeg, s.robot.speed,
                            command.left, command.right, s.ball.position.x(), s.ball.position.y()});
  }
  const Trace& trace() const { return m_trace; }
  Trace take() { return std::move(m_trace); }

 private:
  Trace m_trace;
};

/// The CSV header line of a trace (without newline).
inline constexpr std::string_view kTraceCsvHeader = "step,robot_x,robot_y,heading_deg,speed,left_wheel,right_wheel,ball_x,ball_y";

/// A trace as CSV text, a header line then one line per row; numbers round-trip exactly.
std::string traceToCsv(const Trace& trace);

/// Parse trace CSV; throws std::runtime_error naming source:line and the column on bad input.
Trace parseTraceCsv(std::istream& in, std::string_view sourceName);

}  // namespace gnplab
