#include "sim/trace.hpp"

#include "sim/message_text.hpp"
#include "sim/number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <stdexcept>

namespace gnplab {

namespace {

constexpr std::string_view kColumns[] = {"step", "robot_x", "robot_y", "heading_deg", "speed",
                                         "left_wheel", "right_wheel", "ball_x", "ball_y"};
constexpr double kMaxTraceStep = 1e12;
constexpr double kMaxTraceValue = 1e6;

}  // namespace

void appendTraceCsvRow(std::string& out, const TraceRow& r) {
  char step[24];
  out.append(step, std::to_chars(step, step + sizeof step, r.step).ptr);
  for (double v : {r.robotX, r.robotY, r.headingDeg, r.speed, r.leftWheel, r.rightWheel, r.ballX, r.ballY}) {
    out += ',';
    appendNumber(out, v);
  }
  out += '\n';
}

std::string traceToCsv(const Trace& trace) {
  std::string out;
  out.reserve(64 * (trace.rows.size() + 1));
  out += kTraceCsvHeader;
  out += '\n';
  for (const TraceRow& r : trace.rows) appendTraceCsvRow(out, r);
  return out;
}

Trace parseTraceCsv(std::istream& in, std::string_view sourceName) {
  Trace trace;
  forEachTraceCsvRow(in, sourceName, [&](const TraceRow& r) { trace.rows.push_back(r); });
  return trace;
}

void forEachTraceCsvRow(std::istream& in, std::string_view sourceName, const std::function<void(const TraceRow&)>& row) {
  const auto fail = [&](long line, std::size_t column, const std::string& what) {
    throw std::runtime_error(std::string(sourceName) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + what);
  };
  std::string line;
  long lineNo = 0;
  if (!std::getline(in, line)) fail(1, 1, "empty file, expected the trace header '" + std::string(kTraceCsvHeader) + "'");
  ++lineNo;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kTraceCsvHeader) fail(lineNo, 1, "expected the trace header '" + std::string(kTraceCsvHeader) + "'");
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    double values[9];
    std::size_t columns[9] = {};  // where each cell starts, 1-based
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (int col = 0; col < 9; ++col) {
      columns[col] = static_cast<std::size_t>(p - line.data()) + 1;
      const char* fieldEnd = p;
      while (fieldEnd < end && *fieldEnd != ',') ++fieldEnd;
      const auto res = std::from_chars(p, fieldEnd, values[col]);
      if (res.ec != std::errc{} || res.ptr != fieldEnd) {
        fail(lineNo, columns[col], "column '" + std::string(kColumns[col]) + "': expected a number, got '" +
                                       messageText(std::string_view(p, static_cast<std::size_t>(fieldEnd - p)), 40) + "'");
      }
      if (col < 8 && fieldEnd == end) fail(lineNo, line.size() + 1, "expected 9 columns, found " + std::to_string(col + 1));
      p = fieldEnd + 1;
    }
    if (p <= end) fail(lineNo, static_cast<std::size_t>(p - line.data()), "expected 9 columns, found more");
    // A step is a whole number; every value is finite and within the bounds of any pitch
    // gnplab simulates, so that what is drawn is what the file says.
    if (!(values[0] >= 0 && values[0] <= kMaxTraceStep && values[0] == std::floor(values[0]))) {
      fail(lineNo, 1, "column 'step': expected a whole number in [0, 1e12], got '" + messageText(line.substr(0, line.find(',')), 40) + "'");
    }
    for (int col = 1; col < 9; ++col) {
      if (!(std::abs(values[col]) <= kMaxTraceValue)) {
        fail(lineNo, columns[col], "column '" + std::string(kColumns[col]) + "': expected a finite number within ±1e6");
      }
    }
    row({static_cast<long>(values[0]), values[1], values[2], values[3], values[4], values[5], values[6], values[7], values[8]});
  }
}

}  // namespace gnplab
