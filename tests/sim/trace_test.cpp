#include "sim/trace.hpp"
#include "sim/csv.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

namespace gnplab {

TEST(TraceCsv, RoundTripsExactly) {
  Trace t;
  t.rows.push_back({0, 110, 90, 90, 0, 0, 0, 25, 90});
  t.rows.push_back({1, 109.57738173825931, 90.1 / 3, 115.000000001, 1e-300, -0.48352986419517996, 2.48, 41.2, 139.4});
  std::istringstream in(traceToCsv(t));
  const Trace back = parseTraceCsv(in, "t.csv");
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[1].step, 1);
  EXPECT_EQ(back.rows[1].robotX, t.rows[1].robotX);
  EXPECT_EQ(back.rows[1].robotY, t.rows[1].robotY);
  EXPECT_EQ(back.rows[1].headingDeg, t.rows[1].headingDeg);
  EXPECT_EQ(back.rows[1].speed, t.rows[1].speed);
  EXPECT_EQ(back.rows[1].leftWheel, t.rows[1].leftWheel);
  EXPECT_EQ(back.rows[1].ballY, t.rows[1].ballY);
}

TEST(TraceCsv, BadInputNamesTheLineAndColumn) {
  const auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      (void)parseTraceCsv(in, "t.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string header = std::string(kTraceCsvHeader) + "\n";
  EXPECT_EQ(error(""), "t.csv:1:1: error: empty file, expected the trace header '" + std::string(kTraceCsvHeader) + "'");
  EXPECT_NE(error("a,b\n").find("t.csv:1:1: error: expected the trace header"), std::string::npos);
  EXPECT_EQ(error(header + "0,1,2,3,4,5,6,7,8\n1,1,x,3,4,5,6,7,8\n"), "t.csv:3:5: error: column 'robot_y': expected a number, got 'x'");
  EXPECT_EQ(error(header + "0,1,2\n"), "t.csv:2:6: error: expected 9 columns, found 3");
  EXPECT_EQ(error(header + "0,1,2,3,4,5,6,7,8,9\n"), "t.csv:2:18: error: expected 9 columns, found more");
  // What cannot be drawn as written is refused: non-finite or absurd values, a step that is no
  // whole number (the issue-9 cases that once drew a picture with points silently missing).
  EXPECT_EQ(error(header + "0,1,2,3,4,5,6,7,8\n1,nan,2,3,4,5,6,7,8\n"), "t.csv:3:3: error: column 'robot_x': expected a finite number within ±1e6");
  EXPECT_EQ(error(header + "0,1,2,3,4,5,6,7,inf\n"), "t.csv:2:17: error: column 'ball_y': expected a finite number within ±1e6");
  EXPECT_EQ(error(header + "0,1,2,3,4,5,6,1e300,8\n"), "t.csv:2:15: error: column 'ball_x': expected a finite number within ±1e6");
  // A cell is echoed escaped, never raw: no ESC reaches a terminal, no invalid UTF-8 a message.
  EXPECT_EQ(error(header + "0,1,\x1b[2J\xff,3,4,5,6,7,8\n"), "t.csv:2:5: error: column 'robot_y': expected a number, got '\\x1b[2J\\xff'");
  EXPECT_EQ(error(header + "nan,1,2,3,4,5,6,7,8\n"), "t.csv:2:1: error: column 'step': expected a whole number in [0, 1e12], got 'nan'");
  EXPECT_EQ(error(header + "2.5,1,2,3,4,5,6,7,8\n"), "t.csv:2:1: error: column 'step': expected a whole number in [0, 1e12], got '2.5'");
  EXPECT_EQ(error(header + "-1,1,2,3,4,5,6,7,8\n"), "t.csv:2:1: error: column 'step': expected a whole number in [0, 1e12], got '-1'");
}

TEST(Csv, FieldsThatNeedItAreQuoted) {
  EXPECT_EQ(csvField("plain_name"), "plain_name");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
}

TEST(TraceRecorder, ALongEpisodeKeepsABoundedTraceWithItsLastStep) {
  WorldState s;
  TraceRecorder small(100, 1000);
  for (long t = 0; t <= 100; ++t) small.record((s.step = t, s), WheelCommand{});
  EXPECT_EQ(small.take().rows.size(), 101u) << "short episodes keep every step";
  TraceRecorder big(1'000'003, 1000);
  for (long t = 0; t <= 1'000'003; ++t) big.record((s.step = t, s), WheelCommand{});
  const Trace kept = big.take();
  EXPECT_LE(kept.rows.size(), 1002u);
  EXPECT_EQ(kept.stride, 1001);
  EXPECT_EQ(kept.rows.front().step, 0);
  EXPECT_EQ(kept.rows[1].step, kept.stride);
  EXPECT_EQ(kept.rows.back().step, 1'000'003) << "the final pose is drawn";
}

}  // namespace gnplab
