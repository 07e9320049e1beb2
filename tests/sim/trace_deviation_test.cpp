#include "sim/trace_deviation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/replay_controller.hpp"

namespace gnplab {
namespace {

TraceRow row(long step, double x, double y, double heading, double bx = 50, double by = 50) {
  TraceRow r;
  r.step = step;
  r.robotX = x;
  r.robotY = y;
  r.headingDeg = heading;
  r.ballX = bx;
  r.ballY = by;
  return r;
}

TEST(TraceDeviation, MeasuresDistancesAndTheShorterWayRoundTheHeading) {
  Trace a, b;
  a.rows = {row(0, 10, 10, 359), row(1, 10, 10, 90), row(2, 10, 10, 0)};
  b.rows = {row(0, 10, 10, 1), row(1, 13, 14, 100), row(2, 10, 10, 180, 50, 56)};
  const std::vector<StepDeviation> d = traceDeviation(a, b);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NEAR(d[0].headingDeg, 2.0, 1e-9);  // across 0°, not 358°
  EXPECT_NEAR(d[1].robotCm, 5.0, 1e-12);
  EXPECT_NEAR(d[1].headingDeg, 10.0, 1e-9);
  EXPECT_NEAR(d[2].headingDeg, 180.0, 1e-9);
  EXPECT_NEAR(d[2].ballCm, 6.0, 1e-12);

  const DeviationSummary s = summarizeDeviation(d, 4.0);
  EXPECT_EQ(s.steps, 3);
  EXPECT_NEAR(s.robotRmsCm, std::sqrt(25.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.robotMaxCm, 5.0);
  EXPECT_DOUBLE_EQ(s.ballMaxCm, 6.0);
  EXPECT_EQ(s.firstStepRobotApart, 1);
  EXPECT_EQ(summarizeDeviation(d, 5.0).firstStepRobotApart, -1);  // never more than 5 cm apart
}

TEST(TraceDeviation, MatchesRowsByStepWhenOneTraceKeepsEveryKthStep) {
  Trace every, sparse;
  for (long s = 0; s <= 10; ++s) every.rows.push_back(row(s, static_cast<double>(s), 0, 0));
  for (long s : {0L, 5L, 10L}) sparse.rows.push_back(row(s, static_cast<double>(s) + 1.0, 0, 0));
  const std::vector<StepDeviation> d = traceDeviation(every, sparse);
  ASSERT_EQ(d.size(), 3u);
  for (const StepDeviation& x : d) EXPECT_NEAR(x.robotCm, 1.0, 1e-12);
  EXPECT_EQ(d[1].step, 5);
  EXPECT_EQ(summarizeDeviation({}, 1.0).steps, 0);
}

TEST(ReplayController, PlaysTheRecordedCommandsThenStandsStill) {
  Trace t;
  for (long s = 0; s <= 2; ++s) {
    TraceRow r = row(s, 0, 0, 0);
    r.leftWheel = static_cast<double>(s);
    r.rightWheel = 2.0 * static_cast<double>(s);
    t.rows.push_back(r);
  }
  ReplayController replay(recordedCommands(t));
  replay.reset(7);
  const Observation o{};
  EXPECT_EQ(replay.act(o).left, 1.0);
  EXPECT_EQ(replay.act(o).right, 4.0);
  EXPECT_EQ(replay.act(o).left, 0.0);  // past the recording
  replay.reset(7);
  EXPECT_EQ(replay.act(o).right, 2.0);

  t.rows.push_back(row(4, 0, 0, 0));  // step 3 missing
  EXPECT_THROW(recordedCommands(t), std::invalid_argument);
}

}  // namespace
}  // namespace gnplab
