#include "sim/trace_deviation.hpp"

#include <algorithm>
#include <cmath>

namespace gnplab {

std::vector<StepDeviation> traceDeviation(const Trace& a, const Trace& b) {
  std::vector<StepDeviation> out;
  out.reserve(std::min(a.rows.size(), b.rows.size()));
  auto j = b.rows.begin();
  for (const TraceRow& r : a.rows) {
    while (j != b.rows.end() && j->step < r.step) ++j;
    if (j == b.rows.end()) break;
    if (j->step != r.step) continue;
    const double heading = std::abs(std::remainder(r.headingDeg - j->headingDeg, 360.0));
    out.push_back({r.step, std::hypot(r.robotX - j->robotX, r.robotY - j->robotY), heading,
                   std::hypot(r.ballX - j->ballX, r.ballY - j->ballY)});
  }
  return out;
}

DeviationSummary summarizeDeviation(std::span<const StepDeviation> deviation, double apartCm) {
  DeviationSummary s;
  s.steps = static_cast<long>(deviation.size());
  if (deviation.empty()) return s;
  double robot = 0.0, heading = 0.0, ball = 0.0;
  for (const StepDeviation& d : deviation) {
    robot += d.robotCm * d.robotCm;
    heading += d.headingDeg * d.headingDeg;
    ball += d.ballCm * d.ballCm;
    s.robotMaxCm = std::max(s.robotMaxCm, d.robotCm);
    s.headingMaxDeg = std::max(s.headingMaxDeg, d.headingDeg);
    s.ballMaxCm = std::max(s.ballMaxCm, d.ballCm);
    if (s.firstStepRobotApart < 0 && d.robotCm > apartCm) s.firstStepRobotApart = d.step;
  }
  const double n = static_cast<double>(deviation.size());
  s.robotRmsCm = std::sqrt(robot / n);
  s.headingRmsDeg = std::sqrt(heading / n);
  s.ballRmsCm = std::sqrt(ball / n);
  return s;
}

}  // namespace gnplab
