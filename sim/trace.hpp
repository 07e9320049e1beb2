#pragma once
/// A recorded episode: one row per step, written as trace.csv and drawn as trace.png.
#include <algorithm>
#include <functional>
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
  long stride = 1;  ///< rows holds every stride-th step (and the last): a long episode's picture trace
};

/// The row of a step.
inline TraceRow traceRow(const WorldState& s, const WheelCommand& command) {
  return {s.step, s.robot.position.x(), s.robot.position.y(), s.robot.headingDeg, s.robot.speed,
          command.left, command.right, s.ball.position.x(), s.ball.position.y()};
}

/// Records a trace during an episode, at most about `maxRows` rows however long it runs: an
/// episode longer than that keeps every k-th step (k chosen up front) and its last, so memory
/// stays bounded. The capacity is reserved up front, so recording never allocates.
class TraceRecorder {
 public:
  static constexpr long kDefaultMaxRows = 50'000;  ///< 3.6 MB of rows: more than any picture can show

  explicit TraceRecorder(long expectedSteps, long maxRows = kDefaultMaxRows)
      : m_stride(std::max(1L, (expectedSteps + maxRows) / maxRows)) {
    m_trace.stride = m_stride;
    m_trace.rows.reserve(static_cast<std::size_t>(expectedSteps / m_stride) + 2);
  }
  void record(const WorldState& s, const WheelCommand& command) { add(traceRow(s, command)); }
  void add(const TraceRow& row) {
    if (row.step % m_stride == 0) {
      m_trace.rows.push_back(row);
      m_lastKept = true;
    } else {
      m_last = row;
      m_lastKept = false;
    }
  }
  const Trace& trace() const { return m_trace; }
  /// The trace, its last step included.
  Trace take() {
    if (!m_lastKept) m_trace.rows.push_back(m_last);
    m_lastKept = true;
    return std::move(m_trace);
  }

 private:
  long m_stride;
  Trace m_trace;
  TraceRow m_last;
  bool m_lastKept = true;
};

/// The CSV header line of a trace (without newline).
inline constexpr std::string_view kTraceCsvHeader = "step,robot_x,robot_y,heading_deg,speed,left_wheel,right_wheel,ball_x,ball_y";

/// A trace as CSV text, a header line then one line per row; numbers round-trip exactly.
std::string traceToCsv(const Trace& trace);
/// One CSV line of a row, newline included, appended to `out`.
void appendTraceCsvRow(std::string& out, const TraceRow& row);

/// Parse trace CSV; throws std::runtime_error naming source:line and the column on bad input.
Trace parseTraceCsv(std::istream& in, std::string_view sourceName);
/// The same, row by row, keeping nothing: each valid row is handed to `row` in order.
void forEachTraceCsvRow(std::istream& in, std::string_view sourceName, const std::function<void(const TraceRow&)>& row);

}  // namespace gnplab
